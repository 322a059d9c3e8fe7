# SPDX-License-Identifier: BSD-3-Clause
sinew_add_test(test_kinematics test_kinematics.cpp test_analysis.cpp test_sincos.cpp)
sinew_add_test(test_allocation test_allocation.cpp ../common/alloc_counter.cpp)
target_include_directories(test_allocation PRIVATE ../common)
