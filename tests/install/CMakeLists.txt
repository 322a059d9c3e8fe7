# Installs sinew into a scratch prefix, then builds and runs a separate project that uses
# find_package(sinew) and links sinew::sinew: the CMake package works for a downstream user.
add_test(NAME install_downstream
  COMMAND ${CMAKE_COMMAND} -DBINARY_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/downstream
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work -DMODELS_DIR=${PROJECT_SOURCE_DIR}/models
          -DGENERATOR=${CMAKE_GENERATOR} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_install_test.cmake)
set_tests_properties(install_downstream PROPERTIES TIMEOUT 600)
