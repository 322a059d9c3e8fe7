sinew_add_test(test_dynamics test_identities.cpp test_planar_arm.cpp test_derivatives.cpp)
sinew_add_test(test_allocation_dynamics test_allocation_dynamics.cpp ../common/alloc_counter.cpp)
target_include_directories(test_allocation_dynamics PRIVATE ../common)
