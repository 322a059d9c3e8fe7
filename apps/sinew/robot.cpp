// SPDX-License-Identifier: BSD-3-Clause
// Robot lookup for the command line: a path, or the name of a bundled model.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <regex>
#include <iostream>
#include <sstream>

#include "cli.hpp"
#include "sinew/error.hpp"
#include "sinew/model/configuration.hpp"
#include "sinew/model/urdf.hpp"
#include "tools/robots.hpp"

namespace sinew::cli {

namespace fs = std::filesystem;

void add_robot_args(CLI::App& cmd, RobotArgs& a) {
  cmd.add_option("robot", a.robot, "URDF file, or a bundled model name (ur5, panda, solo12, go2, talos_reduced, ...)")
      ->required();
  cmd.add_flag("--free-flyer", a.free_flyer, "add a floating root joint (q gets [x y z qx qy qz qw] first)");
  cmd.add_flag("--strict", a.strict, "treat loader warnings (e.g. non-physical inertias) as errors");
  cmd.add_flag("--json", a.json, "machine-readable output");
}

std::string resolve_robot(const std::string& arg) { return tools::find_robot(arg); }

Model load_robot(const RobotArgs& a, std::string* path_out) {
  const std::string path = resolve_robot(a.robot);
  if (path_out) *path_out = path;
  return load_urdf(path, UrdfOptions{a.free_flyer, a.strict});
}

namespace {
// CLI11 writes numbers in its messages with std::to_string ("0.000000 to 10000.000000", the
// largest double as 309 digits): each decimal number of the message in the shortest form.
std::string tidy_numbers(const std::string& msg) {
  static const std::regex number(R"((-?\d+\.\d+|\d{16,}))");
  std::string out;
  auto it = std::sregex_iterator(msg.begin(), msg.end(), number);
  std::size_t last = 0;
  for (; it != std::sregex_iterator(); ++it) {
    out += msg.substr(last, static_cast<std::size_t>(it->position()) - last);
    const double x = std::stod(it->str());
    char b[32];
    std::snprintf(b, sizeof b, "%g", x);
    out += std::abs(x) >= 1e300 ? (x > 0 ? "inf" : "-inf") : b;  // CLI11's "no bound" is the largest double
    last = static_cast<std::size_t>(it->position() + it->length());
  }
  return out + msg.substr(last);
}
}  // namespace

int run(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help: CLI11 prints it
    // every usage error is one line and exits 2, whatever CLI11's own code for its kind
    std::string where = "sinew", msg = e.what();
    for (const CLI::App* sub : app.get_subcommands()) where += " " + sub->get_name();
    if (app.get_subcommands().empty() && argc > 1 && argv[1][0] != '-') {
      std::string names;
      for (const CLI::App* sub : app.get_subcommands({})) names += (names.empty() ? "" : ", ") + sub->get_name();
      msg = "unknown subcommand '" + std::string(argv[1]) + "' (one of: " + names + ")";
    }
    std::cerr << "sinew: usage error: " << tidy_numbers(msg) << " (" << where << " --help)\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "sinew: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

nlohmann::json vector_json(const Eigen::Ref<const VectorX>& v) {
  nlohmann::json j = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (std::isfinite(v[i])) j.push_back(v[i]);
    else j.push_back(nullptr);  // JSON has no infinity: an unbounded limit is null
  }
  return j;
}

std::string fmt(double x, int precision) {
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  std::ostringstream os;
  os << std::fixed << std::setprecision(precision) << (std::abs(x) < 0.5 * std::pow(10.0, -precision) ? 0.0 : x);
  return os.str();
}

namespace {
VectorX finite_values(const std::vector<double>& values, const char* option) {
  VectorX x = Eigen::Map<const VectorX>(values.data(), static_cast<Eigen::Index>(values.size()));
  for (Eigen::Index i = 0; i < x.size(); ++i)
    if (!std::isfinite(x[i])) throw ArgumentError(std::string(option) + " entry " + std::to_string(i) + " is not a finite number");
  return x;
}
}  // namespace

VectorX configuration_arg(const Model& m, const std::vector<double>& values, const char* option) {
  if (values.empty()) return neutral(m);
  m.check_q(static_cast<Eigen::Index>(values.size()), option);
  const VectorX q = finite_values(values, option);
  if (!is_normalized(m, q, 1e-6)) throw ArgumentError(std::string(option) + ": a quaternion (x y z w) in it does not have unit norm");
  return q;
}

VectorX tangent_arg(const Model& m, const std::vector<double>& values, const char* option) {
  if (values.empty()) return VectorX::Zero(m.nv);
  m.check_v(static_cast<Eigen::Index>(values.size()), option);
  return finite_values(values, option);
}

std::function<void(double)> progress_bar(bool enabled) {
  if (!enabled || !isatty(STDERR_FILENO)) return [](double) {};
  return [](double f) {
    const int n = static_cast<int>(f * 40);
    std::fprintf(stderr, "\r  [%.*s%*s] %3.0f %%", n, "########################################", 40 - n, "", 100 * f);
    if (f >= 1.0) std::fprintf(stderr, "\r%60s\r", "");
  };
}

}  // namespace sinew::cli
