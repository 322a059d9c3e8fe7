// SPDX-License-Identifier: BSD-3-Clause
#include "tools/walk.hpp"
namespace sinew::tools {
std::vector<std::string> write_walk_outputs(const WalkConfig&, const WalkResult&, const std::string&) { return {}; }
}  // namespace sinew::tools
