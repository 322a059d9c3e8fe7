sinew_add_test(test_ik test_numerical_ik.cpp ../common/alloc_counter.cpp)
target_include_directories(test_ik PRIVATE ../common)
