# SPDX-License-Identifier: BSD-3-Clause
# The dense QP solver and the hierarchical QP: Eigen only, no robot types.
sinew_add_layer(qp SOURCES problem.cpp dual_active_set.cpp hot_start.cpp hierarchy.cpp DEPS core)
