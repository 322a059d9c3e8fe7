# Benchmarks: sinew against Orocos KDL and MuJoCo in the same binary (DESIGN.md "Tests and benchmarks").
# Build them in Release with -DSINEW_NATIVE=ON (sinew_flags then adds -march=native).
# Everything that calls KDL is compiled WITHOUT -march=native: Debian's KDL is a baseline x86-64
# build, and code sharing Eigen objects with it crashes under -march=native (dynamics-anchors.md s. 3).
find_package(benchmark QUIET)
find_package(orocos_kdl QUIET)
find_package(kdl_parser QUIET)
find_package(mujoco QUIET)

if(NOT (orocos_kdl_FOUND AND kdl_parser_FOUND AND mujoco_FOUND AND TARGET sinew_reference))
  message(STATUS "sinew: kinematics benchmark not built (needs orocos_kdl, kdl_parser, mujoco; found: "
                 "orocos_kdl=${orocos_kdl_FOUND} kdl_parser=${kdl_parser_FOUND} mujoco=${mujoco_FOUND})")
  return()
endif()

# Debian's mujoco::mujoco lists /usr/include/libqhull_r/ (not installed) as an include directory,
# which CMake rejects: use the imported library file and the include directories that exist.
get_target_property(_mj_lib mujoco::mujoco IMPORTED_LOCATION_NONE)
if(NOT _mj_lib)
  get_target_property(_mj_lib mujoco::mujoco LOCATION)
endif()
get_target_property(_mj_inc mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
set(_mj_inc_ok "")
foreach(_d IN LISTS _mj_inc)
  if(EXISTS "${_d}")
    list(APPEND _mj_inc_ok "${_d}")
  endif()
endforeach()
add_library(sinew_bench_mujoco INTERFACE)
target_link_libraries(sinew_bench_mujoco INTERFACE "${_mj_lib}")
target_include_directories(sinew_bench_mujoco SYSTEM INTERFACE ${_mj_inc_ok})

# KDL timing code: its own static library, baseline x86-64 flags, plain-type interface (kin_cases.hpp).
add_library(sinew_bench_kdl STATIC kin_kdl.cpp)
target_include_directories(sinew_bench_kdl PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${orocos_kdl_INCLUDE_DIRS}
                                                   ${kdl_parser_INCLUDE_DIRS})
target_link_libraries(sinew_bench_kdl PRIVATE ${kdl_parser_LIBRARIES} ${orocos_kdl_LIBRARIES})
target_compile_options(sinew_bench_kdl PRIVATE -Wall -Wextra -Wpedantic)

# The benchmark library: sinew's timed calls (-O3 -march=native via sinew_flags), MuJoCo's (C API),
# the protocol and the rows. run_kin_bench() is declared in kin_bench.hpp.
add_library(sinew_bench_kin STATIC kin_bench.cpp kin_sinew.cpp kin_mujoco.cpp urdf_edit.cpp)
target_include_directories(sinew_bench_kin PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sinew_bench_kin PUBLIC sinew PRIVATE sinew_flags sinew_reference sinew_bench_mujoco tinyxml2
                                                          sinew_bench_kdl)

if(benchmark_FOUND)
  add_executable(bench_kinematics bench_kinematics.cpp)
  target_link_libraries(bench_kinematics PRIVATE sinew_bench_kin sinew_flags benchmark::benchmark)
  target_compile_definitions(bench_kinematics PRIVATE SINEW_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
else()
  message(STATUS "sinew: bench_kinematics not built (Google Benchmark not found)")
endif()
