# SPDX-License-Identifier: BSD-3-Clause
sinew_add_layer(kinematics SOURCES forward.cpp jacobian.cpp center_of_mass.cpp analysis.cpp screws.cpp DEPS model)
