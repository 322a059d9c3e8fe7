// SPDX-License-Identifier: BSD-3-Clause
// Geared joint with viscous and Coulomb friction; equations in include/sinew/control/joint_plant.hpp.
#include "sinew/control/joint_plant.hpp"

#include <algorithm>
#include <cmath>

#include "sinew/error.hpp"

namespace sinew::control {

void JointParams::check() const {
  const auto ok = [](double x) { return std::isfinite(x) && x >= 0.0; };
  if (!(ok(J_L) && ok(J_m) && J_total() > 0.0)) throw ArgumentError("joint: inertias J_L, J_m must be >= 0 with J_L + N^2 J_m > 0");
  if (!(ok(N) && N > 0.0)) throw ArgumentError("joint: gear ratio N must be > 0");
  if (!(ok(b) && ok(tau_c))) throw ArgumentError("joint: friction b and tau_c must be >= 0");
  if (!(ok(K_t) && K_t > 0.0 && ok(I_max) && I_max > 0.0)) throw ArgumentError("joint: K_t and I_max must be > 0");
}

JointPlant::JointPlant(const JointParams& p) : p_(p) {
  p_.check();
  J_ = p_.J_total();
}

void JointPlant::step(double tau, double dt) noexcept {
  if (v_ == 0.0 && std::abs(tau) <= p_.tau_c) {
    a_ = 0.0;  // sticking
    return;
  }
  const double s = v_ != 0.0 ? std::copysign(1.0, v_) : std::copysign(1.0, tau);
  a_ = (tau - p_.b * v_ - p_.tau_c * s) / J_;
  double v = v_ + a_ * dt;
  if (v_ != 0.0 && v * v_ < 0.0 && std::abs(tau) <= p_.tau_c) v = 0.0;  // stops within the step
  v_ = v;
  q_ += v_ * dt;
}

void JointPlant::step_current(double i, double dt) noexcept {
  step(p_.torque_for(std::clamp(i, -p_.I_max, p_.I_max)), dt);
}

}  // namespace sinew::control
