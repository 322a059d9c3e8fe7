# SPDX-License-Identifier: BSD-3-Clause
sinew_add_test(test_locomotion test_zmp.cpp test_preview_control.cpp test_dcm.cpp test_footsteps.cpp test_gait.cpp test_quadruped_stance.cpp ../common/alloc_counter.cpp LIBS sinew_locomotion)
target_include_directories(test_locomotion PRIVATE ../common)
sinew_add_test(test_walk test_walk.cpp LIBS sinew_tools)
sinew_add_test(test_dcm_push test_dcm_push.cpp LIBS sinew_tools)
sinew_add_test(test_convex_mpc test_convex_mpc.cpp ../common/alloc_counter.cpp LIBS sinew_locomotion)
sinew_add_test(test_trot test_trot.cpp LIBS sinew_tools)
sinew_add_test(test_hopper test_hopper.cpp ../common/alloc_counter.cpp LIBS sinew_tools)
target_include_directories(test_hopper PRIVATE ../common)
