# SPDX-License-Identifier: BSD-3-Clause
sinew_add_layer(model SOURCES model.cpp builder.cpp configuration.cpp urdf.cpp srdf.cpp dh.cpp poe.cpp resources.cpp
                DEPS spatial PRIVATE_LIBS ${urdfdom_LIBRARIES} tinyxml2 ${CMAKE_DL_LIBS})
target_include_directories(sinew_model PRIVATE ${urdfdom_INCLUDE_DIRS})
