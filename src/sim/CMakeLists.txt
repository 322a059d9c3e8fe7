# SPDX-License-Identifier: BSD-3-Clause
# Scenes (MJCF through MuJoCo's compiler, URDF on a plane), the time-stepping simulator, the
# contact-free integrators, trajectory logs. MuJoCo is private to the MJCF loader.
find_library(SINEW_MUJOCO_LIBRARY mujoco)
find_path(SINEW_MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
if(NOT SINEW_MUJOCO_LIBRARY OR NOT SINEW_MUJOCO_INCLUDE_DIR)
  message(FATAL_ERROR "sinew_sim needs MuJoCo 2.2 (Debian libmujoco-dev) for MJCF scenes")
endif()
sinew_add_layer(sim
  SOURCES scene.cpp mjcf.cpp mujoco_state.cpp simulator.cpp integrators.cpp arm_simulator.cpp urdf_scene.cpp log.cpp
  DEPS contact PRIVATE_LIBS ${SINEW_MUJOCO_LIBRARY} tinyxml2)
target_include_directories(sinew_sim SYSTEM PRIVATE ${SINEW_MUJOCO_INCLUDE_DIR})
