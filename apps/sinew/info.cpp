// SPDX-License-Identifier: BSD-3-Clause
// `sinew info ROBOT`: the kinematic tree, sizes, mass and frame names.
#include <iostream>

#include "cli.hpp"

namespace sinew::cli {

namespace {
struct InfoArgs : RobotArgs {};

nlohmann::json info_json(const Model& m, const std::string& path) {
  nlohmann::json j;
  j["name"] = m.name;
  j["file"] = path;
  j["nq"] = m.nq;
  j["nv"] = m.nv;
  j["mass"] = m.total_mass();
  j["joints"] = nlohmann::json::array();
  for (int i = 1; i < m.njoints(); ++i) {
    const JointModel& jm = m.joints[i];
    nlohmann::json o;
    o["name"] = jm.name;
    o["type"] = joint_type_name(jm.type, jm.unbounded);
    o["parent"] = m.joints[jm.parent].name;
    o["nq"] = jm.nq;
    o["nv"] = jm.nv;
    o["idx_q"] = jm.idx_q;
    o["idx_v"] = jm.idx_v;
    o["lower"] = vector_json(m.lower_position_limit.segment(jm.idx_q, jm.nq));
    o["upper"] = vector_json(m.upper_position_limit.segment(jm.idx_q, jm.nq));
    o["velocity_limit"] = vector_json(m.velocity_limit.segment(jm.idx_v, jm.nv));
    o["effort_limit"] = vector_json(m.effort_limit.segment(jm.idx_v, jm.nv));
    if (is_revolute(jm.type) || is_prismatic(jm.type)) o["axis"] = vector_json(jm.axis);
    j["joints"].push_back(o);
  }
  j["mimics"] = nlohmann::json::array();
  for (const Mimic& mm : m.mimics)
    j["mimics"].push_back({{"joint", m.joints[mm.joint].name}, {"mimicked", m.joints[mm.mimicked].name},
                           {"multiplier", mm.multiplier}, {"offset", mm.offset}});
  j["frames"] = nlohmann::json::array();
  for (const Frame& f : m.frames) j["frames"].push_back(f.name);
  j["warnings"] = m.warnings;
  return j;
}

void print_info(const Model& m, const std::string& path) {
  std::cout << "robot '" << m.name << "' from " << path << "\n"
            << "  nq = " << m.nq << " (configuration size), nv = " << m.nv << " (velocity size), "
            << m.njoints() - 1 << " moving joints, total mass " << fmt(m.total_mass(), 4) << " kg\n\n";
  std::printf("  %-3s %-28s %-11s %-24s %-18s %10s %10s\n", "#", "joint", "type", "parent", "axis", "lower",
              "upper");
  for (int i = 1; i < m.njoints(); ++i) {
    const JointModel& j = m.joints[i];
    std::string axis = "-", lo = "-", hi = "-";
    if (is_revolute(j.type) || is_prismatic(j.type)) {
      axis = "[" + fmt(j.axis.x(), 3) + " " + fmt(j.axis.y(), 3) + " " + fmt(j.axis.z(), 3) + "]";
      lo = fmt(m.lower_position_limit[j.idx_q], 4);
      hi = fmt(m.upper_position_limit[j.idx_q], 4);
    }
    std::printf("  %-3d %-28s %-11s %-24s %-18s %10s %10s\n", i, j.name.c_str(), joint_type_name(j.type, j.unbounded),
                m.joints[j.parent].name.c_str(), axis.c_str(), lo.c_str(), hi.c_str());
  }
  if (!m.mimics.empty()) {
    std::cout << "\n  mimic joints (kept as independent coordinates; apply_mimic() enforces them):\n";
    for (const Mimic& mm : m.mimics)
      std::cout << "    " << m.joints[mm.joint].name << " = " << mm.multiplier << " * " << m.joints[mm.mimicked].name
                << " + " << mm.offset << "\n";
  }
  std::cout << "\n  " << m.nframes() << " frames (links, joints, fixed joints):\n";
  std::string line = "   ";
  for (const Frame& f : m.frames) {
    if (line.size() + f.name.size() > 100) {
      std::cout << line << "\n";
      line = "   ";
    }
    line += " " + f.name;
  }
  std::cout << line << "\n";
  if (!m.warnings.empty()) {
    std::cout << "\n  warnings:\n";
    for (const auto& w : m.warnings) std::cout << "    " << w << "\n";
  }
}
}  // namespace

void setup_info(CLI::App& app) {
  auto args = std::make_shared<InfoArgs>();
  CLI::App* cmd = app.add_subcommand("info", "print the kinematic tree, nq, nv, total mass and frame names");
  add_robot_args(*cmd, *args);
  cmd->callback([args] {
    std::string path;
    const Model m = load_robot(*args, &path);
    if (args->json) std::cout << info_json(m, path).dump(2) << "\n";
    else print_info(m, path);
  });
}

}  // namespace sinew::cli
