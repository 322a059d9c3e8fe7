# SPDX-License-Identifier: BSD-3-Clause
# A project that declares a layer with an upward dependency: configuring it must fail with the
# error of sinew_add_layer (test architecture_refuses_upward_dependency).
cmake_minimum_required(VERSION 3.25)
project(sinew_bad_layer CXX)
include(GNUInstallDirs)
add_library(sinew_flags INTERFACE)
include(${SINEW_SOURCE_DIR}/cmake/SinewLayers.cmake)
sinew_add_layer(core HEADER_ONLY)
sinew_add_layer(spatial SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/empty.cpp DEPS core)
sinew_add_layer(model SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/empty.cpp DEPS spatial)
sinew_add_layer(kinematics SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/empty.cpp DEPS model)
# contact sits beside dynamics, not below it: refused
sinew_add_layer(dynamics SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/empty.cpp DEPS kinematics contact)
