# sinew_qp: the dense QP solver and the hierarchical QP (Eigen only, no robot types).
add_library(sinew_qp SHARED problem.cpp dual_active_set.cpp hot_start.cpp hierarchy.cpp)
add_library(sinew::sinew_qp ALIAS sinew_qp)
target_include_directories(sinew_qp PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(sinew_qp PUBLIC Eigen3::Eigen PRIVATE $<BUILD_INTERFACE:sinew_flags>)
target_compile_options(sinew_qp PRIVATE -fno-semantic-interposition)
set_target_properties(sinew_qp PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
install(TARGETS sinew_qp EXPORT sinewTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
