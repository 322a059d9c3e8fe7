# SPDX-License-Identifier: BSD-3-Clause
find_package(GTest REQUIRED)
include(GoogleTest)

# Every gtest binary is a dependency of sinew_gtests: the sanitizer job builds that target only.
add_custom_target(sinew_gtests)

# sinew_gtest(NAME source... [LIBS lib...] [PREFIX prefix]): one gtest binary linking LIBS, its
# tests registered one by one (ctest name PREFIX + suite.test, label gtest).
function(sinew_gtest name)
  cmake_parse_arguments(T "" "PREFIX" "LIBS" ${ARGN})
  add_executable(${name} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE sinew_flags GTest::gtest_main ${T_LIBS})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 TEST_PREFIX "${T_PREFIX}" PROPERTIES LABELS gtest)
  add_dependencies(sinew_gtests ${name})
endfunction()

# sinew_add_test(NAME source... [LIBS lib...]): a gtest binary against the whole library.
function(sinew_add_test name)
  cmake_parse_arguments(T "" "" "LIBS" ${ARGN})
  sinew_gtest(${name} ${T_UNPARSED_ARGUMENTS} LIBS sinew ${T_LIBS})
  target_compile_definitions(${name} PRIVATE SINEW_MODELS_DIR="${PROJECT_SOURCE_DIR}/models"
                                             SINEW_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
endfunction()

add_subdirectory(spatial)
add_subdirectory(model)
add_subdirectory(kinematics)
add_subdirectory(qp)
add_subdirectory(dynamics)
add_subdirectory(ik)
add_subdirectory(rt)
add_subdirectory(fieldbus)
add_subdirectory(control)
add_subdirectory(contact)
add_subdirectory(wbc)
add_subdirectory(locomotion)
add_subdirectory(report)
add_subdirectory(web)
add_subdirectory(sim)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/oracle/CMakeLists.txt)
  add_subdirectory(oracle)
endif()
add_subdirectory(architecture)
add_subdirectory(install)
if(SINEW_BUILD_PYTHON)
  add_subdirectory(python)
endif()
add_subdirectory(cli)
add_subdirectory(demo)
