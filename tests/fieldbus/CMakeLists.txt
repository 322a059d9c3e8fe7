# SPDX-License-Identifier: BSD-3-Clause
# fieldbus tests link only sinew_fieldbus (no sinew core).
function(sinew_fieldbus_add_test name)
  sinew_gtest(${name} ${ARGN} LIBS sinew_fieldbus)
endfunction()

sinew_fieldbus_add_test(test_fieldbus test_frame.cpp test_cia402.cpp test_master.cpp)
sinew_fieldbus_add_test(test_fieldbus_allocation test_fieldbus_allocation.cpp ../common/alloc_counter.cpp)
target_include_directories(test_fieldbus_allocation PRIVATE ../common)
sinew_fieldbus_add_test(test_veth test_veth.cpp)

# the `sinew rt-check` / `sinew bus` commands and the Python bindings of both layers
if(SINEW_BUILD_PYTHON)
  add_test(NAME rt_bus_pytest
    COMMAND ${PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_rt_bus_py.py)
  set_tests_properties(rt_bus_pytest PROPERTIES
    ENVIRONMENT "SINEW_CLI=$<TARGET_FILE:sinew_cli>;PYTHONPATH=${SINEW_PYTHONPATH};PYTHONDONTWRITEBYTECODE=1")
endif()
