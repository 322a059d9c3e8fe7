// SPDX-License-Identifier: BSD-3-Clause
// Clarke, Park, SVPWM and the average inverter; equations in include/sinew/control/foc.hpp.
#include "sinew/control/foc.hpp"

#include <algorithm>
#include <cmath>

namespace sinew::control {

namespace {
constexpr double sqrt3 = 1.7320508075688772;
}

AlphaBeta clarke(const Abc& x) noexcept { return {2.0 / 3.0 * (x.a - 0.5 * x.b - 0.5 * x.c), (x.b - x.c) / sqrt3}; }

Abc inverse_clarke(const AlphaBeta& x) noexcept {
  return {x.alpha, -0.5 * x.alpha + 0.5 * sqrt3 * x.beta, -0.5 * x.alpha - 0.5 * sqrt3 * x.beta};
}

Dq park(const AlphaBeta& x, double theta) noexcept {
  const double c = std::cos(theta), s = std::sin(theta);
  return {x.alpha * c + x.beta * s, -x.alpha * s + x.beta * c};
}

AlphaBeta inverse_park(const Dq& x, double theta) noexcept {
  const double c = std::cos(theta), s = std::sin(theta);
  return {x.d * c - x.q * s, x.d * s + x.q * c};
}

Svpwm svpwm(const AlphaBeta& v, double v_dc) noexcept {
  Svpwm out;
  out.applied = v;
  const double r = std::hypot(v.alpha, v.beta), r_max = v_dc / sqrt3;
  if (r > r_max) {
    out.applied = {v.alpha * r_max / r, v.beta * r_max / r};
    out.limited = true;
  }
  const Abc p = inverse_clarke(out.applied);
  const double offset = -0.5 * (std::max({p.a, p.b, p.c}) + std::min({p.a, p.b, p.c}));
  const auto duty = [&](double x) { return std::clamp(0.5 + (x + offset) / v_dc, 0.0, 1.0); };
  out.duty = {duty(p.a), duty(p.b), duty(p.c)};
  return out;
}

Abc inverter_voltages(const Abc& duty, double v_dc) noexcept {
  const double m = (duty.a + duty.b + duty.c) / 3.0;
  return {v_dc * (duty.a - m), v_dc * (duty.b - m), v_dc * (duty.c - m)};
}

}  // namespace sinew::control
