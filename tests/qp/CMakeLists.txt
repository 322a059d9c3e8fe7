# SPDX-License-Identifier: BSD-3-Clause
# qp tests link only sinew_qp (the layer is Eigen only) and the benchmark-data loader.
function(sinew_qp_add_test name)
  cmake_parse_arguments(T "" "" "LIBS" ${ARGN})
  add_executable(${name} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE sinew_qp sinew_qp_bench sinew_flags GTest::gtest_main ${T_LIBS})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES LABELS gtest)
endfunction()

sinew_qp_add_test(test_qp test_solver.cpp test_hierarchy.cpp test_sequences.cpp)
sinew_qp_add_test(test_qp_allocation test_allocation.cpp ../common/alloc_counter.cpp)
target_include_directories(test_qp_allocation PRIVATE ../common)
