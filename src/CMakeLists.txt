add_library(sinew SHARED
  spatial/so3.cpp spatial/se3.cpp spatial/se3_lie.cpp
  model/model.cpp model/builder.cpp model/configuration.cpp model/urdf.cpp model/dh.cpp model/poe.cpp
  kinematics/forward.cpp kinematics/jacobian.cpp kinematics/center_of_mass.cpp kinematics/analysis.cpp
  kinematics/screws.cpp
  dynamics/rnea.cpp dynamics/crba.cpp dynamics/cholesky.cpp dynamics/aba.cpp dynamics/coriolis.cpp
  dynamics/energy.cpp dynamics/centroidal.cpp dynamics/actuators.cpp
  dynamics/rnea_derivatives.cpp dynamics/aba_derivatives.cpp dynamics/contact_dynamics.cpp
  ik/numerical.cpp ik/redundancy.cpp ik/workspace.cpp ik/planar_analytic.cpp)
add_library(sinew::sinew ALIAS sinew)
target_include_directories(sinew PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(sinew PUBLIC Eigen3::Eigen PRIVATE $<BUILD_INTERFACE:sinew_flags>)
target_include_directories(sinew PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(sinew PRIVATE ${urdfdom_LIBRARIES} tinyxml2)
# Calls between the library's own functions may be inlined (no ELF interposition).
target_compile_options(sinew PRIVATE -fno-semantic-interposition)
set_target_properties(sinew PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
install(TARGETS sinew EXPORT sinewTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
add_subdirectory(rt)
add_subdirectory(qp)
add_subdirectory(fieldbus)
add_subdirectory(control)
add_subdirectory(contact)
add_subdirectory(report)
add_subdirectory(sim)
target_sources(sinew PRIVATE ik/analytic6r.cpp)
target_sources(sinew PRIVATE ik/sqp.cpp)
target_link_libraries(sinew PRIVATE sinew_qp)
target_sources(sinew PRIVATE ik/race.cpp)
add_subdirectory(demo)
