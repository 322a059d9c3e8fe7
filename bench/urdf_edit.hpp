// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Internal to the benchmarks: URDF copies with some links and joints removed (panda without its
// fingers, so that sinew, KDL and MuJoCo all model the same 7-DoF arm + hand).
#include <string>
#include <vector>

namespace sinew::bench {

/// Writes a copy of the URDF without the named <link> and <joint> elements to a temporary file and
/// returns its path (the caller removes it). Throws sinew::ModelError when the file is unreadable or
/// a name is not found.
std::string write_urdf_without(const std::string& urdf_path, const std::vector<std::string>& names);

}  // namespace sinew::bench
