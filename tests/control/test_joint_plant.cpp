// SPDX-License-Identifier: BSD-3-Clause
// The geared joint: reflected inertia, current limit, viscous and Coulomb friction (stick-slip).
#include <gtest/gtest.h>

#include <cmath>

#include "sinew/control/joint_plant.hpp"
#include "sinew/error.hpp"

using namespace sinew;
using namespace sinew::control;

TEST(JointPlant, ReflectedInertiaAndCurrentLimit) {
  JointParams p;
  EXPECT_DOUBLE_EQ(p.J_total(), 1.0);
  EXPECT_DOUBLE_EQ(p.torque_for(10.0), 100.0);  // N K_t I_max
  EXPECT_DOUBLE_EQ(p.current_for(900.0), 90.0);
  JointPlant a(p), b(p);
  for (int k = 0; k < 100; ++k) a.step_current(90.0, 1e-3), b.step(100.0, 1e-3);
  EXPECT_DOUBLE_EQ(a.v(), b.v());  // 90 A is clamped to 10 A
  // viscous only: v(t) = tau / b (1 - exp(-b t / J)), semi-implicit Euler at 1e-5
  JointPlant c(p);
  for (int k = 0; k < 100000; ++k) c.step(1.0, 1e-5);
  EXPECT_NEAR(c.v(), 10.0 * (1.0 - std::exp(-0.1)), 1e-4);
  p.N = -1.0;
  EXPECT_THROW(JointPlant{p}, ArgumentError);
}

TEST(JointPlant, CoulombFrictionSticksAndStops) {
  JointParams p;
  p.tau_c = 2.0, p.b = 0.0;
  JointPlant j(p);
  for (int k = 0; k < 1000; ++k) j.step(1.9, 1e-3);  // below tau_c: sticks
  EXPECT_EQ(j.v(), 0.0);
  EXPECT_EQ(j.q(), 0.0);
  for (int k = 0; k < 1000; ++k) j.step(3.0, 1e-3);  // 1 Nm net for 1 s on J = 1
  EXPECT_NEAR(j.v(), 1.0, 1e-9);
  // released: decelerates at tau_c / J = 2 rad/s^2 and stops at zero, not oscillating around it
  for (int k = 0; k < 1000; ++k) j.step(0.0, 1e-3);
  EXPECT_EQ(j.v(), 0.0);
  EXPECT_NEAR(j.q(), 0.5 + 0.25, 2e-3);  // 1/2 a t^2 up, then v^2 / (2 tau_c)
}
