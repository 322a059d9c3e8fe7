# SPDX-License-Identifier: BSD-3-Clause
sinew_add_test(test_ik test_numerical_ik.cpp test_redundancy.cpp test_workspace.cpp test_planar_analytic.cpp test_analytic6r.cpp test_race.cpp ../common/alloc_counter.cpp)
target_include_directories(test_ik PRIVATE ../common)
