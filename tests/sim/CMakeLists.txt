# SPDX-License-Identifier: BSD-3-Clause
# Tests of the simulator (scenes, MJCF conversion, stepping, scenarios of docs/testing.md).
# ctest names start with sim_ (TEST_PREFIX), so `ctest -R sim_` runs them all.
function(sim_add_test name)
  cmake_parse_arguments(T "" "" "LIBS" ${ARGN})
  sinew_gtest(${name} ${T_UNPARSED_ARGUMENTS} PREFIX sim_ LIBS sinew sinew_sim ${T_LIBS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../common)
  target_compile_definitions(${name} PRIVATE SINEW_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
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
if(TARGET sinew_mujoco)
  sim_add_test(test_sim_inputs test_inputs.cpp LIBS sinew_mujoco)
endif()
