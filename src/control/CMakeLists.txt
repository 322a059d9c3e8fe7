# sinew_control: joint control (PID family, tuning, joint and motor models, FOC, trajectories).
add_library(sinew_control SHARED pid.cpp tuning.cpp joint_plant.cpp trajectory.cpp joint_example.cpp
  foc.cpp pmsm.cpp cascade.cpp joint_space.cpp operational_space.cpp
  task_frame.cpp task_impedance.cpp critical_damping.cpp arm_sim.cpp admittance.cpp variable_impedance.cpp)
add_library(sinew::sinew_control ALIAS sinew_control)
target_include_directories(sinew_control PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(sinew_control PUBLIC sinew Eigen3::Eigen PRIVATE $<BUILD_INTERFACE:sinew_flags>)
target_compile_options(sinew_control PRIVATE -fno-semantic-interposition)
set_target_properties(sinew_control PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
install(TARGETS sinew_control EXPORT sinewTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
