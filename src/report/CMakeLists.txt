# sinew_report: the HTML report and the 3-D replay pages (the page scripts come from web/, bundled by
# the sinew_web target), and the sample run that writes both (`sinew report-example`).
find_package(nlohmann_json REQUIRED)
add_library(sinew_report SHARED page.cpp report.cpp replay.cpp robot.cpp example.cpp)
add_library(sinew::sinew_report ALIAS sinew_report)
target_include_directories(sinew_report PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(sinew_report PUBLIC sinew Eigen3::Eigen PRIVATE sinew_control nlohmann_json::nlohmann_json
                                          $<BUILD_INTERFACE:sinew_flags>)
target_compile_definitions(sinew_report PRIVATE
  SINEW_BUILD_WEB_DIR="${SINEW_WEB_BUNDLE_DIR}"
  SINEW_INSTALL_WEB_DIR="${CMAKE_INSTALL_FULL_DATADIR}/sinew/web")
target_compile_options(sinew_report PRIVATE -fno-semantic-interposition)
set_target_properties(sinew_report PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
install(TARGETS sinew_report EXPORT sinewTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
