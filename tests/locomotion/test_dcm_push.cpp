// SPDX-License-Identifier: BSD-3-Clause
// The DCM push scenarios (tools/dcm_push.hpp): the standing push settles (issue 16, acceptance 2),
// the walking push is survived with step adjustment and is a fall without it (acceptance 3), over
// push directions and phases of the single support, and bad input names the option and its range.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "sinew/error.hpp"
#include "tools/dcm_push.hpp"

namespace sinew::tools {
namespace {

Vector2 heading(double degrees) { return Vector2(std::cos(degrees * M_PI / 180), std::sin(degrees * M_PI / 180)); }

TEST(DcmPush, StandingPushSettlesWithAtMostOneOvershoot) {
  const DcmPushConfig c;
  const DcmPushResult r = run_dcm_push(c);
  EXPECT_TRUE(r.success) << r.message;
  EXPECT_FALSE(r.fell);
  EXPECT_LT(r.dcm_error_final, 0.005);
  EXPECT_LE(r.settle_time, 3.0);
  EXPECT_LE(r.overshoots, 1);
  // the default force is the one that takes the ZMP to 70 % of the 0.112 m room ahead
  EXPECT_NEAR(r.max_zmp_fraction, 0.7, 0.01);
  EXPECT_GT(r.force, 10.0);
  EXPECT_GT(r.max_dcm_error, 0.01) << "the push moved the DCM";
}

TEST(DcmPush, StandingPushInEveryDirectionAndForceRange) {
  for (double deg = 0; deg < 360; deg += 45) {
    DcmPushConfig c;
    c.direction = heading(deg);
    const DcmPushResult r = run_dcm_push(c);
    EXPECT_TRUE(r.success) << deg << ": " << r.message;
    EXPECT_GE(r.max_zmp_fraction, 0.5) << deg;
    EXPECT_LE(r.max_zmp_fraction, 0.9) << deg;
  }
  // 1.3 times the default saturates the ZMP limits and still settles
  DcmPushConfig c;
  c.force = 1.3 * standing_default_force(c);
  const DcmPushResult r = run_dcm_push(c);
  EXPECT_TRUE(r.success) << r.message;
  EXPECT_GT(r.max_zmp_fraction, 0.85);
}

TEST(DcmPush, StandingFallWhenThePushIsTooStrong) {
  DcmPushConfig c;
  c.force = 400.0, c.duration = 0.2;
  const DcmPushResult r = run_dcm_push(c);
  EXPECT_TRUE(r.fell);
  EXPECT_FALSE(r.success);
  EXPECT_TRUE(std::isinf(r.settle_time));
}

TEST(DcmPush, WalkingPushSurvivedWithStepAdjustmentAndFallWithout) {
  DcmPushConfig c;
  c.walking = true;
  const DcmPushResult with = run_dcm_push(c);
  EXPECT_TRUE(with.success) << with.message;
  EXPECT_FALSE(with.fell);
  EXPECT_GE(with.steps_adjusted, 1);
  EXPECT_LT(with.dcm_error_final, 0.005);
  EXPECT_NEAR(with.force, 150.0, 0.0);
  EXPECT_NEAR(with.duration, 0.05, 0.0);
  c.step_adjustment = false;
  const DcmPushResult without = run_dcm_push(c);
  EXPECT_TRUE(without.fell) << without.message;
  EXPECT_FALSE(without.success);
  EXPECT_EQ(without.steps_adjusted, 0);
  EXPECT_GT(without.max_dcm_error, c.fall_error);
}

TEST(DcmPush, NoStepMovesWithoutAPush) {
  DcmPushConfig c;
  c.walking = true, c.force = 0.0;
  const DcmPushResult r = run_dcm_push(c);
  EXPECT_FALSE(r.fell);
  EXPECT_EQ(r.steps_adjusted, 0);
  EXPECT_LT(r.max_dcm_error, 0.001);
}

TEST(DcmPush, WalkingPushVariantsAreSurvivedWithStepAdjustment) {
  // forward, backward, both lateral senses (step 4 stands on the right foot: +y inward, -y
  // outward), diagonals; early, middle and late in the single support, on a left and a right stance
  for (double deg = 0; deg < 360; deg += 45)
    for (const int step : {3, 4})
      for (const double phase : {0.1, 0.5, 0.9}) {
        DcmPushConfig c;
        c.walking = true, c.direction = heading(deg), c.push_step = step, c.phase = phase;
        const DcmPushResult r = run_dcm_push(c);
        EXPECT_FALSE(r.fell) << deg << " deg, step " << step << ", phase " << phase << ": " << r.message;
      }
  // and a stronger sagittal push, by a time rather than a phase
  DcmPushConfig c;
  c.walking = true, c.direction = Vector2(1, 0), c.force = 250.0, c.time = 3.6;
  EXPECT_FALSE(run_dcm_push(c).fell);
  c.direction = Vector2(-1, 0);
  EXPECT_FALSE(run_dcm_push(c).fell);
}

TEST(DcmPush, LateralPushesInTheFirstHalfOfTheSingleSupportFallWithoutStepAdjustment) {
  for (const double deg : {90.0, 270.0})
    for (const int step : {3, 4})
      for (const double phase : {0.1, 0.3, 0.5}) {
        DcmPushConfig c;
        c.walking = true, c.direction = heading(deg), c.push_step = step, c.phase = phase, c.step_adjustment = false;
        EXPECT_TRUE(run_dcm_push(c).fell) << deg << " deg, step " << step << ", phase " << phase;
      }
  // a bigger push falls in any direction
  for (double deg = 0; deg < 360; deg += 90) {
    DcmPushConfig c;
    c.walking = true, c.direction = heading(deg), c.force = 400.0, c.step_adjustment = false;
    EXPECT_TRUE(run_dcm_push(c).fell) << deg;
  }
}

void expect_error(const DcmPushConfig& c, const std::string& option) {
  try {
    check_dcm_push(c, "--");
    ADD_FAILURE() << "no error for " << option;
  } catch (const ArgumentError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("--" + option, 0), 0u) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    EXPECT_NE(m.find(']'), std::string::npos) << "names the range: " << m;
  }
  EXPECT_THROW(run_dcm_push(c), ArgumentError) << option;
}

TEST(DcmPush, BadInputNamesTheOptionAndItsRange) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  DcmPushConfig c;
  c.force = -1.0;
  expect_error(c, "force");
  c.force = nan;
  expect_error(c, "force");
  c = {}, c.duration = -0.1;
  expect_error(c, "duration");
  c.duration = nan;
  expect_error(c, "duration");
  c = {}, c.height = 0.0;
  expect_error(c, "height");
  c.height = -0.78;
  expect_error(c, "height");
  c = {}, c.walking = true, c.time = 100.0;  // after the walk's end
  expect_error(c, "time");
  c.time = -1.0;
  expect_error(c, "time");
  c = {}, c.walking = true, c.push_step = 12;
  expect_error(c, "push-step");
  c = {}, c.walking = true, c.phase = 1.5;
  expect_error(c, "phase");
  c = {}, c.direction = Vector2::Zero();
  EXPECT_THROW(check_dcm_push(c, "--"), ArgumentError);
  c = {}, c.sole_half_y = 0.0;
  expect_error(c, "sole-half-y");
  // a valid configuration passes
  c = {}, c.walking = true;
  EXPECT_NO_THROW(check_dcm_push(c, "--"));
}

}  // namespace
}  // namespace sinew::tools
