# SPDX-License-Identifier: BSD-3-Clause
# Locomotion: ZMP and support polygons, LIPM preview control, DCM planning and tracking, footsteps,
# swing trajectories and the gait schedule.
sinew_add_layer(locomotion
  SOURCES zmp.cpp preview_control.cpp dcm.cpp footstep_planner.cpp swing.cpp walking_pattern.cpp step_adjustment.cpp raibert_hopper.cpp
  DEPS wbc)
