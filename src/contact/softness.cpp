// SPDX-License-Identifier: BSD-3-Clause
// Contact softness and its physical-units mapping; equations in include/sinew/contact/softness.hpp
// (MuJoCo documentation, "Computation: soft constraints" and "solimp").
#include "sinew/contact/softness.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "sinew/error.hpp"

namespace sinew::contact {

double impedance(const Softness& s, double r) noexcept {
  const double x = s.width > 0.0 ? std::min(1.0, std::abs(r) / s.width) : 1.0;
  const double mid = std::clamp(s.midpoint, 1e-4, 1.0 - 1e-4), p = std::max(1.0, s.power);
  double y;
  if (x <= mid)
    y = std::pow(x, p) / std::pow(mid, p - 1.0);
  else
    y = 1.0 - std::pow(1.0 - x, p) / std::pow(1.0 - mid, p - 1.0);
  const double d = s.imp_min + y * (s.imp_max - s.imp_min);
  return std::clamp(d, 1e-4, 0.9999);
}

ReferenceGains reference_gains(const Softness& s, double dt) noexcept {
  const double dmax = std::clamp(s.imp_max, 1e-4, 0.9999);
  ReferenceGains g;
  if (s.time_constant > 0.0) {
    const double tau = std::max(s.time_constant, 2.0 * dt), zeta = s.damping_ratio;
    g.damping = 2.0 / (dmax * tau);
    g.stiffness = 1.0 / (dmax * dmax * tau * tau * zeta * zeta);
  } else {
    g.damping = -s.damping_ratio / dmax;
    g.stiffness = -s.time_constant / (dmax * dmax);
  }
  return g;
}

Softness softness_from_spring(double k, double c, double m, double d) {
  if (!(k > 0.0) || !(c >= 0.0) || !(m > 0.0) || !(d > 0.0 && d < 1.0))
    throw ArgumentError("softness_from_spring: need stiffness k > 0 (got " + std::to_string(k) +
                        "), damping c >= 0 (got " + std::to_string(c) + "), effective mass m > 0 (got " +
                        std::to_string(m) + ") and impedance d in (0, 1) (got " + std::to_string(d) + ")");
  Softness s;
  s.time_constant = -(1.0 - d) * k / m;
  s.damping_ratio = -(1.0 - d) * c / m;
  s.imp_min = s.imp_max = d;
  return s;
}

Softness softness_from_penetration(double load, double penetration, double damping_ratio, double m, double d) {
  if (!(load > 0.0) || !(penetration > 0.0) || !(damping_ratio >= 0.0) || !(m > 0.0))
    throw ArgumentError("softness_from_penetration: need load > 0 (got " + std::to_string(load) +
                        " N), penetration > 0 (got " + std::to_string(penetration) +
                        " m), damping ratio >= 0 (got " + std::to_string(damping_ratio) + ") and m > 0 (got " +
                        std::to_string(m) + " kg)");
  const double k = load / penetration;
  return softness_from_spring(k, 2.0 * damping_ratio * std::sqrt(k * m), m, d);
}

}  // namespace sinew::contact
