# sinew_demo: the main job of `sinew demo` (an arm inserting a peg by touch in the simulator) and its
# outputs. It wires the control layer to the simulator; neither knows the other.
add_library(sinew_demo SHARED peg_in_hole_scene.cpp peg_in_hole_task.cpp peg_in_hole_run.cpp peg_in_hole_outputs.cpp)
add_library(sinew::sinew_demo ALIAS sinew_demo)
target_include_directories(sinew_demo PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(sinew_demo PUBLIC sinew sinew_control sinew_sim sinew_report PRIVATE $<BUILD_INTERFACE:sinew_flags>)
set_target_properties(sinew_demo PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
install(TARGETS sinew_demo EXPORT sinewTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
