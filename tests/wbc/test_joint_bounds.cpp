// SPDX-License-Identifier: BSD-3-Clause
// Viable joint acceleration bounds (wbc/joint_bounds.hpp): closed forms at rest, and the property
// that defines them: from a viable state, any acceleration inside the bounds leads to a state that
// is still viable and inside the limits, forever (checked over long random rollouts).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "sinew/wbc/joint_bounds.hpp"

namespace sinew::wbc {
namespace {

constexpr double kDt = 1e-3;

TEST(JointBounds, AtRestFarFromTheLimitsTheyAreTheAccelerationLimit) {
  double lo, hi;
  viable_acceleration_bounds(0.0, 0.0, -1.0, 1.0, 5.0, 20.0, kDt, lo, hi);
  EXPECT_DOUBLE_EQ(lo, -20.0);
  EXPECT_DOUBLE_EQ(hi, 20.0);
}

TEST(JointBounds, VelocityLimitBoundsTheNextVelocity) {
  double lo, hi;
  viable_acceleration_bounds(0.0, 4.99, -10.0, 10.0, 5.0, 1e3, kDt, lo, hi);
  EXPECT_NEAR(hi, (5.0 - 4.99) / kDt, 1e-9);
}

TEST(JointBounds, MovingTowardsTheLimitBrakesInTime) {
  // v = 2 rad/s, 0.12 rad from the limit, a_max 20: stopping takes v^2 / (2 a_max) = 0.1 rad, so
  // the joint may still speed up a little; at 0.1 rad it must brake
  double lo, hi;
  viable_acceleration_bounds(0.88, 2.0, -1.0, 1.0, 10.0, 20.0, kDt, lo, hi);
  EXPECT_GT(hi, 0.0);
  viable_acceleration_bounds(0.9005, 2.0, -1.0, 1.0, 10.0, 20.0, kDt, lo, hi);
  EXPECT_LT(hi, 0.0);
  EXPECT_GE(hi, -20.0);
}

TEST(JointBounds, InfiniteLimitsLeaveOnlyTheAccelerationLimit) {
  const double inf = std::numeric_limits<double>::infinity();
  double lo, hi;
  viable_acceleration_bounds(3.0, 100.0, -inf, inf, inf, 7.0, kDt, lo, hi);
  EXPECT_DOUBLE_EQ(lo, -7.0);
  EXPECT_DOUBLE_EQ(hi, 7.0);
}

TEST(JointBounds, ViableStatesStayViableAndInsideTheLimits) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double qmin = -1.0, qmax = 1.5, vmax = 3.0, amax = 30.0;
  int rollouts = 0;
  for (int trial = 0; trial < 200; ++trial) {
    double q = qmin + (qmax - qmin) * u(rng), v = vmax * (2 * u(rng) - 1);
    // keep only viable starts: able to stop inside the limits
    if (v > 0 && v * v > 2 * amax * (qmax - q)) continue;
    if (v < 0 && v * v > 2 * amax * (q - qmin)) continue;
    ++rollouts;
    for (int k = 0; k < 3000; ++k) {
      double lo, hi;
      viable_acceleration_bounds(q, v, qmin, qmax, vmax, amax, kDt, lo, hi);
      ASSERT_LE(lo, hi + 1e-9) << "trial " << trial << " step " << k;
      const double a = lo + (hi - lo) * (u(rng) < 0.3 ? 1.0 : u(rng));  // often pushes the upper bound
      q += kDt * v + 0.5 * kDt * kDt * a, v += kDt * a;
      ASSERT_LE(q, qmax + 1e-9) << "trial " << trial << " step " << k;
      ASSERT_GE(q, qmin - 1e-9) << "trial " << trial << " step " << k;
      ASSERT_LE(std::abs(v), vmax + 1e-9) << "trial " << trial << " step " << k;
    }
  }
  EXPECT_GT(rollouts, 100);
}

}  // namespace
}  // namespace sinew::wbc
