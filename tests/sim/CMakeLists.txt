# SPDX-License-Identifier: BSD-3-Clause
# Tests of the simulator (scenes, MJCF conversion, stepping, scenarios of docs/testing.md).
# ctest names start with sim_ (TEST_PREFIX), so `ctest -R sim_` runs them all.
function(sim_add_test name)
  cmake_parse_arguments(T "" "" "LIBS" ${ARGN})
  add_executable(${name} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE sinew sinew_sim sinew_flags GTest::gtest_main ${T_LIBS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../common)
  target_compile_definitions(${name} PRIVATE SINEW_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 TEST_PREFIX sim_ PROPERTIES LABELS gtest)
endfunction()

if(TARGET sinew_mujoco)
  sim_add_test(test_sim_mjcf test_mjcf.cpp LIBS sinew_mujoco)
endif()
if(TARGET sinew_mujoco)
  sim_add_test(test_sim_simulator test_simulator.cpp ../common/alloc_counter.cpp LIBS sinew_mujoco)
endif()
if(TARGET sinew_mujoco)
  sim_add_test(test_sim_scenarios test_scenarios.cpp LIBS sinew_mujoco)
endif()
sim_add_test(test_sim_urdf_scene test_urdf_scene.cpp)
sim_add_test(test_sim_log test_log.cpp)
