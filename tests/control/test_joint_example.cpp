// SPDX-License-Identifier: BSD-3-Clause
// The worked single-joint example (scenario tests on the joint plant): the numbers,
// the second-order step response, and the shaped references within the current limit.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tools/joint_example.hpp"
#include "sinew/control/tuning.hpp"
#include "sinew/error.hpp"

using namespace sinew;
using namespace sinew::control;

TEST(JointExample, WorkedNumbers) {
  const JointExampleConfig c;
  EXPECT_DOUBLE_EQ(c.joint.J_total(), 1.0);  // 0.5 + 100^2 * 5e-5
  const JointSummary s = joint_summary(c);
  EXPECT_NEAR(s.J_total, 1.0, 1e-12);
  EXPECT_NEAR(s.Kp, 900.0, 1e-9);
  EXPECT_NEAR(s.Kd, 53.9, 1e-9);  // 2 * 0.9 * 30 * 1.0 - 0.1
  EXPECT_NEAR(s.step_torque, 900.0, 1e-9);
  EXPECT_NEAR(s.step_motor_torque, 9.0, 1e-12);
  EXPECT_NEAR(s.step_current, 90.0, 1e-9);
  EXPECT_GT(s.step_current, c.joint.I_max);
}

TEST(JointExample, UnshapedStepSaturates) {
  JointExampleConfig c;
  c.profile = TrajectoryProfile::Step;
  const JointRun r = run_joint(c);
  EXPECT_NEAR(r.metrics.peak_command, 90.0, 1e-6);  // the first tick asks for Kp * 1 rad / (N K_t)
  EXPECT_NEAR(r.metrics.peak_current, 10.0, 1e-9);  // the drive gives I_max
  EXPECT_GT(r.metrics.time_saturated, 0.05);
}

TEST(JointExample, ShapedReferencesStayWithinCurrentLimit) {
  for (TrajectoryProfile shape : {TrajectoryProfile::Trapezoid, TrajectoryProfile::SCurve}) {
    JointExampleConfig c;
    c.profile = shape;
    const JointRun r = run_joint(c);
    SCOPED_TRACE(to_string(shape));
    EXPECT_LT(r.metrics.peak_command, c.joint.I_max);
    EXPECT_LT(r.metrics.peak_current, c.joint.I_max);
    EXPECT_EQ(r.metrics.time_saturated, 0.0);
    EXPECT_LT(r.metrics.overshoot, 0.02);
    EXPECT_LT(std::abs(r.metrics.final_error), 1e-3);
    EXPECT_GT(r.metrics.settling_time, 0.3);  // the reference itself takes ~0.4 s
    EXPECT_LT(r.metrics.settling_time, 0.6);
    // peak current is about J a_max / (N K_t) = 5 A (feed-forward), plus the friction and PD parts
    EXPECT_GT(r.metrics.peak_current, 4.5);
    ASSERT_EQ(r.t.size(), r.i.size());
    EXPECT_GT(r.t.size(), 400u);
  }
}

// Closed loop Kp / (J s^2 + (b + Kd) s + Kp): overshoot exp(-zeta pi / sqrt(1 - zeta^2)),
// settling time (2 %) from the exact envelope ~ 4 / (zeta w_n), rise time of the second order.
TEST(JointExample, SmallStepMatchesSecondOrder) {
  for (double zeta : {0.5, 0.7, 0.9}) {
    JointExampleConfig c;
    c.zeta = zeta, c.profile = TrajectoryProfile::Step, c.target = 0.05;  // 45 Nm: below the 100 Nm limit
    c.Ts = 1e-3, c.duration = 1.5;
    const JointRun r = run_joint(c, false);
    SCOPED_TRACE(zeta);
    ASSERT_EQ(r.metrics.time_saturated, 0.0);
    const double Mp = std::exp(-zeta * std::numbers::pi / std::sqrt(1.0 - zeta * zeta));
    EXPECT_NEAR(r.metrics.overshoot, Mp, 0.01 + 0.1 * Mp);
    // 2 % settling of the exact response: last time the envelope-free response leaves the band,
    // computed here by sampling the analytic step response.
    const double wn = c.wn, wd = wn * std::sqrt(1.0 - zeta * zeta), phi = std::acos(zeta);
    double ts = 0.0, t10 = -1, t90 = -1;
    for (double t = 0.0; t < 1.5; t += 1e-5) {
      const double y = 1.0 - std::exp(-zeta * wn * t) * std::sin(wd * t + phi) / std::sqrt(1.0 - zeta * zeta);
      if (std::abs(y - 1.0) > 0.02) ts = t;
      if (t10 < 0 && y >= 0.1) t10 = t;
      if (t90 < 0 && y >= 0.9) t90 = t;
    }
    EXPECT_NEAR(r.metrics.settling_time, ts, 0.1 * ts + 2e-3);
    EXPECT_NEAR(r.metrics.settling_time, 4.0 / (zeta * wn), 0.35 * 4.0 / (zeta * wn));
    EXPECT_NEAR(r.metrics.rise_time, t90 - t10, 0.05 * (t90 - t10) + 2e-3);
  }
}

TEST(JointExample, BadParametersThrow) {
  JointExampleConfig c;
  c.joint.N = 0.0;
  EXPECT_THROW(joint_summary(c), ArgumentError);
  c = {};
  c.zeta = 0.001;  // Kd = 2 zeta w_n J - b < 0
  EXPECT_THROW(joint_summary(c), ArgumentError);
  EXPECT_THROW(profile_from_string("sine"), ArgumentError);
}
