# SPDX-License-Identifier: BSD-3-Clause
sinew_add_layer(spatial SOURCES so3.cpp se3.cpp se3_lie.cpp DEPS core)
