# SPDX-License-Identifier: BSD-3-Clause
sinew_add_test(test_peg_in_hole test_peg_in_hole.cpp LIBS sinew_tools)
