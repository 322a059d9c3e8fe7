# SPDX-License-Identifier: BSD-3-Clause
# The install, relocated, used by a downstream project with two sets of flags, by pkg-config, by
# the command and by Python (run_install_test.sh). The -march=native library combination is
# skipped under the sanitizers (a second instrumented build would add nothing but time).
if(SINEW_SANITIZE)
  set(_native 0)
else()
  set(_native 1)
endif()
add_test(NAME install_downstream
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_install_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/work ${CMAKE_GENERATOR} ${PYTHON_EXECUTABLE} ${_native})
set_tests_properties(install_downstream PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE)
