# SPDX-License-Identifier: BSD-3-Clause
# qp tests link only sinew_qp (the layer is Eigen only) and the benchmark-data loader.
function(sinew_qp_add_test name)
  cmake_parse_arguments(T "" "" "LIBS" ${ARGN})
  sinew_gtest(${name} ${T_UNPARSED_ARGUMENTS} LIBS sinew_qp sinew_qp_bench ${T_LIBS})
endfunction()

sinew_qp_add_test(test_qp test_solver.cpp test_hierarchy.cpp test_sequences.cpp test_input.cpp)
sinew_qp_add_test(test_qp_allocation test_allocation.cpp ../common/alloc_counter.cpp)
target_include_directories(test_qp_allocation PRIVATE ../common)
