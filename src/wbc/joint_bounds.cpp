// SPDX-License-Identifier: BSD-3-Clause
// Viable joint acceleration bounds (Del Prete 2018); equations in include/sinew/wbc/joint_bounds.hpp.
#include "sinew/wbc/joint_bounds.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sinew::wbc {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Largest a that keeps the joint able to stop before `limit` (distance d = limit - q ahead, in
// the direction of motion v), or -a_max when no a does.
double viability_upper(double d, double v, double a_max, double dt) {
  if (!std::isfinite(d)) return kInf;
  const double A = dt * dt, B = 2.0 * v * dt + a_max * dt * dt, C = v * v - 2.0 * a_max * (d - dt * v);
  const double disc = B * B - 4.0 * A * C;
  if (disc < 0.0) return -a_max;
  return (-B + std::sqrt(disc)) / (2.0 * A);
}

}  // namespace

void viable_acceleration_bounds(double q, double v, double q_min, double q_max, double v_max, double a_max,
                                double dt, double& lo, double& hi) noexcept {
  // position after one step
  const double dt2 = dt * dt;
  double hp = std::isfinite(q_max) ? 2.0 * (q_max - q - dt * v) / dt2 : kInf;
  double lp = std::isfinite(q_min) ? 2.0 * (q_min - q - dt * v) / dt2 : -kInf;
  // viability, both directions (the lower one is the mirror image of the upper one)
  hp = std::min(hp, viability_upper(q_max - q, v, a_max, dt));
  lp = std::max(lp, -viability_upper(q - q_min, -v, a_max, dt));
  const double hv = std::isfinite(v_max) ? (v_max - v) / dt : kInf;
  const double lv = std::isfinite(v_max) ? (-v_max - v) / dt : -kInf;
  lo = std::max({lp, lv, -a_max});
  hi = std::min({hp, hv, a_max});
  if (lo <= hi) return;
  lo = std::max(lp, -a_max);  // drop the velocity bound
  hi = std::min(hp, a_max);
  if (lo <= hi) return;
  // outside the viable set: brake as hard as allowed, away from the violated limit
  if (hp < -a_max) lo = hi = -a_max;
  else lo = hi = a_max;
}

}  // namespace sinew::wbc
