# SPDX-License-Identifier: BSD-3-Clause
# rt tests link only sinew_rt (the layer holds no robot math and needs no sinew core).
function(sinew_rt_add_test name)
  cmake_parse_arguments(T "" "" "LIBS" ${ARGN})
  add_executable(${name} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE sinew_flags GTest::gtest_main ${T_LIBS})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES LABELS gtest)
endfunction()

sinew_rt_add_test(test_rt test_rt.cpp LIBS sinew_rt sinew_tools)
sinew_rt_add_test(test_rt_allocation test_rt_allocation.cpp ../common/alloc_counter.cpp LIBS sinew_rt)
target_include_directories(test_rt_allocation PRIVATE ../common)
sinew_rt_add_test(test_rt_stress test_rt_stress.cpp LIBS sinew_rt)
