# SPDX-License-Identifier: BSD-3-Clause
# Locomotion: ZMP and support polygons, LIPM preview control, DCM planning and tracking, footsteps,
# swing trajectories and the gait schedule; the quadruped's gaits, footholds, convex MPC and its
# controller.
sinew_add_layer(locomotion
  SOURCES zmp.cpp preview_control.cpp dcm.cpp footstep_planner.cpp swing.cpp walking_pattern.cpp step_adjustment.cpp srb_model.cpp convex_mpc.cpp
          gait_scheduler.cpp foothold.cpp quadruped_controller.cpp raibert_hopper.cpp
  DEPS wbc)
