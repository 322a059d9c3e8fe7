find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
add_executable(sinew_cli sinew/main.cpp sinew/robot.cpp sinew/info.cpp sinew/fk.cpp sinew/dyn.cpp sinew/bench.cpp
  sinew/rt_check.cpp)
set_target_properties(sinew_cli PROPERTIES OUTPUT_NAME sinew)
target_link_libraries(sinew_cli PRIVATE sinew sinew_flags CLI11::CLI11 nlohmann_json::nlohmann_json)
target_link_libraries(sinew_cli PRIVATE sinew_rt)
target_sources(sinew_cli PRIVATE sinew/qp.cpp)
target_link_libraries(sinew_cli PRIVATE sinew_qp_bench)
target_compile_definitions(sinew_cli PRIVATE
  SINEW_BUILD_MODELS_DIR="${PROJECT_SOURCE_DIR}/models"
  SINEW_INSTALL_MODELS_DIR="${CMAKE_INSTALL_FULL_DATADIR}/sinew/models")
if(TARGET sinew_bench_kin)
  target_link_libraries(sinew_cli PRIVATE sinew_bench_kin)
  target_compile_definitions(sinew_cli PRIVATE SINEW_HAVE_BENCH=1)
endif()
install(TARGETS sinew_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
