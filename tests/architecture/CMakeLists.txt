# SPDX-License-Identifier: BSD-3-Clause
# The layer rule of docs/architecture.md: on the sources, on a tree built to break it, and on the
# configure step of a layer with a sideways dependency (the install side is in tests/install).
set(_check ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py)
add_test(NAME architecture_layers COMMAND ${PYTHON_EXECUTABLE} ${_check} sources ${PROJECT_SOURCE_DIR})
add_test(NAME architecture_checker_finds_violations
         COMMAND ${PYTHON_EXECUTABLE} ${_check} sources ${CMAKE_CURRENT_SOURCE_DIR}/bad_tree)
set_tests_properties(architecture_checker_finds_violations PROPERTIES PASS_REGULAR_EXPRESSION
  "layer model may not include sinew/dynamics/rnea.hpp.*includes the tools library.*3 violations")
add_test(NAME architecture_refuses_sideways_dependency
         COMMAND ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_SOURCE_DIR}/bad_layer -B ${CMAKE_CURRENT_BINARY_DIR}/bad_layer
                 -DSINEW_SOURCE_DIR=${PROJECT_SOURCE_DIR})
set_tests_properties(architecture_refuses_sideways_dependency PROPERTIES PASS_REGULAR_EXPRESSION
  "layer dynamics may not use layer contact")
