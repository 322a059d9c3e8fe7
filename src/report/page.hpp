// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// What the report and the replay page share: the bundled script, base64 float arrays, and one
// self-contained HTML page (script and data inlined, nothing loaded from anywhere).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sinew/report/report.hpp"

namespace sinew::report::detail {

/// Base64 of the values as little-endian float32 (float64), the layout web/src/common.js decodes.
std::string base64_f32(const std::vector<float>& values);
std::string base64_f64(const std::vector<double>& values);

/// `<!doctype html>` page: the title, the data as <script type="application/json" id="sinew-data">
/// and the bundle web_dir()/bundle inlined. Throws Error naming the bundle when it is missing.
std::string page(const std::string& title, const nlohmann::json& data, const std::string& bundle);

/// Writes text to path; Error naming the path when it cannot.
void write_file(const std::string& path, const std::string& text);

/// ArgumentError unless x is finite; what names the value in the message.
void check_finite(double x, const std::string& what);

/// ArgumentError unless the phase's times are finite and in order.
void check_phase(const Phase& p);
/// [{name, t_start, t_end}] for the data block.
nlohmann::json phases_json(const std::vector<Phase>& phases);

}  // namespace sinew::report::detail
