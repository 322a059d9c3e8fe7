# SPDX-License-Identifier: BSD-3-Clause
find_package(nlohmann_json REQUIRED)
sinew_add_test(test_report test_report.cpp test_replay.cpp LIBS sinew_tools nlohmann_json::nlohmann_json)
