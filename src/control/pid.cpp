// SPDX-License-Identifier: BSD-3-Clause
// PID in positional and incremental forms; equations in include/sinew/control/pid.hpp.
#include "sinew/control/pid.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "sinew/error.hpp"

namespace sinew::control {

const char* to_string(AntiWindup a) noexcept {
  switch (a) {
    case AntiWindup::None: return "none";
    case AntiWindup::Conditional: return "conditional";
    case AntiWindup::BackCalc: return "back-calculation";
    case AntiWindup::Clamping: return "clamping";
  }
  return "?";
}

void Pid::configure(const PidGains& g, double Ts, PidForm form) {
  const auto fin = [](double x) { return std::isfinite(x); };
  if (!(fin(Ts) && Ts > 0.0)) throw ArgumentError("pid: sample time Ts must be finite and > 0, got " + std::to_string(Ts));
  if (!(fin(g.Kp) && fin(g.Ki) && fin(g.Kd) && fin(g.b) && fin(g.c)))
    throw ArgumentError("pid: gains Kp, Ki, Kd and setpoint weights b, c must be finite");
  if (!(fin(g.Tf) && g.Tf >= 0.0)) throw ArgumentError("pid: derivative filter Tf must be finite and >= 0");
  if (std::isnan(g.u_min) || std::isnan(g.u_max) || !(g.u_min <= g.u_max))
    throw ArgumentError("pid: output limits need u_min <= u_max");
  if (std::isnan(g.rate_max) || !(g.rate_max > 0.0)) throw ArgumentError("pid: rate limit must be > 0 (infinity: none)");
  if (!(fin(g.Tt) && g.Tt >= 0.0)) throw ArgumentError("pid: tracking time Tt must be finite and >= 0");
  g_ = g, Ts_ = Ts, form_ = form;
  Tt_ = g.Tt;
  if (Tt_ == 0.0) {
    if (g.Kp > 0.0 && g.Ki > 0.0) {
      const double Ti = g.Kp / g.Ki, Td = g.Kd / g.Kp;
      Tt_ = Td > 0.0 ? std::sqrt(Ti * Td) : Ti;
    } else {
      Tt_ = g.Ki != 0.0 ? 1.0 / std::abs(g.Ki) : 1.0;
    }
  }
  Tt_ = std::max(Tt_, Ts);  // Ts / Tt <= 1: the tracking correction cannot overshoot
  reset();
}

void Pid::reset(double u0) noexcept {
  first_ = true;
  I_ = u0;
  D_ = 0.0, u_ = u0, v_ = u0, ed_prev_ = 0.0, p_prev_ = 0.0, ff_prev_ = 0.0;
  sat_ = Saturation::None;
}

double Pid::limit(double v) noexcept {
  double u = v;
  sat_ = Saturation::None;
  if (std::isfinite(g_.rate_max)) {
    const double du = g_.rate_max * Ts_;
    if (u > u_ + du) u = u_ + du, sat_ = Saturation::Rate;
    else if (u < u_ - du) u = u_ - du, sat_ = Saturation::Rate;
  }
  if (u >= g_.u_max && v > g_.u_max) u = g_.u_max, sat_ = Saturation::Upper;
  else if (u <= g_.u_min && v < g_.u_min) u = g_.u_min, sat_ = Saturation::Lower;
  else u = std::clamp(u, g_.u_min, g_.u_max);
  return u;
}

double Pid::tick(double r, double y, double u_ff) noexcept { return step(r, y, 0.0, false, u_ff); }
double Pid::tick(double r, double y, double rd, double yd, double u_ff) noexcept {
  return step(r, y, g_.c * rd - yd, true, u_ff);
}

double Pid::step(double r, double y, double ed_rate, bool have_rate, double u_ff) noexcept {
  const double e = r - y, p = g_.Kp * (g_.b * r - y), ed = g_.c * r - y;
  const double D_prev = D_;
  if (have_rate) D_ = (g_.Tf * D_ + g_.Kd * Ts_ * ed_rate) / (g_.Tf + Ts_);
  else if (!first_) D_ = (g_.Tf * D_ + g_.Kd * (ed - ed_prev_)) / (g_.Tf + Ts_);
  ed_prev_ = ed;
  const double di = g_.Ki * Ts_ * e;
  // Would the integrator push the output further into the limit it hit last time?
  const auto into_limit = [&](double v, double u) { return (v > u && di > 0.0) || (v < u && di < 0.0); };
  if (form_ == PidForm::Positional) {
    v_ = p + I_ + D_ + u_ff;
    u_ = limit(v_);
    if (g_.Ki != 0.0) {
      switch (g_.anti_windup) {
        case AntiWindup::None: I_ += di; break;
        case AntiWindup::Conditional:
          if (!(saturated() && into_limit(v_, u_))) I_ += di;
          break;
        case AntiWindup::BackCalc: I_ += di + Ts_ / Tt_ * (u_ - v_); break;
        case AntiWindup::Clamping: {
          I_ += di;
          const double rest = p + D_ + u_ff;
          I_ = std::clamp(I_, std::min(0.0, g_.u_min - rest), std::max(0.0, g_.u_max - rest));
          break;
        }
      }
    }
  } else {
    // I_ is the accumulated output: saturated (anti-windup), or unsaturated for None.
    const double rest = (p - p_prev_) + (D_ - D_prev) + (u_ff - ff_prev_);
    const double u_prev = u_;
    v_ = I_ + rest + di;
    u_ = limit(v_);
    if (g_.anti_windup == AntiWindup::Conditional && saturated() && into_limit(v_, u_)) {
      u_ = u_prev;
      v_ = I_ + rest;
      u_ = limit(v_);
    }
    I_ = g_.anti_windup == AntiWindup::None ? v_ : u_;
  }
  p_prev_ = p, ff_prev_ = u_ff, first_ = false;
  return u_;
}

}  // namespace sinew::control
