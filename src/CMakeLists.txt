# SPDX-License-Identifier: BSD-3-Clause
# One subdirectory per layer, lowest first; each declares its target with sinew_add_layer
# (cmake/SinewLayers.cmake), which refuses a dependency the layer table does not allow.
sinew_add_layer(core HEADER_ONLY PUBLIC_LIBS Eigen3::Eigen)
# The layout of fixed-size Eigen members depends on the vector ISA (16, 32 or 64-byte alignment for
# SSE, AVX, AVX-512), and Eigen's allocator on the same value. Fixing both to the x86-64 maximum in
# the exported target makes sinew's types the same size for every consumer, whatever its flags.
target_compile_definitions(sinew_core INTERFACE EIGEN_MAX_ALIGN_BYTES=64 EIGEN_MAX_STATIC_ALIGN_BYTES=64)
foreach(layer spatial qp rt model kinematics dynamics ik control contact wbc locomotion sim fieldbus report)
  add_subdirectory(${layer})
endforeach()

# sinew::sinew: every installed layer, for users who want the whole library.
add_library(sinew INTERFACE)
add_library(sinew::sinew ALIAS sinew)
get_property(_layers GLOBAL PROPERTY SINEW_LAYER_TARGETS)
target_link_libraries(sinew INTERFACE ${_layers})
install(TARGETS sinew EXPORT sinewTargets)
