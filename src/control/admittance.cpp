// SPDX-License-Identifier: BSD-3-Clause
// Admittance filter; equations in include/sinew/control/admittance.hpp.
#include "sinew/control/admittance.hpp"

#include <cmath>

#include <unsupported/Eigen/MatrixFunctions>

#include "sinew/error.hpp"
#include "sinew/spatial/so3.hpp"

namespace sinew::control {

Admittance::Admittance(const AdmittanceParams& params, double Ts) : p_(params), Ts_(Ts) {
  if (!(Ts > 0) || !std::isfinite(Ts)) throw ArgumentError("admittance: the sample time must be positive and finite");
  if (!p_.M.allFinite() || !p_.D.allFinite() || !p_.K.allFinite() || (p_.M.array() <= 0).any() ||
      (p_.D.array() < 0).any() || (p_.K.array() < 0).any() || !(p_.max_offset.array() > 0).all())
    throw ArgumentError("admittance: masses and offset bounds must be > 0, damping and stiffness >= 0");
  for (int i = 0; i < 6; ++i) {
    Eigen::Matrix3d F = Eigen::Matrix3d::Zero();
    F(0, 1) = 1.0;
    F(1, 0) = -p_.K[i] / p_.M[i];
    F(1, 1) = -p_.D[i] / p_.M[i];
    F(1, 2) = 1.0 / p_.M[i];
    const Eigen::Matrix3d E = (F * Ts).exp();
    discrete_[i] = E.topRows<2>();
  }
}

void Admittance::tick(const Vector6& F) noexcept {
  saturated_ = 0;
  for (int i = 0; i < 6; ++i) {
    const auto& G = discrete_[i];
    double x = G(0, 0) * x_[i] + G(0, 1) * xd_[i] + G(0, 2) * F[i];
    double v = G(1, 0) * x_[i] + G(1, 1) * xd_[i] + G(1, 2) * F[i];
    const double lim = p_.max_offset[i];
    if (std::abs(x) > lim) {
      x = std::copysign(lim, x);
      if (v * x > 0) v = 0.0;
      ++saturated_;
    }
    x_[i] = x;
    xd_[i] = v;
    xdd_[i] = (F[i] - p_.D[i] * v - p_.K[i] * x) / p_.M[i];
  }
}

void Admittance::reset() noexcept {
  saturated_ = 0;
  x_.setZero();
  xd_.setZero();
  xdd_.setZero();
}

TaskReference Admittance::reference(const TaskReference& nominal) const noexcept {
  TaskReference r = nominal;
  r.pose.translation += x_.head<3>();
  r.pose.rotation = exp3(x_.tail<3>()) * nominal.pose.rotation;
  r.velocity += xd_;
  r.acceleration += xdd_;
  return r;
}

}  // namespace sinew::control
