# SPDX-License-Identifier: BSD-3-Clause
sinew_add_layer(dynamics
  SOURCES rnea.cpp crba.cpp cholesky.cpp aba.cpp coriolis.cpp energy.cpp centroidal.cpp actuators.cpp
          rnea_derivatives.cpp forward_dynamics_derivatives.cpp contact_dynamics.cpp
  DEPS kinematics)
