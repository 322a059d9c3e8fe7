# SPDX-License-Identifier: BSD-3-Clause
sinew_add_test(test_model test_urdf.cpp test_configuration.cpp test_builders.cpp test_srdf.cpp test_xml_depth.cpp test_urdf_inertia.cpp)
