# SPDX-License-Identifier: BSD-3-Clause
# Benchmarks: sinew against Orocos KDL and MuJoCo in the same binary.
# Build them in Release with -DSINEW_NATIVE=ON (sinew_flags then adds -march=native).
# Everything that calls KDL is compiled WITHOUT -march=native: Debian's KDL is a baseline x86-64
# build, and code sharing Eigen objects with it crashes under -march=native (docs/building.md).
find_package(benchmark QUIET)
# sinew_kdl and sinew_mujoco come from reference/CMakeLists.txt.
if(NOT (TARGET sinew_kdl AND TARGET sinew_mujoco AND TARGET sinew_reference))
  message(STATUS "sinew: kinematics benchmark not built (needs Orocos KDL, kdl_parser and MuJoCo)")
  return()
endif()

# KDL timing code: a shared library sealed as reference/'s KDL adapter (sinew_sealed_kdl: KDL's
# Eigen settings, hidden symbols), with a plain-type interface (kin_cases.hpp, dyn_cases.hpp).
add_library(sinew_bench_kdl SHARED kin_kdl.cpp)
target_include_directories(sinew_bench_kdl PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
sinew_sealed_kdl(sinew_bench_kdl)

# The benchmark library: sinew's timed calls (-O3 -march=native via sinew_flags), MuJoCo's (C API),
# the protocol and the rows. run_kin_bench() is declared in kin_bench.hpp.
add_library(sinew_bench_kin STATIC kin_bench.cpp kin_sinew.cpp kin_mujoco.cpp urdf_edit.cpp)
target_include_directories(sinew_bench_kin PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sinew_bench_kin PUBLIC sinew PRIVATE sinew_flags sinew_reference sinew_mujoco tinyxml2
                                                          sinew_bench_kdl)

if(benchmark_FOUND)
  add_executable(bench_kinematics bench_kinematics.cpp)
  target_link_libraries(bench_kinematics PRIVATE sinew_bench_kin sinew_flags benchmark::benchmark)
  target_compile_definitions(bench_kinematics PRIVATE SINEW_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
else()
  message(STATUS "sinew: bench_kinematics not built (Google Benchmark not found)")
endif()

# Dynamics benchmark (dyn_bench.hpp): the same protocol, samples, model preparation and KDL/MuJoCo
# plumbing as the kinematics one. dyn_kdl.cpp goes into the baseline-flags KDL library.
target_sources(sinew_bench_kdl PRIVATE dyn_kdl.cpp)
add_library(sinew_bench_dyn STATIC dyn_bench.cpp dyn_sinew.cpp dyn_mujoco.cpp)
target_include_directories(sinew_bench_dyn PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sinew_bench_dyn PUBLIC sinew sinew_bench_kin PRIVATE sinew_flags sinew_reference sinew_mujoco
                                                                         sinew_bench_kdl)
if(benchmark_FOUND)
  add_executable(bench_dynamics bench_dynamics.cpp)
  target_link_libraries(bench_dynamics PRIVATE sinew_bench_dyn sinew_bench_kin sinew_flags benchmark::benchmark)
  target_compile_definitions(bench_dynamics PRIVATE SINEW_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
endif()

# IK benchmark (ik_bench.hpp): the TRAC-IK protocol, sinew's solvers and KDL's NR_JL / LMA.
# KDL is reached only through reference/kdl_reference.hpp (plain types, baseline flags).
add_library(sinew_bench_ik STATIC ik_bench.cpp)
target_include_directories(sinew_bench_ik PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sinew_bench_ik PUBLIC sinew PRIVATE sinew_flags sinew_kdl_reference)
if(benchmark_FOUND)
  add_executable(bench_ik_analytic bench_ik_analytic.cpp)
  target_link_libraries(bench_ik_analytic PRIVATE sinew sinew_flags benchmark::benchmark)
  target_compile_definitions(bench_ik_analytic PRIVATE SINEW_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
endif()

# Collision benchmark (bench_collision.cpp): CollisionWorld::detect against MuJoCo's mj_collision on
# the 10-box pile, same poses, same run.
if(benchmark_FOUND AND TARGET sinew_sim)
  add_executable(bench_collision bench_collision.cpp)
  target_link_libraries(bench_collision PRIVATE sinew_sim sinew_contact sinew_mujoco sinew_flags benchmark::benchmark)
  target_compile_definitions(bench_collision PRIVATE SINEW_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
endif()

# Simulator throughput (bench_sim.cpp, scenario 5 of docs/testing.md): sinew's three contact solvers against
# MuJoCo's mj_step on the humanoid, the 10-box pile and the Go2, same files, same run.
if(benchmark_FOUND AND TARGET sinew_sim)
  add_executable(bench_sim bench_sim.cpp)
  target_link_libraries(bench_sim PRIVATE sinew_sim sinew_contact sinew_mujoco sinew_flags benchmark::benchmark)
  target_compile_definitions(bench_sim PRIVATE SINEW_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
endif()

# Contact solvers on one fixed assembled problem (bench_contact_solver.cpp): the 10-box pile's last
# step after 2 s, each solver at its defaults.
if(benchmark_FOUND AND TARGET sinew_sim)
  add_executable(bench_contact_solver bench_contact_solver.cpp)
  target_link_libraries(bench_contact_solver PRIVATE sinew_sim sinew_contact sinew_flags benchmark::benchmark)
  target_compile_definitions(bench_contact_solver PRIVATE SINEW_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
endif()

# Whole-body-control tick (bench_wbc.cpp): TALOS on two soles, weighted and 3-level hierarchy, and
# Go2 on four points; the problem of TSID's side-by-side harness.
add_executable(bench_wbc bench_wbc.cpp)
target_link_libraries(bench_wbc PRIVATE sinew_wbc sinew_control sinew_flags)
target_compile_definitions(bench_wbc PRIVATE SINEW_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")

# Walking controller tick (bench_walk.cpp): footsteps + DCM + WBC as run_walk times it, on the
# TALOS walks of issue 16 in the simulator.
add_executable(bench_walk bench_walk.cpp)
target_link_libraries(bench_walk PRIVATE sinew_tools sinew_flags)
target_compile_definitions(bench_walk PRIVATE SINEW_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")

# Convex MPC solve (bench_mpc.cpp): the Go2 trotting at 1 m/s, condensed N = 10 and 16, sparse N = 10.
add_executable(bench_mpc bench_mpc.cpp)
target_link_libraries(bench_mpc PRIVATE sinew sinew_flags)
target_compile_definitions(bench_mpc PRIVATE SINEW_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")

# Quadruped controller (bench_trot.cpp): the MPC solve and the WBC tick as run_trot times them, on
# Go2 (trot forward, lateral, turning; bound) and solo12 in the simulator.
add_executable(bench_trot bench_trot.cpp)
target_link_libraries(bench_trot PRIVATE sinew_tools sinew_flags)
target_compile_definitions(bench_trot PRIVATE SINEW_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
