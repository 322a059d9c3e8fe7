# SPDX-License-Identifier: BSD-3-Clause
# The HTML report and the 3-D replay pages; the page scripts come from web/ (the sinew_web target
# bundles them into share/sinew/web of the build tree and of the install).
find_package(nlohmann_json REQUIRED)
sinew_add_layer(report SOURCES page.cpp report.cpp replay.cpp robot.cpp DEPS model
                PRIVATE_LIBS nlohmann_json::nlohmann_json)
