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
  if (!(d > 0.0 && eps >= 0.0 && Ts > 0.0 && periods >= 1 && skip >= 0 && std::isfinite(d) && std::isfinite(eps)))
    throw ArgumentError("RelayTuner: need d > 0, eps >= 0, Ts > 0, periods >= 1, skip >= 0");
  reset();
}

void RelayTuner::reset() noexcept {
  status_ = Status::Running;
  t_ = 0.0, u_ = d_, ymax_ = -INFINITY, ymin_ = INFINITY, t_up_ = -1.0, a_sum_ = 0.0, a_ = Tu_ = Ku_ = 0.0;
  t_first_ = 0.0, cycles_ = 0;
}

double RelayTuner::tick(double r, double y) noexcept {
  t_ += Ts_;
  if (status_ == Status::Done) return 0.0;
  ymax_ = std::fmax(ymax_, y), ymin_ = std::fmin(ymin_, y);
  const double e = r - y;
  if (u_ < 0.0 && e > eps_) {
    // An upward switch closes one period: [ymin, ymax] is this period's swing.
    u_ = d_;
    if (t_up_ >= 0.0) {
      ++cycles_;
      if (cycles_ == skip_ + 1) t_first_ = t_up_;
      if (cycles_ > skip_) a_sum_ += 0.5 * (ymax_ - ymin_);
      if (cycles_ == skip_ + periods_) {
        a_ = a_sum_ / periods_;
        Tu_ = (t_ - t_first_) / periods_;
        Ku_ = 4.0 * d_ / (std::numbers::pi * a_);
        status_ = Status::Done;
      }
    }
    t_up_ = t_;
    ymax_ = -INFINITY, ymin_ = INFINITY;
  } else if (u_ > 0.0 && e < -eps_) {
    u_ = -d_;
  }
  return status_ == Status::Done ? 0.0 : u_;
}

}  // namespace sinew::control
