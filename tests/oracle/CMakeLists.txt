# SPDX-License-Identifier: BSD-3-Clause
# Oracle tests: sinew kinematics against Orocos KDL, MuJoCo 2.2 and finite differences.
# The reference targets (sinew_kdl_reference, sinew_mujoco) are defined in reference/CMakeLists.txt.

sinew_add_test(oracle_fd test_finite_differences.cpp)

if(TARGET sinew_kdl_reference)
  # test_kdl.cpp never includes a KDL header: every KDL call is in sinew_kdl_reference, which is
  # compiled without sinew_flags (no -march=native).
  sinew_add_test(oracle_kdl test_kdl.cpp LIBS sinew_kdl_reference)
else()
  message(STATUS "sinew: Orocos KDL or kdl_parser not found, oracle_kdl is not built")
endif()

if(TARGET sinew_mujoco)
  # MuJoCo's C API takes plain arrays only, so this test may be built with sinew's flags.
  sinew_add_test(oracle_mujoco test_mujoco.cpp LIBS sinew_reference sinew_mujoco)
else()
  message(STATUS "sinew: MuJoCo not found, oracle_mujoco is not built")
endif()

# Dynamics oracles (rnea, crba, gravity, C v, aba). The KDL one uses bench/urdf_edit.cpp (the
# benchmarks' panda-without-fingers preparation) and, like oracle_kdl, sees KDL only through
# sinew_kdl_reference (built without -march=native).
if(TARGET sinew_kdl_reference)
  sinew_add_test(oracle_kdl_dynamics test_kdl_dynamics.cpp ${PROJECT_SOURCE_DIR}/bench/urdf_edit.cpp
                 LIBS sinew_kdl_reference tinyxml2)
  target_include_directories(oracle_kdl_dynamics PRIVATE ${PROJECT_SOURCE_DIR}/bench)
endif()
if(TARGET sinew_mujoco)
  sinew_add_test(oracle_mujoco_dynamics test_mujoco_dynamics.cpp LIBS sinew_reference sinew_mujoco)
endif()
