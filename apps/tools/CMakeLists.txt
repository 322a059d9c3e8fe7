# SPDX-License-Identifier: BSD-3-Clause
# sinew_tools: the programs behind the `sinew` command and the Python module (the peg-in-hole demo,
# the rt-check and cyclictest runners, the bus runner, the joint and cascade examples, the report
# example, the .wbcqp reader, the ZMP preview walk, the DCM push scenarios, the biped walk). Not a
# layer and never installed: it may use
# every layer, and no installed header includes it.
# the .wbcqp reader alone, for the QP tests and benchmarks (it needs only the qp layer)
add_library(sinew_wbcqp STATIC src/wbcqp.cpp)
target_include_directories(sinew_wbcqp PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sinew_wbcqp PUBLIC sinew_qp PRIVATE sinew_flags)
add_library(sinew_tools STATIC
  src/rt_check.cpp src/cyclictest.cpp src/bus_run.cpp src/joint_example.cpp src/cascade_run.cpp
  src/report_example.cpp
  src/peg_in_hole_scene.cpp src/peg_in_hole_task.cpp src/peg_in_hole_run.cpp src/peg_in_hole_outputs.cpp
  src/biped_scene.cpp src/wbc_scenarios.cpp src/wbc_outputs.cpp src/walk_run.cpp src/walk_outputs.cpp src/zmp_preview.cpp
  src/dcm_push.cpp src/robots.cpp src/trot_run.cpp src/trot_outputs.cpp
  src/hop_run.cpp src/hop_outputs.cpp)
target_include_directories(sinew_tools PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sinew_tools PUBLIC sinew sinew_wbcqp PRIVATE sinew_flags)
