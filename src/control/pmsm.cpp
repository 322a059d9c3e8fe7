// SPDX-License-Identifier: BSD-3-Clause
// PMSM in d-q and sensor quantisation; equations in include/sinew/control/pmsm.hpp.
#include "sinew/control/pmsm.hpp"

#include <cmath>
#include <numbers>

#include "sinew/error.hpp"

namespace sinew::control {

void PmsmParams::check() const {
  const auto pos = [](double x) { return std::isfinite(x) && x > 0.0; };
  if (!(pos(R) && pos(Ld) && pos(Lq) && pos(lambda_m) && pole_pairs >= 1))
    throw ArgumentError("pmsm: R, Ld, Lq and the flux linkage must be > 0, pole pairs >= 1");
}

Pmsm::Pmsm(const PmsmParams& p) : p_(p) { p_.check(); }

void Pmsm::step(const Dq& v, double omega_m, double dt, int n_sub) noexcept {
  const double we = p_.pole_pairs * omega_m, h = dt / (n_sub > 0 ? n_sub : 1);
  for (int k = 0; k < n_sub; ++k) {
    const double did = (v.d - p_.R * i_.d + we * p_.Lq * i_.q) / p_.Ld;
    const double diq = (v.q - p_.R * i_.q - we * (p_.Ld * i_.d + p_.lambda_m)) / p_.Lq;
    i_.d += h * did, i_.q += h * diq;
  }
}

double Pmsm::torque() const noexcept {
  return 1.5 * p_.pole_pairs * (p_.lambda_m * i_.q + (p_.Ld - p_.Lq) * i_.d * i_.q);
}

double quantize(double x, double lsb) noexcept { return std::round(x / lsb) * lsb; }

double encoder_angle(double theta_m, int cpr) noexcept {
  const double step = 2.0 * std::numbers::pi / cpr;
  return std::floor(theta_m / step) * step;
}

}  // namespace sinew::control
