# Oracle tests: sinew kinematics against Orocos KDL, MuJoCo 2.2 and finite differences.
# find_package results are directory-scoped, so look again here (reference/ found them QUIET too).
find_package(orocos_kdl QUIET)
find_package(kdl_parser QUIET)
find_package(mujoco QUIET)

sinew_add_test(oracle_fd test_finite_differences.cpp)

if(orocos_kdl_FOUND AND kdl_parser_FOUND AND TARGET sinew_kdl_reference)
  # test_kdl.cpp never includes a KDL header: every KDL call is in sinew_kdl_reference.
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
