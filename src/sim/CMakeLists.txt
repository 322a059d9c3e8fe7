# sinew_sim: scenes (MJCF through MuJoCo's compiler, URDF on a plane), the time-stepping simulator,
# trajectory logs. MuJoCo is a private dependency (the MJCF loader only).
find_library(SINEW_MUJOCO_LIBRARY mujoco)
find_path(SINEW_MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
if(NOT SINEW_MUJOCO_LIBRARY OR NOT SINEW_MUJOCO_INCLUDE_DIR)
  message(FATAL_ERROR "sinew_sim needs MuJoCo 2.2 (Debian libmujoco-dev) for MJCF scenes")
endif()
add_library(sinew_sim SHARED scene.cpp mjcf.cpp mujoco_state.cpp simulator.cpp urdf_scene.cpp log.cpp)
# The contact solvers land in src/contact separately; until all three are there the simulator
# stops a run at its first contact with SolverFailure (never a silent contact-free step).
file(STRINGS ${PROJECT_SOURCE_DIR}/include/sinew/contact/problem.hpp _sinew_assemble_v REGEX "ConstVectorRef v, ConstVectorRef v_free")
if(EXISTS ${PROJECT_SOURCE_DIR}/src/contact/solver_convex.cpp AND EXISTS ${PROJECT_SOURCE_DIR}/src/contact/solver_pgs.cpp
   AND EXISTS ${PROJECT_SOURCE_DIR}/src/contact/solver_lemke.cpp AND _sinew_assemble_v)
  target_compile_definitions(sinew_sim PRIVATE SINEW_SIM_HAVE_SOLVERS=1)
endif()
add_library(sinew::sinew_sim ALIAS sinew_sim)
target_include_directories(sinew_sim PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(sinew_sim SYSTEM PRIVATE ${SINEW_MUJOCO_INCLUDE_DIR})
target_link_libraries(sinew_sim PUBLIC sinew sinew_contact Eigen3::Eigen PRIVATE ${SINEW_MUJOCO_LIBRARY} tinyxml2
                      $<BUILD_INTERFACE:sinew_flags>)
target_compile_options(sinew_sim PRIVATE -fno-semantic-interposition)
set_target_properties(sinew_sim PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
install(TARGETS sinew_sim EXPORT sinewTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
