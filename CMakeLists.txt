# SPDX-License-Identifier: BSD-3-Clause
cmake_minimum_required(VERSION 3.25)
project(sinew VERSION 0.1.0 LANGUAGES CXX)

# ---- options ------------------------------------------------------------------------------
option(SINEW_NATIVE "Compile sinew with -march=native (benchmarks)" OFF)
option(SINEW_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(SINEW_WERROR "Treat warnings as errors (CI)" OFF)
option(SINEW_BUILD_TESTS "Build the tests" ON)
option(SINEW_BUILD_PYTHON "Build the Python module" ON)
option(SINEW_BUILD_BENCH "Build the benchmarks (and `sinew bench`, needs KDL and MuJoCo)" ON)
option(SINEW_BUILD_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(SINEW_DEBUG_CHECKS "Keep the control path's size checks (sinew/detail/check.hpp) in a Release build" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# Programs, tests and the uninstalled static libraries export nothing: their instantiations of
# Eigen's inline code (with sinew's alignment) must not stand in for those of a library built with
# Eigen's defaults in the same process. The layers export sinew's symbols (cmake/sinew.map).
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

include(GNUInstallDirs)
# Installed binaries find the project's libraries wherever the prefix is: a library next to the
# others, the command from bin/, the Python module from lib/python3/dist-packages.
set(CMAKE_INSTALL_RPATH "$ORIGIN;$ORIGIN/../${CMAKE_INSTALL_LIBDIR};$ORIGIN/../..")
# The build tree has the shape of an install: the layers' libraries in lib/, the models and the web
# bundles in share/sinew/, so that both are found relative to the libraries (model/resources.hpp).
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/share/sinew)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/models ${CMAKE_BINARY_DIR}/share/sinew/models SYMBOLIC)
include(cmake/SinewLayers.cmake)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(console_bridge QUIET)

# Warning and code-generation flags for project targets (not for third-party code).
add_library(sinew_flags INTERFACE)
target_compile_options(sinew_flags INTERFACE -Wall -Wextra -Wpedantic)
if(SINEW_WERROR)
  target_compile_options(sinew_flags INTERFACE -Werror)
endif()
if(SINEW_NATIVE)
  # GCC 12 reports false positives (uninitialized, array-bounds) inside its own AVX-512 intrinsics
  # as Eigen uses them; the baseline build (scripts/build.sh, CI) keeps these warnings as errors.
  target_compile_options(sinew_flags INTERFACE -march=native -Wno-maybe-uninitialized -Wno-uninitialized
                                               -Wno-array-bounds)
endif()
if(SINEW_DEBUG_CHECKS)
  target_compile_options(sinew_flags INTERFACE -UNDEBUG)
endif()
if(SINEW_SANITIZE)
  target_compile_options(sinew_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                               -fno-sanitize-recover=undefined)
  target_link_options(sinew_flags INTERFACE -fsanitize=address,undefined)
endif()

add_subdirectory(web)  # sinew_web (page bundles)
add_subdirectory(src)
add_subdirectory(apps/tools)  # sinew_tools: the programs' library, never installed
add_subdirectory(bench/qp)
if(SINEW_BUILD_TESTS OR SINEW_BUILD_BENCH)
  add_subdirectory(reference)
endif()
if(SINEW_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(SINEW_BUILD_BENCH)
  add_subdirectory(bench)
endif()
add_subdirectory(apps)

if(SINEW_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SINEW_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()

# ---- install and CMake package ----------------------------------------------------------
include(CMakePackageConfigHelpers)
install(DIRECTORY include/sinew DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/sinew)
install(DIRECTORY models/ DESTINATION ${CMAKE_INSTALL_DATADIR}/sinew/models)
install(EXPORT sinewTargets NAMESPACE sinew:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sinew)
configure_package_config_file(cmake/sinewConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/sinewConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sinew)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/sinewConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/sinewConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/sinewConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/sinew)
# pkg-config: relative to its own location, so the prefix can move.
get_property(_sinew_layer_targets GLOBAL PROPERTY SINEW_LAYER_TARGETS)
set(SINEW_PC_LIBS "")
foreach(t IN LISTS _sinew_layer_targets)
  get_target_property(_type ${t} TYPE)
  if(NOT _type STREQUAL "INTERFACE_LIBRARY")
    string(REGEX REPLACE "^sinew_" "-lsinew_" _l ${t})
    string(APPEND SINEW_PC_LIBS " ${_l}")
  endif()
endforeach()
configure_file(cmake/sinew.pc.in ${CMAKE_CURRENT_BINARY_DIR}/sinew.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/sinew.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
