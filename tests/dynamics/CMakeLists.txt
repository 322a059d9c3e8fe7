# SPDX-License-Identifier: BSD-3-Clause
sinew_add_test(test_dynamics test_identities.cpp test_planar_arm.cpp test_derivatives.cpp test_debug_checks.cpp)
sinew_add_test(test_allocation_dynamics test_allocation_dynamics.cpp ../common/alloc_counter.cpp)
target_include_directories(test_allocation_dynamics PRIVATE ../common)
sinew_add_test(test_contact_dynamics test_contact_dynamics.cpp ../common/alloc_counter.cpp)
target_include_directories(test_contact_dynamics PRIVATE ../common)
