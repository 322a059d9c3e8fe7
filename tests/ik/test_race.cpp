// SPDX-License-Identifier: BSD-3-Clause
// SQP IK and the racing solver: round trips FK -> IK -> FK on UR5 and panda within limits, each
// mode returns what it promises (on the deterministic interleaved variant with restart caps),
// the loser is stopped, invalid input gives a status, no allocation in solve().
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "alloc_counter.hpp"
#include "sinew/ik/race.hpp"
#include "sinew/ik/sqp.hpp"
#include "sinew/kinematics/forward.hpp"
#include "sinew/kinematics/jacobian.hpp"
#include "sinew/model/urdf.hpp"
#include "sinew/spatial/se3_lie.hpp"

using namespace sinew;

namespace {

struct Arm {
  Model m;
  int base, tip;
};

Arm load(const std::string& file, const std::string& base, const std::string& tip) {
  Model m = load_urdf(std::string(SINEW_MODELS_DIR) + "/" + file);
  const int b = m.frame_id(base), t = m.frame_id(tip);
  return {std::move(m), b, t};
}
std::vector<int> chain_q(const Arm& a) {
  std::vector<int> out;
  const auto& below = a.m.supports[a.m.frames[a.base].parent_joint];
  for (int j : a.m.supports[a.m.frames[a.tip].parent_joint])
    if (std::find(below.begin(), below.end(), j) == below.end()) out.push_back(a.m.joints[j].idx_q);
  return out;
}

Arm ur5() { return load("ur5_robot.urdf", "base_link", "tool0"); }
Arm panda() { return load("panda.urdf", "panda_link0", "panda_link8"); }

SE3 fk(const Model& m, const VectorX& q, int f) {
  Data d(m);
  forward_kinematics(m, d, q);
  return update_frame_placement(m, d, f);
}

VectorX middle(const Model& m) {
  VectorX q = neutral(m);
  for (int k = 0; k < m.nq; ++k)
    if (std::isfinite(m.lower_position_limit[k]) && std::isfinite(m.upper_position_limit[k]))
      q[k] = 0.5 * (m.lower_position_limit[k] + m.upper_position_limit[k]);
  return q;
}

void expect_solution(const Model& m, const VectorX& q, int tip, const SE3& goal, double tol) {
  EXPECT_LT(log6(goal.actInv(fk(m, q, tip))).vector().cwiseAbs().maxCoeff(), tol);
  for (int k = 0; k < m.nq; ++k) {
    EXPECT_GE(q[k], m.lower_position_limit[k] - 1e-12);
    EXPECT_LE(q[k], m.upper_position_limit[k] + 1e-12);
  }
}

void sqp_round_trips(const Arm& a) {
  SqpIkOptions o;
  o.time_budget = 1e9;  // bounded by restarts, not time
  o.max_restarts = 200;
  SqpIkSolver s(a.m, o);
  s.set_chain(a.base, a.tip);
  std::uint64_t rng = 21;
  IkTarget t;
  t.frame = a.tip;
  for (int i = 0; i < 40; ++i) {
    const VectorX q = random_configuration(a.m, rng + 1000 * i);
    t.pose = fk(a.m, q, a.tip);
    const IkResult& r = s.solve(t, middle(a.m));
    ASSERT_EQ(r.status, IkStatus::Converged) << i;
    expect_solution(a.m, r.q, a.tip, t.pose, 1e-5);
  }
}

TEST(SqpIk, Ur5RoundTrips) { sqp_round_trips(ur5()); }
TEST(SqpIk, PandaRoundTrips) { sqp_round_trips(panda()); }

TEST(SqpIk, SlidesAlongLimits) {
  // goals whose answer has joints at their limits: reached, never beyond them
  const Arm a = panda();
  SqpIkOptions o;
  o.time_budget = 1e9;
  o.max_restarts = 200;
  SqpIkSolver s(a.m, o);
  IkTarget t;
  t.frame = a.tip;
  for (int i = 0; i < 10; ++i) {
    VectorX q = random_configuration(a.m, 77 + i);
    q[i % 7] = i % 2 ? a.m.upper_position_limit[i % 7] : a.m.lower_position_limit[i % 7];
    q[(i + 3) % 7] = a.m.upper_position_limit[(i + 3) % 7];
    t.pose = fk(a.m, q, a.tip);
    const IkResult& r = s.solve(t, middle(a.m));
    ASSERT_EQ(r.status, IkStatus::Converged) << i;
    expect_solution(a.m, r.q, a.tip, t.pose, 1e-5);
  }
}

TEST(SqpIk, InvalidAndUnreachable) {
  const Arm a = ur5();
  SqpIkOptions o;
  o.time_budget = 1e9;
  o.max_restarts = 3;
  SqpIkSolver s(a.m, o);
  IkTarget t;
  t.frame = a.tip;
  t.pose.translation = Vector3(3, 0, 0);
  const IkResult& r = s.solve(t, middle(a.m));
  EXPECT_EQ(r.status, IkStatus::NotConverged);
  EXPECT_GT(r.error, 1.0);
  EXPECT_EQ(r.restarts, 3);
  t.pose.translation.x() = NAN;
  EXPECT_EQ(s.solve(t, middle(a.m)).status, IkStatus::InvalidTarget);
  t.pose.translation.x() = 0.3;
  EXPECT_EQ(s.solve(t, VectorX::Zero(3)).status, IkStatus::InvalidTarget);
}

RaceOptions capped(RaceMode mode, bool threaded) {
  RaceOptions o;
  o.mode = mode;
  o.threaded = threaded;
  o.time_budget = 1e9;
  o.max_restarts = 6;
  return o;
}

TEST(RacingIk, ThreadedSpeedRoundTripsAndStops) {
  // many solves in a row: a worker still ending the previous race must not touch this one's answer
  for (const Arm& a : {ur5(), panda(), load("talos_reduced.urdf", "base_link", "left_sole_link")})
#if defined(__SANITIZE_ADDRESS__)
    for (double budget : {1e9}) {  // instrumented code is ~10x slower: a 5 ms budget says nothing there
#else
    for (double budget : {1e9, 5e-3}) {
#endif
    RaceOptions o;
    o.time_budget = budget;  // 1e9: no time limit, no restart cap, the loser must be stopped to return
    RacingIkSolver race(a.m, o);
    race.set_chain(a.base, a.tip);
    IkTarget t;
    t.frame = a.tip;
    for (int i = 0; i < 300; ++i) {
      VectorX q = middle(a.m);  // the chain's joints random, the others at the seed
      const VectorX qr = random_configuration(a.m, 500 + i);
      for (int k : chain_q(a)) q[k] = qr[k];
      t.pose = fk(a.m, q, a.tip);
      const RaceResult& r = race.solve(t, middle(a.m));
      ASSERT_EQ(r.status, IkStatus::Converged) << i;
      EXPECT_TRUE(r.winner == 0 || r.winner == 1);
      expect_solution(a.m, r.q, a.tip, t.pose, 1e-5);
      // the caller's own work between solves (here 100 us of it): time for a losing SQP thread to
      // converge late, which must not change the next answer
      const auto t0 = std::chrono::steady_clock::now();
      while (std::chrono::steady_clock::now() - t0 < std::chrono::microseconds(100)) {
      }
    }
    }
}

TEST(RacingIk, ModesKeepTheirPromises) {
  const Arm a = panda();
  IkTarget t;
  t.frame = a.tip;
  int more = 0;
  for (int i = 0; i < 12; ++i) {
    t.pose = fk(a.m, random_configuration(a.m, 900 + i), a.tip);
    const VectorX seed = random_configuration(a.m, 40 + i);
    RacingIkSolver speed(a.m, capped(RaceMode::Speed, false)), dist(a.m, capped(RaceMode::Distance, false)),
        manip(a.m, capped(RaceMode::Manipulability, false));
    const RaceResult rs = speed.solve(t, seed);
    const RaceResult rd = dist.solve(t, seed);
    const RaceResult rm = manip.solve(t, seed);
    ASSERT_EQ(rs.status, IkStatus::Converged);
    ASSERT_EQ(rd.status, IkStatus::Converged);
    ASSERT_EQ(rm.status, IkStatus::Converged);
    for (const RaceResult* r : {&rs, &rd, &rm}) expect_solution(a.m, r->q, a.tip, t.pose, 1e-5);
    EXPECT_NEAR(rs.distance, (rs.q - seed).norm(), 1e-12);
    EXPECT_LE(rd.distance, rs.distance + 1e-12) << "Distance is no farther from the seed than Speed";
    // the same deterministic search: the same candidates, of which Manipulability kept the best w
    EXPECT_EQ(rd.solutions, rm.solutions);
    auto w_of = [&](const VectorX& q) {  // sqrt(det(J J^T)), LOCAL frame Jacobian of the tip
      Data d(a.m);
      MatrixX J = MatrixX::Zero(6, a.m.nv);
      compute_frame_jacobian(a.m, d, q, a.tip, ReferenceFrame::Local, J);
      return std::sqrt((J * J.transpose()).determinant());
    };
    EXPECT_NEAR(rm.manipulability, w_of(rm.q), 1e-9);
    EXPECT_GE(rm.manipulability, w_of(rs.q) - 1e-9);
    EXPECT_GE(rm.manipulability, w_of(rd.q) - 1e-9);
    more += rd.solutions > 1;
  }
  EXPECT_GT(more, 6);  // the searches went on after the first solution
}

TEST(RacingIk, InterleavedIsDeterministic) {
  const Arm a = ur5();
  IkTarget t;
  t.frame = a.tip;
  t.pose = fk(a.m, random_configuration(a.m, 3), a.tip);
  RacingIkSolver r1(a.m, capped(RaceMode::Distance, false)), r2(a.m, capped(RaceMode::Distance, false));
  const RaceResult x = r1.solve(t, middle(a.m)), y = r2.solve(t, middle(a.m));
  EXPECT_EQ(x.q, y.q);
  EXPECT_EQ(x.lm_iterations, y.lm_iterations);
  EXPECT_EQ(x.sqp_iterations, y.sqp_iterations);
}

TEST(RacingIk, InvalidAndNoAllocation) {
  const Arm a = panda();
  RacingIkSolver threaded(a.m, RaceOptions{}), single(a.m, capped(RaceMode::Distance, false));
  IkTarget t;
  t.frame = a.tip;
  t.pose = fk(a.m, random_configuration(a.m, 8), a.tip);
  const VectorX seed = middle(a.m);
  EXPECT_EQ(threaded.solve(t, VectorX::Zero(2)).status, IkStatus::InvalidTarget);
  IkTarget bad = t;
  bad.pose.rotation(0, 0) = NAN;
  EXPECT_EQ(threaded.solve(bad, seed).status, IkStatus::InvalidTarget);
  threaded.solve(t, seed);  // warm
  single.solve(t, seed);
  sinew::test::Counter counter;
  const IkStatus s1 = threaded.solve(t, seed).status;
  const IkStatus s2 = single.solve(t, seed).status;
  EXPECT_EQ(counter.count(), 0);
  EXPECT_EQ(s1, IkStatus::Converged);
  EXPECT_EQ(s2, IkStatus::Converged);
}

}  // namespace
