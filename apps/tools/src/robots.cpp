// SPDX-License-Identifier: BSD-3-Clause
// Robot lookup shared by the command and the Python module (tools/robots.hpp).
#include "tools/robots.hpp"

#include <cstdlib>
#include <filesystem>
#include <vector>

#include "sinew/error.hpp"
#include "sinew/model/resources.hpp"

namespace sinew::tools {
namespace {
namespace fs = std::filesystem;

std::vector<fs::path> model_dirs() {
  std::vector<fs::path> dirs;
  if (const char* env = std::getenv("SINEW_MODELS"); env && *env) dirs.emplace_back(env);
  dirs.emplace_back(resource_dir("models"));
  return dirs;
}

// The path, or "" when arg is neither a file nor a bundled model; `names` lists the bundled ones.
std::string lookup(const std::string& arg, std::string& names) {
  if (!arg.empty() && fs::is_regular_file(arg)) return arg;
  for (const auto& dir : model_dirs())
    for (const std::string& cand : {arg, arg + ".urdf", arg + "_robot.urdf"})
      if (!arg.empty() && fs::is_regular_file(dir / cand)) return (dir / cand).string();
  for (const auto& dir : model_dirs()) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec))
      if (e.path().extension() == ".urdf") names += (names.empty() ? "" : ", ") + e.path().stem().string();
    if (!names.empty()) break;
  }
  return "";
}
}  // namespace

std::string find_robot(const std::string& arg) {
  std::string names;
  const std::string path = lookup(arg, names);
  if (path.empty()) throw Error("'" + arg + "' is neither a file nor a bundled model (bundled: " + names + ")");
  return path;
}

BipedRobot find_biped(const std::string& arg, const std::string& option) {
  BipedRobot r;
  if (arg == "mujoco-humanoid") {
    r.path = "/usr/share/mujoco/model/humanoid/humanoid.xml", r.mjcf = true;  // Debian's libmujoco-samples
    if (!fs::exists(r.path)) throw ArgumentError(option + " mujoco-humanoid: " + r.path + " is missing (install libmujoco-samples)");
    return r;
  }
  if (fs::path(arg).extension() == ".xml") {
    if (!fs::is_regular_file(arg)) throw ArgumentError(option + ": no MJCF file '" + arg + "'");
    r.path = arg, r.mjcf = true;
    return r;
  }
  std::string names;
  r.path = lookup(arg, names);
  if (r.path.empty()) throw ArgumentError(option + ": '" + arg + "' is neither a file nor a bundled model (bundled: " + names + ")");
  const fs::path srdf = fs::path(r.path).replace_extension(".srdf");
  if (fs::exists(srdf)) r.srdf = srdf.string();
  return r;
}

}  // namespace sinew::tools
