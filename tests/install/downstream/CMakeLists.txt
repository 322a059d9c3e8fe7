# SPDX-License-Identifier: BSD-3-Clause
cmake_minimum_required(VERSION 3.25)
project(sinew_downstream CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(sinew 0.1 REQUIRED CONFIG)
add_executable(downstream main.cpp)
target_link_libraries(downstream PRIVATE sinew::sinew_dynamics)
