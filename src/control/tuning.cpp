// SPDX-License-Identifier: BSD-3-Clause
// Ziegler-Nichols, relay auto-tuning and PD pole placement; equations in
// include/sinew/control/tuning.hpp.
#include "sinew/control/tuning.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "sinew/error.hpp"

namespace sinew::control {

PidGains ziegler_nichols(double Ku, double Tu, ZnRule rule) {
  if (!(std::isfinite(Ku) && std::isfinite(Tu) && Ku > 0.0 && Tu > 0.0))
    throw ArgumentError("ziegler_nichols: K_u and T_u must be finite and > 0");
  PidGains g;
  switch (rule) {
    case ZnRule::P: g.Kp = 0.5 * Ku; break;
    case ZnRule::PI: g.Kp = 0.45 * Ku, g.Ki = g.Kp / (Tu / 1.2); break;
    case ZnRule::PID: g.Kp = 0.6 * Ku, g.Ki = g.Kp / (Tu / 2.0), g.Kd = g.Kp * Tu / 8.0; break;
  }
  return g;
}

double relay_ultimate_gain(double d, double a) {
  if (!(std::isfinite(d) && std::isfinite(a) && d > 0.0 && a > 0.0))
    throw ArgumentError("relay_ultimate_gain: relay amplitude d and oscillation amplitude a must be > 0");
  return 4.0 * d / (std::numbers::pi * a);
}

PdGains pd_pole_placement(double J, double b, double wn, double zeta) {
  if (!(std::isfinite(J) && J > 0.0 && std::isfinite(wn) && wn > 0.0 && std::isfinite(zeta) && zeta > 0.0 &&
        std::isfinite(b) && b >= 0.0))
    throw ArgumentError("pd_pole_placement: need J > 0, b >= 0, w_n > 0, zeta > 0");
  PdGains g{J * wn * wn, 2.0 * zeta * wn * J - b};
  if (g.Kd < 0.0)
    throw ArgumentError("pd_pole_placement: Kd = 2 zeta w_n J - b = " + std::to_string(g.Kd) +
                        " < 0: the plant's damping b alone exceeds the target; raise w_n or zeta");
  return g;
}

RelayTuner::RelayTuner(double d, double eps, double Ts, int periods, int skip)
    : d_(d), eps_(eps), Ts_(Ts), periods_(periods), skip_(skip) {
  if (!(d > 0.0 && eps >= 0.0 && Ts > 0.0 && periods >= 1 && periods <= max_periods && skip >= 0 && std::isfinite(d) &&
        std::isfinite(eps)))
    throw ArgumentError("RelayTuner: need d > 0, eps >= 0, Ts > 0, 1 <= periods <= " + std::to_string(max_periods) + ", skip >= 0");
  reset();
}

void RelayTuner::reset() noexcept {
  status_ = Status::Running;
  t_ = 0.0, u_ = d_, ymax_ = -INFINITY, ymin_ = INFINITY, t_up_ = -1.0, a_ = Tu_ = Ku_ = 0.0;
  period_.fill(0.0), amp_.fill(0.0);
  cycles_ = 0;
}

double RelayTuner::tick(double r, double y) noexcept {
  t_ += Ts_;
  if (status_ != Status::Running) return 0.0;
  ymax_ = std::fmax(ymax_, y), ymin_ = std::fmin(ymin_, y);
  const double e = r - y;
  if (u_ < 0.0 && e > eps_) {
    // An upward switch closes one period: [ymin, ymax] is this period's swing.
    u_ = d_;
    if (t_up_ >= 0.0) {
      period_[cycles_ % periods_] = t_ - t_up_, amp_[cycles_ % periods_] = 0.5 * (ymax_ - ymin_);
      ++cycles_;
      if (cycles_ >= std::max(skip_, periods_)) {
        double T = 0.0, a = 0.0, dT = 0.0, da = 0.0;
        for (int k = 0; k < periods_; ++k) T += period_[k] / periods_, a += amp_[k] / periods_;
        for (int k = 0; k < periods_; ++k) dT = std::fmax(dT, std::abs(period_[k] - T)), da = std::fmax(da, std::abs(amp_[k] - a));
        if (dT <= 0.02 * T && da <= 0.02 * a && a > 0.0) {
          a_ = a, Tu_ = T, Ku_ = 4.0 * d_ / (std::numbers::pi * a_);
          status_ = Status::Done;
        } else if (cycles_ >= 200) {
          status_ = Status::Failed;
        }
      }
    }
    t_up_ = t_;
    ymax_ = -INFINITY, ymin_ = INFINITY;
  } else if (u_ > 0.0 && e < -eps_) {
    u_ = -d_;
  }
  return status_ == Status::Running ? u_ : 0.0;
}

const char* to_string(TuneStatus s) noexcept {
  switch (s) {
    case TuneStatus::Running: return "running";
    case TuneStatus::Done: return "done";
    case TuneStatus::Failed: return "failed";
  }
  return "?";
}

}  // namespace sinew::control
