// SPDX-License-Identifier: BSD-3-Clause
// Tuning: the Ziegler-Nichols rows, the relay experiment on a plant with a known critical point,
// pole placement of the worked example.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sinew/control/tuning.hpp"
#include "sinew/error.hpp"

using namespace sinew;
using namespace sinew::control;

TEST(Tuning, ZieglerNicholsRows) {
  const double Ku = 8.0, Tu = 2.0;
  const PidGains p = ziegler_nichols(Ku, Tu, ZnRule::P);
  EXPECT_DOUBLE_EQ(p.Kp, 4.0);
  EXPECT_EQ(p.Ki, 0.0);
  EXPECT_EQ(p.Kd, 0.0);
  const PidGains pi = ziegler_nichols(Ku, Tu, ZnRule::PI);
  EXPECT_DOUBLE_EQ(pi.Kp, 3.6);
  EXPECT_DOUBLE_EQ(pi.Ki, 3.6 / (2.0 / 1.2));
  const PidGains pid = ziegler_nichols(Ku, Tu, ZnRule::PID);
  EXPECT_DOUBLE_EQ(pid.Kp, 4.8);
  EXPECT_DOUBLE_EQ(pid.Ki, 4.8 / 1.0);
  EXPECT_DOUBLE_EQ(pid.Kd, 4.8 * 0.25);
  EXPECT_THROW(ziegler_nichols(0.0, 1.0, ZnRule::P), ArgumentError);
}

TEST(Tuning, PolePlacementOfTheWorkedExample) {
  const PdGains g = pd_pole_placement(1.0, 0.1, 30.0, 0.9);
  EXPECT_NEAR(g.Kp, 900.0, 1e-12);
  EXPECT_NEAR(g.Kd, 53.9, 1e-12);
  EXPECT_THROW(pd_pole_placement(1.0, 10.0, 1.0, 0.5), ArgumentError);  // Kd < 0
  EXPECT_THROW(pd_pole_placement(0.0, 0.1, 30.0, 0.9), ArgumentError);
}

TEST(Tuning, RelayUltimateGainFormula) {
  EXPECT_NEAR(relay_ultimate_gain(2.0, 0.5), 16.0 / std::numbers::pi, 1e-12);
  EXPECT_THROW(relay_ultimate_gain(1.0, 0.0), ArgumentError);
}

// Plant 1 / (s + 1)^3: phase -180 deg at w = sqrt(3), |G| = 1/8 there, so K_u = 8 and
// T_u = 2 pi / sqrt 3. The describing-function estimate is within a few per cent.
TEST(Tuning, RelayExperimentFindsTheCriticalPoint) {
  const double Ts = 1e-3, d = 1.0;
  RelayTuner relay(d, 0.0, Ts, 3, 2);
  double x1 = 0, x2 = 0, x3 = 0;  // three first-order lags in series
  int k = 0;
  for (; k < 200000 && relay.status() == RelayTuner::Status::Running; ++k) {
    const double u = relay.tick(0.0, x3);
    const int sub = 10;
    for (int n = 0; n < sub; ++n) {
      const double h = Ts / sub;
      x1 += h * (u - x1), x2 += h * (x1 - x2), x3 += h * (x2 - x3);
    }
  }
  ASSERT_EQ(relay.status(), RelayTuner::Status::Done);
  // the true relay limit cycle: T 3.68 s, a 0.163 (K_u 7.8)
  EXPECT_NEAR(relay.Tu(), 2.0 * std::numbers::pi / std::sqrt(3.0), 0.03 * 3.63);
  EXPECT_NEAR(relay.Ku(), 8.0, 0.05 * 8.0);
  EXPECT_NEAR(relay.Ku(), relay_ultimate_gain(d, relay.amplitude()), 1e-12);
  // Ziegler-Nichols PID from the experiment
  const PidGains g = ziegler_nichols(relay.Ku(), relay.Tu(), ZnRule::PID);
  EXPECT_NEAR(g.Kp, 0.6 * 8.0, 0.05 * 4.8);
  // a loop that never switches the relay (hysteresis never crossed) gives no estimate
  RelayTuner flat(d, 0.1, Ts, 3, 2);
  for (int i = 0; i < 100000; ++i) flat.tick(0.0, 0.0);
  EXPECT_EQ(flat.status(), RelayTuner::Status::Running);
  EXPECT_THROW(RelayTuner(d, 0.0, Ts, 0, 2), ArgumentError);
}
