find_package(GTest REQUIRED)
include(GoogleTest)

# sinew_add_test(NAME source... [LIBS lib...]): one gtest binary, registered test by test.
function(sinew_add_test name)
  cmake_parse_arguments(T "" "" "LIBS" ${ARGN})
  add_executable(${name} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE sinew sinew_flags GTest::gtest_main ${T_LIBS})
  target_compile_definitions(${name} PRIVATE SINEW_MODELS_DIR="${PROJECT_SOURCE_DIR}/models"
                                             SINEW_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(spatial)
add_subdirectory(model)
add_subdirectory(kinematics)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/oracle/CMakeLists.txt)
  add_subdirectory(oracle)
endif()
add_subdirectory(install)
if(SINEW_BUILD_PYTHON)
  add_subdirectory(python)
endif()
add_subdirectory(cli)
