// SPDX-License-Identifier: BSD-3-Clause
// The main job, as scenario tests: the simulated Panda inserts the peg to the required depth within
// the time with bounded contact forces, wherever the hole is within the random offset; it reports
// failure (never success) when the hole is out of reach or not where it searches; the outputs are
// written and consistent with the run.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tools/peg_in_hole.hpp"
#include "sinew/error.hpp"

using namespace sinew;
using namespace sinew::demo;

namespace {

PegInHoleConfig config(std::uint64_t seed) {
  PegInHoleConfig c;
  c.model_path = std::string(SINEW_MODELS_DIR) + "/panda_peg.urdf";
  c.seed = seed;
  return c;
}

std::vector<std::string> phase_names(const PegInHoleResult& r) {
  std::vector<std::string> v;
  for (const PhaseRecord& p : r.phases) v.push_back(p.name);
  return v;
}

class Insertion : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(Insertion, PegGoesInWithBoundedForces) {
  const PegInHoleConfig c = config(GetParam());
  const PegInHoleResult r = run_peg_in_hole(c);
  EXPECT_TRUE(r.success) << r.message;
  EXPECT_GE(r.insertion_depth, c.required_depth);
  EXPECT_LT(r.sim_time, c.duration);
  EXPECT_LT(r.peak_force, 25.0);
  EXPECT_EQ(r.sim_status, "running");
  const auto names = phase_names(r);
  ASSERT_GE(names.size(), 4u);
  EXPECT_EQ(names.front(), "approach");
  EXPECT_EQ(names.back(), "hold");
  if (GetParam() != 0) {
    EXPECT_GT((r.true_hole - c.hole).head<2>().norm(), 1e-4);  // the robot really had to search
    EXPECT_NE(std::find(names.begin(), names.end(), "search"), names.end());
  }
  // the tip ends in the true hole: laterally within the clearance of its centre
  const Eigen::Vector2d tip_xy = r.tip.bottomRows<1>().head<2>().transpose();
  EXPECT_LT((tip_xy - r.true_hole.head<2>()).cwiseAbs().maxCoeff(), c.clearance + 1e-4);
  // the torques respected the Panda's limits
  const Eigen::VectorXd limit = (Eigen::VectorXd(7) << 87, 87, 87, 87, 12, 12, 12).finished();
  for (Eigen::Index i = 0; i < r.tau.rows(); ++i) ASSERT_TRUE((r.tau.row(i).cwiseAbs().transpose().array() <= limit.array() + 1e-9).all()) << i;
}

INSTANTIATE_TEST_SUITE_P(Seeds, Insertion, ::testing::Values(0u, 1u, 2u, 5u, 17u));

TEST(PegInHole, HoleOutOfReachIsAFailure) {
  PegInHoleConfig c = config(0);
  c.hole = Vector3(1.2, 0.0, 0.0);  // the Panda reaches about 0.85 m
  const PegInHoleResult r = run_peg_in_hole(c);
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.message.find("out of reach"), std::string::npos) << r.message;
  EXPECT_EQ(r.insertion_depth, 0.0);
}

TEST(PegInHole, HoleBeyondTheSearchRadiusIsAFailure) {
  PegInHoleConfig c = config(0);
  c.hole_shift = Vector3(0.006, 0.0, 0.0);  // the block is 6 mm from where the robot searches
  const PegInHoleResult r = run_peg_in_hole(c);
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.message.find("hole not found"), std::string::npos) << r.message;
  EXPECT_LT(r.insertion_depth, 0.002);
}

TEST(PegInHole, RunsAreDeterministicAndBadInputIsRefused) {
  const PegInHoleResult a = run_peg_in_hole(config(2)), b = run_peg_in_hole(config(2));
  ASSERT_EQ(a.q.rows(), b.q.rows());
  EXPECT_EQ((a.q - b.q).cwiseAbs().maxCoeff(), 0.0);
  PegInHoleConfig c = config(0);
  c.clearance = 0.0;
  EXPECT_THROW(run_peg_in_hole(c), ArgumentError);
  c = config(0);
  c.model_path = std::string(SINEW_MODELS_DIR) + "/ur5_robot.urdf";
  EXPECT_THROW(run_peg_in_hole(c), ModelError);
}

TEST(PegInHole, OutputsHoldTheRun) {
  PegInHoleConfig c = config(1);
  c.record_every = 5;
  const PegInHoleResult r = run_peg_in_hole(c);
  const std::string dir = (std::filesystem::temp_directory_path() / "sinew-demo-test").string();
  const auto paths = write_peg_in_hole_outputs(c, r, dir);
  ASSERT_EQ(paths.size(), 3u);
  std::ifstream csv(paths[0]);
  std::string line;
  int lines = 0;
  while (std::getline(csv, line)) ++lines;
  EXPECT_EQ(lines, r.q.rows() + 1);
  std::ifstream html(paths[1]);
  const std::string page((std::istreambuf_iterator<char>(html)), {});
  EXPECT_NE(page.find("insertion depth"), std::string::npos);
  EXPECT_NE(page.find("search"), std::string::npos);
  EXPECT_EQ(page.find("http://"), std::string::npos);
  EXPECT_GT(std::filesystem::file_size(paths[2]), 10000u);
}

}  // namespace
