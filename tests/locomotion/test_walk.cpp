// SPDX-License-Identifier: BSD-3-Clause
// TALOS walking in the simulator through the whole stack (tools/walk.hpp): the course of issue 16
// (forward, turning, sideways) with its verdicts, variants of speed, direction and timing, pushes
// in single support with and without step adjustment, and bad input. Under the sanitizers (the
// Debug job, some 25 times slower) each test walks fewer steps and fewer variants: that job looks
// for memory and undefined-behaviour errors on the same code paths; the Release job checks the
// figures in full.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sinew/error.hpp"
#include "tools/walk.hpp"

namespace sinew::tools {
namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
/// n steps, or a few under the sanitizers.
int steps(int n) { return kSanitized ? std::min(n, 4) : n; }

WalkConfig talos(std::vector<WalkSegment> segments) {
  WalkConfig c;
  c.robot = std::string(SINEW_MODELS_DIR) + "/talos_reduced.urdf";
  c.srdf = std::string(SINEW_MODELS_DIR) + "/talos_reduced.srdf";
  c.segments = std::move(segments);
  c.record = false;
  return c;
}

void expect_walked(const WalkResult& r, const std::string& what, bool pushed = false) {
  EXPECT_TRUE(r.success) << what << ": " << r.message;
  EXPECT_FALSE(r.fell) << what;
  EXPECT_EQ(r.steps_taken, r.steps_planned) << what;
  EXPECT_EQ(r.qp_failures, 0) << what;
  EXPECT_LT(r.max_foot_slip, 5e-3) << what;
  EXPECT_GT(r.zmp_margin_min, 0.0) << what;
  // a push moves the walk sideways to where the robot was pushed to, by tens of centimetres at most
  const double allowed = pushed ? 0.3 : 0.1 * std::max(0.1, r.commanded.head<2>().norm());
  EXPECT_LE((r.distance.head<2>() - r.commanded.head<2>()).norm(), allowed) << what;
}

TEST(Walk, TalosWalksTheCourse) {
  // 20 steps forward at 0.3 m/s, 10 turning at 0.3 rad/s, 6 to the side, one run
  const WalkResult r =
      run_walk(talos({{Vector3(0.3, 0.0, 0.0), steps(20)}, {Vector3(0.1, 0.0, 0.3), steps(10)}, {Vector3(0.0, 0.1, 0.0), steps(6)}}));
  expect_walked(r, "course");
  EXPECT_EQ(r.steps_planned, steps(20) + steps(10) + steps(6));
  // the turn: (steps - 1) step periods of omega T, each foot's yaw followed by the other's
  const double turn = (steps(10) - 1) * 0.3 * 0.7;
  EXPECT_NEAR(r.distance.z(), turn, 0.1 * turn);
}

TEST(Walk, ForwardDistanceIsTheCommandsClosedForm) {
  // v T per step period; the first and the last step (which closes the stance) add none
  const WalkResult r = run_walk(talos({{Vector3(0.3, 0.0, 0.0), steps(20)}}));
  expect_walked(r, "forward");
  const double d = (steps(20) - 1) * 0.3 * 0.7;
  EXPECT_NEAR(r.distance.x(), d, 0.1 * d);
  EXPECT_NEAR(r.distance.y(), 0.0, 0.02);
  if (!kSanitized) {
    EXPECT_GT(r.mean_speed, 0.25);  // steady state 0.3 m/s, with the start and the stop in the walking time
  }
  EXPECT_LT(r.tick_us_p50, 1e6);  // measured (no timing asserted beyond being a number)
}

TEST(Walk, VariantsOfSpeedDirectionAndTiming) {
  struct Case {
    std::vector<WalkSegment> seg;
    double step_time, double_support;
    const char* name;
  };
  const Case cases[] = {
      {{{Vector3(0.0, 0.0, -0.4), steps(8)}}, 0.7, 0.1, "turning in place to the right"},
      {{{Vector3(-0.15, 0.0, 0.0), 8}}, 0.7, 0.1, "backwards"},
      {{{Vector3(0.0, -0.15, 0.0), 6}}, 0.7, 0.1, "sideways to the right"},
      {{{Vector3(0.4, 0.0, 0.0), 10}}, 0.7, 0.1, "faster, 0.28 m steps"},
      {{{Vector3(0.25, 0.05, 0.2), 10}}, 0.6, 0.1, "curved, shorter steps"},
      {{{Vector3(0.3, 0.0, 0.0), steps(8)}}, 1.0, 0.25, "slower steps, longer double support"},
  };
  for (const Case& k : cases) {
    if (kSanitized && &k != &cases[0] && &k != &cases[5]) continue;
    WalkConfig c = talos(k.seg);
    c.timing.single_support = k.step_time - k.double_support, c.timing.double_support = k.double_support;
    expect_walked(run_walk(c), k.name);
  }
}

TEST(Walk, TakesALateralPushInSingleSupport) {
  // 100 N for 0.1 s on the pelvis, both directions, early, mid and late in step 3's single support
  for (const double dir : {1.0, -1.0})
    for (const double phase : {0.2, 0.5, 0.8}) {
      if (kSanitized && (phase != 0.5 || dir < 0)) continue;
      WalkConfig c = talos({{Vector3(0.3, 0.0, 0.0), 8}});
      c.push_force = 100.0, c.push_direction = Vector3(0.0, dir, 0.0);
      c.push_time = c.timing.hold + c.timing.initial_transfer + 3 * c.timing.period() + phase * c.timing.single_support - 0.05;
      expect_walked(run_walk(c), "push " + std::to_string(dir) + " at " + std::to_string(phase), true);
    }
}

TEST(Walk, StepAdjustmentIsWhatSavesAHarderPush) {
  for (const double dir : {1.0, -1.0}) {
    if (kSanitized && dir > 0) continue;
    WalkConfig c = talos({{Vector3(0.3, 0.0, 0.0), 10}});
    c.push_force = 180.0, c.push_direction = Vector3(0.0, dir, 0.0);
    const WalkResult with = run_walk(c);
    expect_walked(with, "180 N with step adjustment", true);
    EXPECT_GE(with.steps_adjusted, 1);
    c.step_adjustment = false;
    const WalkResult without = run_walk(c);
    EXPECT_TRUE(without.fell) << "180 N without step adjustment: " << without.message;
    EXPECT_FALSE(without.success);
    EXPECT_EQ(without.steps_adjusted, 0);
  }
}

TEST(Walk, RefusesBadInput) {
  auto message = [](const WalkConfig& c) {
    try {
      run_walk(c);
    } catch (const ArgumentError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(talos({{Vector3(0.6, 0.0, 0.0), 4}})).find("--speed: v_x 0.6"), std::string::npos);
  EXPECT_NE(message(talos({{Vector3(0.0, 0.0, 1.0), 4}})).find("omega_z"), std::string::npos);
  EXPECT_NE(message(talos({{Vector3(0.3, 0.0, 0.0), 0}})).find("--steps"), std::string::npos);
  EXPECT_NE(message(talos({{Vector3(NAN, 0.0, 0.0), 4}})).find("--speed"), std::string::npos);
  WalkConfig c = talos({{Vector3(0.3, 0.0, 0.0), 4}});
  c.left_foot = "no_such_sole";
  EXPECT_NE(message(c).find("no_such_sole"), std::string::npos);
  c = talos({{Vector3(0.3, 0.0, 0.0), 4}});
  c.timing.single_support = 0.05;
  EXPECT_NE(message(c).find("single support"), std::string::npos);
  c = talos({{Vector3(0.3, 0.0, 0.0), 4}});
  c.push_force = -1.0;
  EXPECT_NE(message(c).find("--push-force"), std::string::npos);
}

}  // namespace
}  // namespace sinew::tools
