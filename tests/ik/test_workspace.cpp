// SPDX-License-Identifier: BSD-3-Clause
// Monte-Carlo workspace: a spherical-shell arm whose reachable volume is known in closed form,
// convergence, dexterity, and the exported files.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "sinew/error.hpp"
#include "sinew/ik/workspace.hpp"
#include "sinew/model/urdf.hpp"

using namespace sinew;

namespace {

// yaw (z, full turn) -> pitch (y, +-90 deg) -> prismatic extension along x in [r0, r1]: the tip
// reaches the spherical shell r0 <= |p| <= r1, volume 4/3 pi (r1^3 - r0^3).
const char* kShellArm = R"(<robot name="shell">
  <link name="base"/><link name="l1"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="l2"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="tip"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="yaw" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/><limit lower="-3.141592653589793" upper="3.141592653589793" effort="1" velocity="1"/></joint>
  <joint name="pitch" type="revolute"><parent link="l1"/><child link="l2"/><axis xyz="0 1 0"/><limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="1" velocity="1"/></joint>
  <joint name="reach" type="prismatic"><parent link="l2"/><child link="tip"/><axis xyz="1 0 0"/><limit lower="0.2" upper="0.5" effort="1" velocity="1"/></joint>
</robot>)";

TEST(Workspace, ShellVolumeConverges) {
  const Model m = load_urdf_string(kShellArm);
  WorkspaceOptions o;
  o.samples = 2000000;
  o.voxel = 0.02;
  const WorkspaceResult w = sample_workspace(m, m.frame_id("tip"), o);
  const double exact = 4.0 / 3.0 * M_PI * (std::pow(0.5, 3) - std::pow(0.2, 3));
  // half a voxel layer on the two boundary spheres: 2 pi (r0^2 + r1^2) h, an upper bound of the bias
  const double boundary = 2 * M_PI * (0.2 * 0.2 + 0.5 * 0.5) * o.voxel;
  EXPECT_GT(w.volume, 0.95 * exact);
  EXPECT_LT(w.volume, exact + boundary);
  for (size_t k = 1; k < w.convergence.size(); ++k) EXPECT_GE(w.convergence[k].second, w.convergence[k - 1].second);
  EXPECT_EQ(w.convergence.back().first, o.samples);
  EXPECT_NEAR(w.upper.norm(), std::sqrt(3.0) * 0.5, 0.5);  // bounding box of the sphere of radius 0.5
  EXPECT_LE(w.upper.maxCoeff(), 0.5 + 1e-9);
  EXPECT_GE(w.lower.minCoeff(), -0.5 - 1e-9);
  // one tool direction per position: nowhere dexterous
  EXPECT_EQ(w.dexterous_voxels, 0);
}

TEST(Workspace, ArmIsDexterousSomewhereAndFilesAreWritten) {
  const Model m = load_urdf(std::string(SINEW_MODELS_DIR) + "/panda.urdf");
  WorkspaceOptions o;
  o.samples = 200000;
  o.voxel = 0.1;
  o.max_points = 1000;
  o.dexterous_fraction = 0.25;
  int calls = 0;
  const WorkspaceResult w = sample_workspace(m, m.frame_id("panda_link8"), o, [&](double) { ++calls; });
  EXPECT_GT(w.dexterous_volume, 0.0);
  EXPECT_LT(w.dexterous_volume, w.volume);
  EXPECT_EQ(calls, 100);
  EXPECT_LE(static_cast<int>(w.points.size()), 1000);
  const std::string ply = testing::TempDir() + "/ws.ply", csv = testing::TempDir() + "/ws.csv";
  write_workspace_ply(ply, w);
  write_workspace_csv(csv, w);
  std::ifstream fp(ply), fc(csv);
  std::string line;
  int lines = 0;
  while (std::getline(fc, line)) ++lines;
  EXPECT_EQ(lines, static_cast<int>(w.points.size()) + 1);
  std::getline(fp, line);
  EXPECT_EQ(line, "ply");
  EXPECT_THROW(write_workspace_csv("/nonexistent/dir/ws.csv", w), Error);
  EXPECT_THROW(sample_workspace(m, -1, o), ArgumentError);
}

}  // namespace
