// SPDX-License-Identifier: BSD-3-Clause
// Numerical IK: random round trips FK -> IK -> FK on real arms (success verified by FK and the
// joint limits), partial targets, unreachable and invalid targets, no allocation in solve().
#include <gtest/gtest.h>

#include "alloc_counter.hpp"
#include "sinew/ik/numerical.hpp"
#include "sinew/kinematics/forward.hpp"
#include "sinew/model/urdf.hpp"
#include "sinew/spatial/se3_lie.hpp"
#include "sinew/spatial/so3.hpp"

using namespace sinew;

namespace {

// Reproducible options: bounded by restarts, not by time (the benchmark measures time).
IkOptions reproducible() {
  IkOptions o;
  o.time_budget = 1e9;
  o.max_restarts = 100;
  return o;
}

Model load(const char* file) { return load_urdf(std::string(SINEW_MODELS_DIR) + "/" + file); }

VectorX midpoint(const Model& m) {
  VectorX q = neutral(m);
  for (int k = 0; k < m.nq; ++k)
    if (std::isfinite(m.lower_position_limit[k]) && std::isfinite(m.upper_position_limit[k]))
      q[k] = 0.5 * (m.lower_position_limit[k] + m.upper_position_limit[k]);
  return q;
}

bool within_limits(const Model& m, const VectorX& q) {
  for (int k = 0; k < m.nq; ++k)
    if (q[k] < m.lower_position_limit[k] - 1e-12 || q[k] > m.upper_position_limit[k] + 1e-12) return false;
  return true;
}

SE3 fk(const Model& m, const VectorX& q, int frame) {
  Data d(m);
  forward_kinematics(m, d, q);
  return update_frame_placement(m, d, frame);
}

struct RoundTrip {
  const char* file;
  const char* tip;
  IkMethod method;
};

class IkRoundTrip : public ::testing::TestWithParam<RoundTrip> {};

TEST_P(IkRoundTrip, RandomTargetsAreReachedWithinLimits) {
  const Model m = load(GetParam().file);
  const int tip = m.frame_id(GetParam().tip);
  IkOptions opt = reproducible();
  opt.method = GetParam().method;
  IkSolver solver(m, opt);
  const VectorX seed = midpoint(m);
  int failures = 0;
  const int n = 200;
  for (int s = 0; s < n; ++s) {
    const VectorX q_goal = random_configuration(m, 1000 + s);
    IkTarget target;
    target.frame = tip;
    target.pose = fk(m, q_goal, tip);
    const IkResult& r = solver.solve(target, seed);
    ASSERT_TRUE(within_limits(m, r.q)) << "sample " << s;
    const Vector6 e = log6(target.pose.actInv(fk(m, r.q, tip))).vector();  // independent check by FK
    const bool ok = e.cwiseAbs().maxCoeff() < 1e-5;
    EXPECT_EQ(ok, r.status == IkStatus::Converged) << "sample " << s << " error " << e.cwiseAbs().maxCoeff();
    if (!ok) ++failures;
  }
  // LM with restarts must solve 99 %; plain DLS (every step taken, damping only near
  // singularities) is the textbook method and solves about 90-96 % here (measured).
  const int allowed = GetParam().method == IkMethod::LevenbergMarquardt ? n / 100 : n / 10;
  EXPECT_LE(failures, allowed) << failures << " of " << n << " not solved";
}

INSTANTIATE_TEST_SUITE_P(Arms, IkRoundTrip,
                         ::testing::Values(RoundTrip{"ur5_robot.urdf", "tool0", IkMethod::LevenbergMarquardt},
                                           RoundTrip{"panda.urdf", "panda_link8", IkMethod::LevenbergMarquardt},
                                           RoundTrip{"ur5_robot.urdf", "tool0", IkMethod::DampedLeastSquares},
                                           RoundTrip{"panda.urdf", "panda_link8", IkMethod::DampedLeastSquares}),
                         [](const auto& info) {
                           std::string n = std::string(info.param.file).substr(0, 4) +
                                           (info.param.method == IkMethod::LevenbergMarquardt ? "_lm" : "_dls");
                           return n;
                         });

TEST(Ik, PartialTargets) {
  const Model m = load("panda.urdf");
  const int tip = m.frame_id("panda_link8");
  IkSolver solver(m, reproducible());
  for (int s = 0; s < 20; ++s) {
    const SE3 goal = fk(m, random_configuration(m, 77 + s), tip);
    IkTarget t{tip, goal, IkTarget::Mode::Position};
    const IkResult& r = solver.solve(t, midpoint(m));
    ASSERT_EQ(r.status, IkStatus::Converged);
    EXPECT_LT((fk(m, r.q, tip).translation - goal.translation).cwiseAbs().maxCoeff(), 1e-5);
    t.mode = IkTarget::Mode::Orientation;
    const IkResult& r2 = solver.solve(t, midpoint(m));
    ASSERT_EQ(r2.status, IkStatus::Converged);
    EXPECT_LT(log3(goal.rotation.transpose() * fk(m, r2.q, tip).rotation).cwiseAbs().maxCoeff(), 1e-5);
  }
}

TEST(Ik, UnreachableAndInvalidTargets) {
  const Model m = load("ur5_robot.urdf");
  const int tip = m.frame_id("tool0");
  IkOptions opt;
  opt.time_budget = 0.005;
  IkSolver solver(m, opt);
  IkTarget far{tip, SE3(Matrix3::Identity(), Vector3(5, 0, 0)), IkTarget::Mode::Position};
  const IkResult& r = solver.solve(far, midpoint(m));
  EXPECT_EQ(r.status, IkStatus::NotConverged);
  EXPECT_TRUE(within_limits(m, r.q));
  // the best it found is as close as the arm reaches (about 0.95 m from the shoulder)
  EXPECT_NEAR(r.error, (fk(m, r.q, tip).translation - far.pose.translation).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_GT(r.error, 3.0);
  IkTarget bad = far;
  bad.pose.translation.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(solver.solve(bad, midpoint(m)).status, IkStatus::InvalidTarget);
  IkTarget bad_frame = far;
  bad_frame.frame = m.nframes();
  EXPECT_EQ(solver.solve(bad_frame, midpoint(m)).status, IkStatus::InvalidTarget);
  EXPECT_EQ(solver.solve(far, VectorX::Zero(3)).status, IkStatus::InvalidTarget);
}

TEST(Ik, SolveDoesNotAllocate) {
  const Model m = load("panda.urdf");
  const int tip = m.frame_id("panda_link8");
  IkSolver solver(m);
  const VectorX seed = midpoint(m);
  IkTarget t{tip, fk(m, random_configuration(m, 5), tip)};
  IkTarget far{tip, SE3(Matrix3::Identity(), Vector3(4, 0, 0))};
  test::Counter c;
  solver.solve(t, seed);
  solver.solve(far, seed);
  solver.options().method = IkMethod::DampedLeastSquares;
  solver.solve(t, seed);
  EXPECT_EQ(c.count(), 0);
}

}  // namespace

TEST(Ik, ChainKeepsOtherJointsAtTheSeed) {
  const Model m = load("talos_reduced.urdf");
  const int base = m.frame_id("torso_2_link"), tip = m.frame_id("gripper_left_base_link");
  IkSolver solver(m, reproducible());
  solver.set_chain(base, tip);
  const VectorX seed = midpoint(m);
  int solved = 0;
  for (int s = 0; s < 20; ++s) {
    VectorX q_goal = seed;
    const VectorX r = random_configuration(m, 900 + s);
    for (int k = 1; k <= 7; ++k) {  // the left arm
      const int iq = m.joints[m.joint_id("arm_left_" + std::to_string(k) + "_joint")].idx_q;
      q_goal[iq] = r[iq];
    }
    IkTarget t{tip, fk(m, q_goal, tip)};
    const IkResult& res = solver.solve(t, seed);
    if (res.status != IkStatus::Converged) continue;
    ++solved;
    for (int i = 1; i < m.njoints(); ++i) {
      const std::string& name = m.joints[i].name;
      if (name.rfind("arm_left_", 0) == 0) continue;
      EXPECT_EQ(res.q[m.joints[i].idx_q], seed[m.joints[i].idx_q]) << name << " moved";
    }
  }
  EXPECT_GE(solved, 19);
}
