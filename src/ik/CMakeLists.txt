# SPDX-License-Identifier: BSD-3-Clause
sinew_add_layer(ik
  SOURCES numerical.cpp sqp.cpp race.cpp redundancy.cpp workspace.cpp planar_analytic.cpp analytic6r.cpp
  DEPS dynamics qp)
