// SPDX-License-Identifier: BSD-3-Clause
// PID: the two forms agree below the limits, the limits and saturation reporting, the derivative
// filter, reset, and anti-windup on the saturated joint (scenario: overshoot and settling time
// against no anti-windup, with margins).
#include <gtest/gtest.h>

#include <cmath>

#include "sinew/control/joint_plant.hpp"
#include "sinew/control/pid.hpp"
#include "sinew/error.hpp"

using namespace sinew;
using namespace sinew::control;

namespace {
PidGains full_gains() {
  PidGains g;
  g.Kp = 2.0, g.Ki = 3.0, g.Kd = 0.4, g.Tf = 0.02, g.b = 0.7, g.c = 0.3;
  return g;
}
}  // namespace

TEST(Pid, PositionalAndIncrementalAgreeBelowTheLimits) {
  const double Ts = 1e-3;
  Pid pos(full_gains(), Ts, PidForm::Positional), inc(full_gains(), Ts, PidForm::Incremental);
  double y = 0.0;
  for (int k = 0; k < 3000; ++k) {
    const double r = std::sin(0.003 * k) + (k > 1500 ? 0.5 : 0.0), ff = 0.1 * std::cos(0.01 * k);
    const double up = pos.tick(r, y, ff), ui = inc.tick(r, y, ff);
    // the incremental form adds Ki Ts e_k at once, the positional one a tick later
    ASSERT_NEAR(ui - up, full_gains().Ki * Ts * (r - y), 1e-9) << k;
    y += 0.01 * (up - y);
  }
}

TEST(Pid, ProportionalDerivativeAndFilter) {
  PidGains g;
  g.Kp = 2.0, g.Kd = 0.5, g.Tf = 0.01;
  const double Ts = 1e-3;
  Pid pid(g, Ts);
  EXPECT_DOUBLE_EQ(pid.tick(1.0, 0.0), 2.0);  // first tick: no derivative kick
  // measurement ramp y = 0.001 k: d(c r - y)/dt = -1, the filtered derivative tends to -Kd
  double u = 0.0;
  for (int k = 1; k <= 200; ++k) u = pid.tick(1.0, 0.001 * k);
  EXPECT_NEAR(u, 2.0 * (1.0 - 0.2) - 0.5, 1e-6);
  // the filter: after one ramp step the derivative is Kd (-Ts) / (Tf + Ts)
  pid.reset();
  pid.tick(0.0, 0.0);
  EXPECT_NEAR(pid.tick(0.0, 0.001) - 2.0 * (-0.001), -0.5 * 0.001 / 0.011, 1e-12);
  // setpoint weight c = 0: a setpoint step gives no derivative, b = 0.5 halves P on r
  g.b = 0.5, g.c = 0.0, g.Tf = 0.0;
  Pid w(g, Ts);
  w.tick(0.0, 0.0);
  EXPECT_DOUBLE_EQ(w.tick(1.0, 0.0), 1.0);
}

TEST(Pid, OutputAndRateLimitsAreReported) {
  PidGains g;
  g.Kp = 10.0, g.u_min = -1.0, g.u_max = 2.0;
  Pid pid(g, 1e-3);
  EXPECT_DOUBLE_EQ(pid.tick(1.0, 0.0), 2.0);
  EXPECT_EQ(pid.saturation(), Saturation::Upper);
  EXPECT_DOUBLE_EQ(pid.unsaturated(), 10.0);
  EXPECT_DOUBLE_EQ(pid.tick(-1.0, 0.0), -1.0);
  EXPECT_EQ(pid.saturation(), Saturation::Lower);
  EXPECT_DOUBLE_EQ(pid.tick(0.05, 0.0), 0.5);
  EXPECT_FALSE(pid.saturated());
  g.rate_max = 100.0;  // 0.1 per tick
  Pid rate(g, 1e-3);
  EXPECT_NEAR(rate.tick(0.1, 0.0), 0.1, 1e-12);
  EXPECT_EQ(rate.saturation(), Saturation::Rate);
  EXPECT_NEAR(rate.tick(0.1, 0.0), 0.2, 1e-12);
  for (int k = 0; k < 100; ++k) rate.tick(1.0, 0.0);
  EXPECT_DOUBLE_EQ(rate.output(), 2.0);
  EXPECT_EQ(rate.saturation(), Saturation::Upper);
}

TEST(Pid, ResetIsBumpless) {
  PidGains g = full_gains();
  for (PidForm f : {PidForm::Positional, PidForm::Incremental}) {
    Pid pid(g, 1e-3, f);
    for (int k = 0; k < 50; ++k) pid.tick(1.0, 0.2);
    pid.reset(0.75);
    EXPECT_NEAR(pid.tick(0.3, 0.3), 0.75 + g.Kp * (g.b - 1.0) * 0.3, 1e-12);  // u0 + P, no kick
  }
}

TEST(Pid, BadGainsThrow) {
  PidGains g;
  EXPECT_THROW(Pid(g, 0.0), ArgumentError);
  g.u_min = 1.0, g.u_max = -1.0;
  EXPECT_THROW(Pid(g, 1e-3), ArgumentError);
  g = {};
  g.Kp = NAN;
  EXPECT_THROW(Pid(g, 1e-3), ArgumentError);
  g = {};
  g.rate_max = 0.0;
  EXPECT_THROW(Pid(g, 1e-3), ArgumentError);
}

namespace {
struct StepResult {
  double overshoot = 0.0, settling = 0.0;
};
// PID on the worked-example joint (J 1, b 0.1) with the 10 A limit (100 Nm), a 1 rad step and a
// constant 5 Nm load that the integrator has to hold; without anti-windup the integrator
// keeps growing through the ~0.2 s at the limit (overshoot ~85 %, settling ~0.8 s).
StepResult saturated_step(AntiWindup aw, PidForm form) {
  JointParams jp;
  JointPlant plant(jp);
  PidGains g;
  g.Kp = 900.0, g.Kd = 53.9, g.Ki = 7000.0, g.c = 0.0, g.anti_windup = aw;
  g.u_max = jp.torque_for(jp.I_max), g.u_min = -g.u_max;
  const double Ts = 1e-3;
  Pid pid(g, Ts, form);
  StepResult r;
  for (int k = 0; k < 4000; ++k) {
    const double u = pid.tick(1.0, plant.q(), 0.0, plant.v(), 0.0);
    for (int n = 0; n < 10; ++n) plant.step(u - 5.0, Ts / 10);
    r.overshoot = std::max(r.overshoot, plant.q() - 1.0);
    if (std::abs(plant.q() - 1.0) > 0.02) r.settling = (k + 1) * Ts;
  }
  EXPECT_NEAR(plant.q(), 1.0, 1e-3) << to_string(aw);
  return r;
}
}  // namespace

TEST(Pid, AntiWindupCutsOvershootAndSettlingUnderSaturation) {
  for (PidForm form : {PidForm::Positional, PidForm::Incremental}) {
    const StepResult none = saturated_step(AntiWindup::None, form);
    SCOPED_TRACE(form == PidForm::Positional ? "positional" : "incremental");
    EXPECT_GT(none.overshoot, 0.5);  // the wound-up integrator
    for (AntiWindup aw : {AntiWindup::Conditional, AntiWindup::BackCalc, AntiWindup::Clamping}) {
      const StepResult r = saturated_step(aw, form);
      SCOPED_TRACE(to_string(aw));
      EXPECT_LT(r.overshoot, 0.3 * none.overshoot);
      EXPECT_LT(r.settling, 0.6 * none.settling);
    }
  }
}
