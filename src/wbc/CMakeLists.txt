# SPDX-License-Identifier: BSD-3-Clause
# Whole-body control: contacts, tasks, viable joint bounds, the weighted QP and the strict hierarchy.
sinew_add_layer(wbc
  SOURCES tasks.cpp joint_bounds.cpp controller.cpp
  DEPS dynamics qp contact)
