// SPDX-License-Identifier: BSD-3-Clause
// `sinew workspace ROBOT --tip FRAME --samples N`: Monte-Carlo workspace of a frame (volume, its
// convergence, dexterous volume, bounding box), with a progress bar on a terminal and PLY / CSV export.
#include <unistd.h>

#include <cstdio>
#include <iostream>

#include "cli.hpp"
#include "sinew/ik/workspace.hpp"

namespace sinew::cli {

namespace {
struct WorkspaceArgs : RobotArgs {
  std::string tip, ply, csv;
  int samples = 100000;
  double voxel = 0.02, dexterous = 0.5;
  std::uint64_t seed = 1;
};

void run(const WorkspaceArgs& a) {
  const Model m = load_robot(a);
  WorkspaceOptions o;
  o.samples = a.samples;
  o.voxel = a.voxel;
  o.seed = a.seed;
  o.dexterous_fraction = a.dexterous;
  const bool bar = isatty(STDERR_FILENO) && !a.json;
  const WorkspaceResult w = sample_workspace(m, m.frame_id(a.tip), o, [&](double f) {
    if (!bar) return;
    const int n = static_cast<int>(f * 40);
    std::fprintf(stderr, "\r  [%.*s%*s] %3.0f %%", n, "########################################", 40 - n, "", 100 * f);
    if (f >= 1.0) std::fprintf(stderr, "\n");
  });
  if (!a.ply.empty()) write_workspace_ply(a.ply, w);
  if (!a.csv.empty()) write_workspace_csv(a.csv, w);
  if (a.json) {
    nlohmann::json conv = nlohmann::json::array();
    for (const auto& [n, v] : w.convergence) conv.push_back({{"samples", n}, {"volume", v}});
    const nlohmann::json out = {{"robot", m.name},
                                {"tip", a.tip},
                                {"samples", w.samples},
                                {"voxel", w.voxel},
                                {"voxels", w.voxels},
                                {"volume", w.volume},
                                {"dexterous_volume", w.dexterous_volume},
                                {"lower", {w.lower.x(), w.lower.y(), w.lower.z()}},
                                {"upper", {w.upper.x(), w.upper.y(), w.upper.z()}},
                                {"convergence", conv}};
    std::cout << out.dump(2) << "\n";
    return;
  }
  std::printf("workspace of '%s' on '%s': %d samples uniform in the joint limits, voxels of %.3g m\n", a.tip.c_str(),
              m.name.c_str(), w.samples, w.voxel);
  std::printf("  reachable volume   %.4g m^3 (%ld voxels)\n", w.volume, w.voxels);
  std::printf("  dexterous volume   %.4g m^3 (voxels reached with >= %.0f %% of 26 tool-axis directions)\n",
              w.dexterous_volume, 100 * a.dexterous);
  std::printf("  bounding box       [%.3f %.3f %.3f] .. [%.3f %.3f %.3f] m\n", w.lower.x(), w.lower.y(), w.lower.z(),
              w.upper.x(), w.upper.y(), w.upper.z());
  std::printf("  convergence        ");
  for (const auto& [n, v] : w.convergence) std::printf("%d: %.4g  ", n, v);
  std::printf("\n  (the volume still growing at the end means more samples are needed for this voxel size)\n");
}
}  // namespace

void setup_workspace(CLI::App& app) {
  auto args = std::make_shared<WorkspaceArgs>();
  CLI::App* cmd = app.add_subcommand("workspace", "Monte-Carlo workspace of a frame: volume, dexterity, point cloud");
  add_robot_args(*cmd, *args);
  cmd->add_option("--tip", args->tip, "frame whose workspace is sampled")->required();
  cmd->add_option("--samples", args->samples, "joint-space samples")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--voxel", args->voxel, "voxel edge (m)")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--dexterous", args->dexterous, "fraction of the 26 tool-axis directions for a dexterous voxel")
      ->check(CLI::Range(0.0, 1.0))->capture_default_str();
  cmd->add_option("--seed", args->seed, "random seed")->capture_default_str();
  cmd->add_option("--ply", args->ply, "write the point cloud as PLY");
  cmd->add_option("--csv", args->csv, "write the point cloud as CSV (x,y,z)");
  cmd->callback([args] { run(*args); });
}

}  // namespace sinew::cli
