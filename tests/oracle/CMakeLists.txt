# Oracle tests: sinew kinematics against Orocos KDL, MuJoCo 2.2 and finite differences.
# KDL is found in reference/ (target sinew_kdl_reference exists when KDL and kdl_parser do; we do
# not call find_package(kdl_parser) here, see reference/CMakeLists.txt). MuJoCo's imported target
# is directory-scoped, so look for it again.
find_package(mujoco QUIET)
if(TARGET mujoco::mujoco)
  # Debian's mujoco::mujoco lists include directories that the package does not install
  # (/usr/include/libqhull_r/), which is a generate-time error: keep only the existing ones.
  get_target_property(_mj_inc mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
  set(_mj_inc_ok "")
  foreach(_d IN LISTS _mj_inc)
    if(EXISTS "${_d}")
      list(APPEND _mj_inc_ok "${_d}")
    endif()
  endforeach()
  set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_mj_inc_ok}")
endif()

sinew_add_test(oracle_fd test_finite_differences.cpp)

if(TARGET sinew_kdl_reference)
  # test_kdl.cpp never includes a KDL header: every KDL call is in sinew_kdl_reference, which is
  # compiled without sinew_flags (no -march=native).
  sinew_add_test(oracle_kdl test_kdl.cpp LIBS sinew_kdl_reference)
else()
  message(STATUS "sinew: Orocos KDL or kdl_parser not found, oracle_kdl is not built")
endif()

if(mujoco_FOUND)
  # MuJoCo's C API takes plain arrays only, so this test may be built with sinew's flags.
  sinew_add_test(oracle_mujoco test_mujoco.cpp LIBS sinew_reference mujoco::mujoco)
else()
  message(STATUS "sinew: MuJoCo not found, oracle_mujoco is not built")
endif()
