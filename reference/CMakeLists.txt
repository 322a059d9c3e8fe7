# Support code for oracle tests and benchmarks that use KDL and MuJoCo (never linked into libsinew).
# Built WITHOUT -march=native: Debian's KDL and MuJoCo are baseline x86-64 builds.
find_package(mujoco QUIET)
find_package(orocos_kdl QUIET)
find_package(kdl_parser QUIET)
add_library(sinew_reference STATIC mujoco_urdf.cpp)
target_include_directories(sinew_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sinew_reference PUBLIC tinyxml2)
target_compile_options(sinew_reference PRIVATE -Wall -Wextra -Wpedantic)

# KDL behind a pimpl (kdl_reference.hpp passes only doubles and strings). Never link sinew_flags
# here: with SINEW_NATIVE it would add -march=native, and Eigen objects shared with Debian's
# baseline KDL build then crash (dynamics-anchors.md, section 3).
if(orocos_kdl_FOUND AND kdl_parser_FOUND)
  add_library(sinew_kdl_reference STATIC kdl_reference.cpp)
  target_include_directories(sinew_kdl_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_include_directories(sinew_kdl_reference SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS} ${kdl_parser_INCLUDE_DIRS})
  target_link_libraries(sinew_kdl_reference PRIVATE ${kdl_parser_LIBRARIES} ${orocos_kdl_LIBRARIES})
  target_compile_options(sinew_kdl_reference PRIVATE -Wall -Wextra -Wpedantic)
endif()
