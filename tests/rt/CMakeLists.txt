# SPDX-License-Identifier: BSD-3-Clause
# rt tests link only sinew_rt (the layer holds no robot math and needs no sinew core).
function(sinew_rt_add_test name)
  cmake_parse_arguments(T "" "" "LIBS" ${ARGN})
  sinew_gtest(${name} ${T_UNPARSED_ARGUMENTS} LIBS ${T_LIBS})
endfunction()

sinew_rt_add_test(test_rt test_rt.cpp LIBS sinew_rt sinew_tools)
sinew_rt_add_test(test_rt_allocation test_rt_allocation.cpp ../common/alloc_counter.cpp LIBS sinew_rt)
target_include_directories(test_rt_allocation PRIVATE ../common)
sinew_rt_add_test(test_rt_stress test_rt_stress.cpp LIBS sinew_rt)
