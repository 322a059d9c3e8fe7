# SPDX-License-Identifier: BSD-3-Clause
# Support code for oracle tests and benchmarks that use KDL and MuJoCo (never linked into libsinew).
# Built WITHOUT -march=native: Debian's KDL and MuJoCo are baseline x86-64 builds.
find_package(mujoco QUIET)
find_package(orocos_kdl QUIET)
# Not find_package(kdl_parser): its catkin config pulls urdf -> pluginlib -> ament_cmake_core, which
# runs a Python script needing Debian's ament_package module; with another python3 first on PATH
# (pyenv) that is a hard configure error even with QUIET. libkdl_parser.so carries its own
# dependencies (urdf, rosconsole, tinyxml), so the library and its header are all we need.
find_library(SINEW_KDL_PARSER_LIBRARY kdl_parser)
find_path(SINEW_KDL_PARSER_INCLUDE_DIR kdl_parser/kdl_parser.hpp)
if(SINEW_KDL_PARSER_LIBRARY AND SINEW_KDL_PARSER_INCLUDE_DIR)
  set(kdl_parser_FOUND TRUE)
  set(kdl_parser_LIBRARIES ${SINEW_KDL_PARSER_LIBRARY})
  set(kdl_parser_INCLUDE_DIRS ${SINEW_KDL_PARSER_INCLUDE_DIR})
else()
  set(kdl_parser_FOUND FALSE)
endif()
# One place for both references' targets: sinew_kdl (KDL + kdl_parser) and sinew_mujoco.
if(orocos_kdl_FOUND AND kdl_parser_FOUND)
  add_library(sinew_kdl INTERFACE)
  target_include_directories(sinew_kdl SYSTEM INTERFACE ${orocos_kdl_INCLUDE_DIRS} ${kdl_parser_INCLUDE_DIRS})
  target_link_libraries(sinew_kdl INTERFACE ${kdl_parser_LIBRARIES} ${orocos_kdl_LIBRARIES})
endif()
if(TARGET mujoco::mujoco)
  # Debian's mujoco::mujoco lists include directories that the package does not install
  # (/usr/include/libqhull_r/), a generate-time error: wrap the library with the existing ones.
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
  add_library(sinew_mujoco INTERFACE)
  target_link_libraries(sinew_mujoco INTERFACE "${_mj_lib}")
  target_include_directories(sinew_mujoco SYSTEM INTERFACE ${_mj_inc_ok})
endif()

add_library(sinew_reference STATIC mujoco_urdf.cpp)
target_include_directories(sinew_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sinew_reference PUBLIC tinyxml2)
target_compile_options(sinew_reference PRIVATE -Wall -Wextra -Wpedantic)

# KDL behind a pimpl (kdl_reference.hpp passes only doubles and strings). Debian's KDL is built
# with Eigen's defaults (16-byte alignment, malloc) and sinew with its exported alignment (64,
# docs/building.md, "Eigen and -march=native"): the two must not meet in one set of symbols. So the
# adapter is a shared library compiled as KDL is (never with sinew_flags), exporting only its
# plain-type API: its Eigen instantiations stay hidden inside it.
# sinew_sealed_kdl(target): those properties.
function(sinew_sealed_kdl target)
  set_target_properties(${target} PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  target_link_options(${target} PRIVATE -Wl,-Bsymbolic)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  target_link_libraries(${target} PRIVATE sinew_kdl)
endfunction()
if(orocos_kdl_FOUND AND kdl_parser_FOUND)
  add_library(sinew_kdl_reference SHARED kdl_reference.cpp)
  target_include_directories(sinew_kdl_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  sinew_sealed_kdl(sinew_kdl_reference)
endif()
