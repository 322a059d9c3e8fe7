# sinew_contact: collision geometry and detection, friction cones (collision part), and the
# contact problem and its solvers (added by their own target_sources line below).
add_library(sinew_contact SHARED geometry.cpp collision_world.cpp primitives.cpp box_box.cpp manifold.cpp
  convex_pairs.cpp gjk_epa.cpp friction_cone.cpp)
add_library(sinew::sinew_contact ALIAS sinew_contact)
target_include_directories(sinew_contact PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(sinew_contact PUBLIC sinew Eigen3::Eigen PRIVATE $<BUILD_INTERFACE:sinew_flags>)
target_compile_options(sinew_contact PRIVATE -fno-semantic-interposition)
set_target_properties(sinew_contact PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
install(TARGETS sinew_contact EXPORT sinewTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# contact problem and solvers (assemble, convex soft contact, PGS, Lemke) and the softness mapping
target_sources(sinew_contact PRIVATE problem.cpp solver_convex.cpp tree_cholesky.cpp solver_pgs.cpp solver_lemke.cpp lcp.cpp
  softness.cpp)
