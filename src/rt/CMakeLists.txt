# sinew_rt: the real-time layer (loop, timing, budgets, lock-free exchange); no robot math.
find_package(Threads REQUIRED)
add_library(sinew_rt SHARED histogram.cpp stats.cpp setup.cpp loop.cpp cyclictest.cpp rt_check.cpp duration.cpp)
add_library(sinew::sinew_rt ALIAS sinew_rt)
target_include_directories(sinew_rt PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(sinew_rt PUBLIC Threads::Threads PRIVATE $<BUILD_INTERFACE:sinew_flags>)
set_target_properties(sinew_rt PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
install(TARGETS sinew_rt EXPORT sinewTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
