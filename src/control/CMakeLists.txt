# SPDX-License-Identifier: BSD-3-Clause
sinew_add_layer(control
  SOURCES pid.cpp tuning.cpp joint_plant.cpp trajectory.cpp foc.cpp pmsm.cpp cascade.cpp joint_space.cpp
          operational_space.cpp task_frame.cpp task_impedance.cpp critical_damping.cpp admittance.cpp
          variable_impedance.cpp
  DEPS dynamics)
