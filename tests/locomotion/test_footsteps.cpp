// SPDX-License-Identifier: BSD-3-Clause
// Footstep plans against the displacement they should add up to, their reach checks, the swing
// trajectory's boundary conditions and derivatives, and the walking pattern's schedule.
#include <gtest/gtest.h>

#include <cmath>

#include "alloc_counter.hpp"
#include "sinew/error.hpp"
#include "sinew/locomotion/walking_pattern.hpp"

namespace sinew::locomotion {
namespace {

const Vector3 kLeft(0.0, 0.1, 0.0), kRight(0.0, -0.1, 0.0);

TEST(Footsteps, ForwardTurningAndSidewaysAddUp) {
  FootstepPlannerOptions o;
  o.step_period = 0.7;
  const auto fwd = plan_footsteps(kLeft, kRight, Vector3(0.3, 0.0, 0.0), 20, o);
  ASSERT_EQ(fwd.size(), 20u);
  for (std::size_t k = 0; k < fwd.size(); ++k) EXPECT_EQ(fwd[k].side, k % 2 ? Side::Right : Side::Left);
  // the last two steps put the feet side by side, 19 step periods ahead
  const Vector3 a = fwd[18].pose, b = fwd[19].pose;
  EXPECT_NEAR(0.5 * (a.x() + b.x()), 19 * 0.3 * 0.7, 1e-12);
  EXPECT_NEAR(std::abs(a.y() - b.y()), 0.2, 1e-12);
  const auto turn = plan_footsteps(kLeft, kRight, Vector3(0.1, 0.0, 0.3), 10, o);
  EXPECT_NEAR(turn.back().pose.z(), 9 * 0.3 * 0.7, 1e-12);
  EXPECT_NEAR(turn[8].pose.z(), turn[9].pose.z(), 1e-12);
  // sideways to the right: the right foot leads and the stance never narrows
  const auto side = plan_footsteps(kLeft, kRight, Vector3(0.0, -0.1, 0.0), 6, o);
  EXPECT_EQ(side.front().side, Side::Right);
  Vector3 at[2] = {kLeft, kRight};
  for (const Footstep& f : side) {
    at[static_cast<int>(f.side)] = f.pose;
    EXPECT_GE(at[0].y() - at[1].y(), 0.2 - 1e-12);
  }
  EXPECT_NEAR(0.5 * (at[0].y() + at[1].y()), -3 * 2 * 0.1 * 0.7, 1e-12);  // steps 0, 2, 4 lead by 2 v T each
}

TEST(Footsteps, OutOfReachIsRefusedByName) {
  FootstepPlannerOptions o;
  try {
    plan_footsteps(kLeft, kRight, Vector3(0.6, 0.0, 0.0), 4, o);
    FAIL();
  } catch (const ArgumentError& e) {
    EXPECT_NE(std::string(e.what()).find("--speed: v_x 0.6"), std::string::npos) << e.what();
  }
  EXPECT_THROW(plan_footsteps(kLeft, kRight, Vector3(0.0, 0.0, 2.0), 4, o), ArgumentError);
  EXPECT_THROW(plan_footsteps(kLeft, kRight, Vector3(0.0, 0.0, 0.0), 0, o), ArgumentError);
  // a left step across the right foot
  std::vector<Footstep> cross = {{Side::Left, Vector3(0.1, -0.2, 0.0)}};
  try {
    check_footsteps(kLeft, kRight, cross, FootstepLimits{});
    FAIL();
  } catch (const ArgumentError& e) {
    EXPECT_NE(std::string(e.what()).find("footstep 0 (left): outward offset -0.1"), std::string::npos) << e.what();
  }
}

TEST(Swing, BoundaryConditionsApexAndDerivatives) {
  const SE3 a = sole_placement(Vector3(0.0, 0.1, 0.0), 0.0), b = sole_placement(Vector3(0.3, 0.12, 0.2), 0.02);
  SwingOptions o;
  o.height = 0.06, o.lift_velocity = 0.2, o.touch_velocity = 0.1;
  const SwingTrajectory s(a, b, 1.0, 1.6, o);
  SE3 M;
  Vector6 v, acc;
  s.sample(1.0 + 1e-9, M, v, acc);
  EXPECT_LT((M.translation - a.translation).norm(), 1e-9);
  EXPECT_NEAR(v[2], 0.2, 1e-6);
  s.sample(1.6 - 1e-9, M, v, acc);
  EXPECT_LT((M.translation - b.translation).norm(), 1e-9);
  EXPECT_NEAR(v[2], -0.1, 1e-6);
  EXPECT_NEAR(planar_pose(M).z(), 0.2, 1e-8);
  s.sample(1.3, M, v, acc);
  EXPECT_NEAR(M.translation.z(), 0.08, 1e-12);  // apex above the higher sole
  EXPECT_NEAR(v[2], 0.0, 1e-12);
  const double h = 1e-6;
  for (double t = 1.01; t < 1.6; t += 0.037) {
    SE3 m0, m1;
    Vector6 v0, v1, a0, a1, vc, ac;
    s.sample(t - h, m0, v0, a0), s.sample(t + h, m1, v1, a1), s.sample(t, M, vc, ac);
    EXPECT_LT(((m1.translation - m0.translation) / (2 * h) - vc.head<3>()).norm(), 1e-6) << t;
    EXPECT_LT(((v1 - v0) / (2 * h) - ac).norm(), 1e-4) << t;
    EXPECT_NEAR((planar_pose(m1).z() - planar_pose(m0).z()) / (2 * h), vc[5], 1e-6);
  }
  EXPECT_THROW(SwingTrajectory(a, b, 1.0, 1.0), ArgumentError);
}

TEST(WalkingPattern, ScheduleReferencesAndAdjustment) {
  FootstepPlannerOptions o;
  WalkTiming w;
  o.step_period = w.period();
  const SE3 L = sole_placement(kLeft, 0.0), R = sole_placement(kRight, 0.0);
  const auto plan = plan_footsteps(kLeft, kRight, Vector3(0.2, 0.0, 0.0), 4, o);
  WalkingPattern p(L, R, Vector2::Zero(), plan, w, lip_omega(0.85));
  // before the first lift: both feet, the left (first to step) unloading during the transfer
  WalkSample s = p.sample(w.hold + 0.1);
  EXPECT_TRUE(s.contact[0] && s.contact[1]);
  EXPECT_TRUE(s.unloading[0] && !s.unloading[1]);
  // middle of step 0: the left swings, the ZMP on the right sole's centre
  s = p.sample(p.lift_time(0) + 0.3);
  EXPECT_TRUE(s.swinging && s.swing_side == Side::Left && !s.contact[0] && s.contact[1]);
  EXPECT_LT((s.ref.zmp - Vector2(kRight.x(), kRight.y())).norm(), 1e-12);
  EXPECT_GT(s.swing_pose.translation.z(), 0.04);
  // the double support after it: the left loading, the right unloading
  s = p.sample(p.touch_time(0) + 0.05);
  EXPECT_TRUE(!s.swinging && s.loading[0] && s.unloading[1]);
  // after the end: at rest between the feet
  s = p.sample(p.end_time() + 1.0);
  EXPECT_LT((s.ref.dcm - 0.5 * (s.foot[0].translation + s.foot[1].translation).head<2>()).norm(), 1e-12);
  // adjusting step 2 while step 1 swings changes the reference from there on, not the past
  const double now = p.lift_time(1) + 0.1;
  const Vector2 before = p.sample(now - 0.05).ref.dcm, later = p.sample(p.touch_time(2)).ref.dcm;
  test::Counter counter;
  const bool moved = p.adjust_step(2, p.step(2).pose + Vector3(0.05, 0.03, 0.0), now);
  const WalkSample s2 = p.sample(now + 0.2);
  const long allocs = counter.count();
  ASSERT_TRUE(moved);
  EXPECT_EQ(allocs, 0);
  EXPECT_TRUE(s2.swinging);
  EXPECT_LT((p.sample(now - 0.05).ref.dcm - before).norm(), 0.02);  // the DCM ahead feels it a little
  EXPECT_GT((p.sample(p.touch_time(2)).ref.dcm - later).norm(), 0.01);
  EXPECT_FALSE(p.adjust_step(0, p.step(0).pose, now)) << "step 0 has landed";
  EXPECT_FALSE(p.adjust_step(2, p.step(2).pose + Vector3(1.0, 0.0, 0.0), now)) << "out of reach";
  WalkTiming bad = w;
  bad.single_support = 0.05;
  EXPECT_THROW(WalkingPattern(L, R, Vector2::Zero(), plan, bad, 3.0), ArgumentError);
}

TEST(WalkingPattern, ChangedInFlightTheSwingContinuesSmoothly) {
  FootstepPlannerOptions o;
  WalkTiming w;
  o.step_period = w.period();
  const SE3 L = sole_placement(kLeft, 0.0), R = sole_placement(kRight, 0.0);
  WalkingPattern p(L, R, Vector2::Zero(), plan_footsteps(kLeft, kRight, Vector3(0.2, 0.0, 0.0), 6, o), w, lip_omega(0.85));
  const double now = p.lift_time(2) + 0.2, touch0 = p.touch_time(2), lift3 = p.lift_time(3);
  const WalkSample before = p.sample(now);
  test::Counter counter;
  const bool moved = p.shift_steps(2, Vector2(0.04, -0.05), now);
  const bool retimed = p.retime_step(2, now + 0.2, now);
  const WalkSample after = p.sample(now);
  const long allocs = counter.count();
  ASSERT_TRUE(moved && retimed);
  EXPECT_EQ(allocs, 0);
  // the reference at the instant of the change is the same: position, velocity, acceleration
  EXPECT_LT((after.swing_pose.translation - before.swing_pose.translation).norm(), 1e-12);
  EXPECT_LT((after.swing_velocity - before.swing_velocity).norm(), 1e-9);
  EXPECT_LT((after.swing_acceleration - before.swing_acceleration).norm(), 1e-9);
  // it lands earlier, on the moved footstep, and every later phase moved by the same time
  EXPECT_NEAR(p.touch_time(2), now + 0.2, 1e-12);
  EXPECT_NEAR(p.lift_time(3), lift3 - (touch0 - now - 0.2), 1e-12);
  SE3 M;
  Vector6 v, a;
  const WalkSample land = p.sample(p.touch_time(2) - 1e-9);
  EXPECT_LT((land.swing_pose.translation.head<2>() - p.step(2).pose.head<2>()).norm(), 1e-6);
  EXPECT_NEAR(land.swing_pose.translation.z(), 0.0, 1e-6);
  // continuous after the change (finite differences of the new reference)
  for (double t = now + 0.01; t < p.touch_time(2); t += 0.013) {
    const WalkSample s0 = p.sample(t - 1e-6), s1 = p.sample(t + 1e-6), s = p.sample(t);
    EXPECT_LT(((s1.swing_pose.translation - s0.swing_pose.translation) / 2e-6 - s.swing_velocity.head<3>()).norm(), 1e-5) << t;
  }
  // the DCM reference is re-planned through the new timing: at rest on the last ZMP at the end
  EXPECT_NEAR(p.end_time(), p.touch_time(5) + w.final_transfer, 1e-12);
  EXPECT_FALSE(p.retime_step(2, now + 0.01, now)) << "too soon";
  EXPECT_FALSE(p.retime_step(4, p.touch_time(4), now)) << "not in flight";
}

}  // namespace
}  // namespace sinew::locomotion
