# SPDX-License-Identifier: BSD-3-Clause
# The `sinew` command (installed) and `sinew-bench` (build tree only), which `sinew bench ...` runs:
# the benchmarks link KDL and MuJoCo, the installed command and libraries never do.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
add_library(sinew_cli_common OBJECT sinew/robot.cpp)
target_link_libraries(sinew_cli_common PUBLIC sinew sinew_tools sinew_flags CLI11::CLI11 nlohmann_json::nlohmann_json)

add_executable(sinew_cli sinew/main.cpp sinew/info.cpp sinew/fk.cpp sinew/dyn.cpp sinew/ik.cpp sinew/workspace.cpp
  sinew/singularity.cpp sinew/qp.cpp sinew/rt_check.cpp sinew/bus.cpp sinew/joint.cpp sinew/report_example.cpp
  sinew/impedance.cpp sinew/sim.cpp sinew/demo.cpp sinew/wbc.cpp sinew/walk.cpp sinew/trot.cpp sinew/hop.cpp sinew/zmp_preview.cpp sinew/dcm_push.cpp sinew/bench_forward.cpp)
set_target_properties(sinew_cli PROPERTIES OUTPUT_NAME sinew)
target_link_libraries(sinew_cli PRIVATE sinew_cli_common sinew_tools)
install(TARGETS sinew_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(SINEW_BUILD_BENCH AND TARGET sinew_bench_kin AND TARGET sinew_bench_ik AND TARGET sinew_bench_dyn)
  add_executable(sinew_bench_cli sinew/bench_main.cpp sinew/bench.cpp sinew/bench_ik.cpp sinew/bench_qp.cpp)
  set_target_properties(sinew_bench_cli PROPERTIES OUTPUT_NAME sinew-bench)
  target_link_libraries(sinew_bench_cli PRIVATE sinew_cli_common sinew_tools sinew_qp_bench
                                                sinew_bench_kin sinew_bench_ik sinew_bench_dyn)
endif()
