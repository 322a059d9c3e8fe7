// SPDX-License-Identifier: BSD-3-Clause
// `sinew fk ROBOT --q ...`: placements of every frame (or one) at a configuration.
#include <iostream>

#include "cli.hpp"
#include "sinew/error.hpp"
#include "sinew/kinematics/forward.hpp"
#include "sinew/spatial/so3.hpp"

namespace sinew::cli {

namespace {
struct FkArgs : RobotArgs {
  std::vector<double> q;
  std::vector<std::string> frames;
};

nlohmann::json frame_json(const std::string& name, const SE3& M) {
  const Quaternion Q = quaternion_from_matrix(M.rotation);
  nlohmann::json rot = nlohmann::json::array();
  for (int r = 0; r < 3; ++r) rot.push_back({M.rotation(r, 0), M.rotation(r, 1), M.rotation(r, 2)});
  return {{"name", name},
          {"translation", {M.translation.x(), M.translation.y(), M.translation.z()}},
          {"rotation", rot},
          {"quaternion", {Q.x(), Q.y(), Q.z(), Q.w()}}};
}

void run(const FkArgs& a) {
  const Model m = load_robot(a);
  const VectorX q = configuration_arg(m, a.q);
  std::vector<int> ids;
  for (const auto& name : a.frames) ids.push_back(m.frame_id(name));
  if (ids.empty())
    for (int f = 0; f < m.nframes(); ++f) ids.push_back(f);
  Data d(m);
  forward_kinematics(m, d, q);
  update_frame_placements(m, d);
  if (a.json) {
    nlohmann::json out = {{"name", m.name}, {"q", vector_json(q)}, {"frames", nlohmann::json::array()}};
    for (int f : ids) out["frames"].push_back(frame_json(m.frames[f].name, d.oMf[f]));
    std::cout << out.dump(2) << "\n";
    return;
  }
  std::cout << "frame placements of '" << m.name << "' in the world frame (metres; quaternion x y z w)\n"
            << "at q = [";
  for (Eigen::Index i = 0; i < q.size(); ++i) std::cout << (i ? " " : "") << fmt(q[i], 4);
  std::cout << "]" << (a.q.empty() ? " (neutral: pass --q with " + std::to_string(m.nq) + " values)" : "") << "\n\n";
  std::printf("  %-32s %10s %10s %10s   %9s %9s %9s %9s\n", "frame", "x", "y", "z", "qx", "qy", "qz", "qw");
  for (int f : ids) {
    const SE3& M = d.oMf[f];
    const Quaternion Q = quaternion_from_matrix(M.rotation);
    std::printf("  %-32s %10s %10s %10s   %9s %9s %9s %9s\n", m.frames[f].name.c_str(), fmt(M.translation.x(), 5).c_str(),
                fmt(M.translation.y(), 5).c_str(), fmt(M.translation.z(), 5).c_str(), fmt(Q.x(), 5).c_str(),
                fmt(Q.y(), 5).c_str(), fmt(Q.z(), 5).c_str(), fmt(Q.w(), 5).c_str());
  }
}
}  // namespace

void setup_fk(CLI::App& app) {
  auto args = std::make_shared<FkArgs>();
  CLI::App* cmd = app.add_subcommand("fk", "print frame placements at a configuration q (model q order)");
  add_robot_args(*cmd, *args);
  cmd->add_option("--q", args->q, "configuration, nq values in the model's q order (space or comma separated)")
      ->delimiter(',')
      ->allow_extra_args();
  cmd->add_option("--frame", args->frames, "only these frames (repeatable)");
  cmd->callback([args] { run(*args); });
}

}  // namespace sinew::cli
