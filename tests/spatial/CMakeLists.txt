# SPDX-License-Identifier: BSD-3-Clause
sinew_add_test(test_spatial test_spatial.cpp)
