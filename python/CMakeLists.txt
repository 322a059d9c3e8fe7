# SPDX-License-Identifier: BSD-3-Clause
# Python module `sinew` for Debian's /usr/bin/python3 (pybind11 and numpy from Debian).
if(NOT PYTHON_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python used for the bindings" FORCE)
endif()
find_package(pybind11 REQUIRED CONFIG)
pybind11_add_module(sinew_py NO_EXTRAS module.cpp bind_spatial.cpp bind_model.cpp bind_kinematics.cpp
  bind_dynamics.cpp bind_ik.cpp bind_qp.cpp bind_rt.cpp bind_control.cpp bind_interaction.cpp bind_contact.cpp
  bind_contact_solvers.cpp bind_report.cpp bind_sim.cpp bind_demo.cpp bind_wbc.cpp bind_locomotion.cpp bind_locomotion_dcm.cpp bind_locomotion_mpc.cpp
  bind_walk.cpp bind_hop.cpp
  bind_quadruped.cpp bind_trot.cpp)
set_target_properties(sinew_py PROPERTIES OUTPUT_NAME sinew LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(sinew_py PRIVATE sinew sinew_tools sinew_flags)
set(SINEW_PYTHONPATH ${CMAKE_CURRENT_BINARY_DIR} CACHE INTERNAL "")
install(TARGETS sinew_py LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages)
