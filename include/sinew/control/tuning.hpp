// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// PID tuning rules.
//
// Ziegler-Nichols ultimate-sensitivity rules (Ziegler and Nichols 1942, "Optimum settings for
// automatic controllers"; Astrom and Hagglund 2006, table 6.2), from the critical gain K_u and
// period T_u:   P: Kp = 0.5 K_u;   PI: Kp = 0.45 K_u, Ti = T_u / 1.2;
//               PID: Kp = 0.6 K_u, Ti = T_u / 2, Td = T_u / 8;   Ki = Kp / Ti, Kd = Kp Td.
//
// Relay auto-tuning (Astrom and Hagglund 1984, "Automatic tuning of simple regulators with
// specifications on phase and amplitude margins", Automatica 20): a relay of amplitude d in the
// loop makes the plant oscillate at its critical period T_u with amplitude a; the describing
// function of the relay gives K_u = 4 d / (pi a).
//
// Pole placement of a PD on the plant J s^2 + b s: the closed loop J s^2 + (b + Kd) s + Kp
// has natural frequency w_n and damping zeta when Kp = J w_n^2, Kd = 2 zeta w_n J - b.
#include <array>
#include <cstdint>

#include "sinew/control/pid.hpp"

namespace sinew::control {

enum class ZnRule { P, PI, PID };

/// Kp, Ki, Kd of the Ziegler-Nichols row (other PidGains fields at their defaults).
/// Throws ArgumentError unless K_u > 0 and T_u > 0.
PidGains ziegler_nichols(double Ku, double Tu, ZnRule rule);

/// K_u = 4 d / (pi a). Throws ArgumentError unless d > 0 and a > 0.
double relay_ultimate_gain(double d, double a);

struct PdGains {
  double Kp = 0.0, Kd = 0.0;
};
/// Kp = J w_n^2, Kd = 2 zeta w_n J - b. Throws ArgumentError unless J > 0, w_n > 0, zeta > 0,
/// b >= 0 and the resulting Kd >= 0 (the plant's own damping already exceeds the target).
PdGains pd_pole_placement(double J, double b, double wn, double zeta);

/// The relay experiment, one sample at a time: u = +d when e = r - y > eps, -d when e < -eps
/// (hysteresis eps), keeping its sign in between. Peaks of y between switches give the
/// amplitude a (half of peak-to-peak), upward switch times the period T_u; both are averaged
/// over the last `periods` periods once these agree within 2 % (the oscillation has settled),
/// after at least `skip` periods. Failed after 200 periods without a settled oscillation.
enum class TuneStatus : std::uint8_t { Running, Done, Failed };
const char* to_string(TuneStatus s) noexcept;

class RelayTuner {
 public:
  using Status = TuneStatus;
  static constexpr int max_periods = 16;
  /// Throws ArgumentError unless d > 0, eps >= 0, 1 <= periods <= max_periods, skip >= 0, Ts > 0.
  RelayTuner(double d, double eps, double Ts, int periods = 4, int skip = 2);
  /// One sample; returns the relay output. noexcept, allocation-free.
  double tick(double r, double y) noexcept;
  Status status() const noexcept { return status_; }
  double amplitude() const noexcept { return a_; }  ///< a, once Done
  double Tu() const noexcept { return Tu_; }        ///< once Done
  double Ku() const noexcept { return Ku_; }        ///< 4 d / (pi a), once Done
  void reset() noexcept;

 private:
  double d_, eps_, Ts_;
  int periods_, skip_;
  Status status_ = Status::Running;
  double t_ = 0.0, u_ = 0.0, ymax_ = 0.0, ymin_ = 0.0, t_up_ = -1.0, a_ = 0.0, Tu_ = 0.0, Ku_ = 0.0;
  std::array<double, max_periods> period_{}, amp_{};  ///< ring of the last periods
  int cycles_ = 0;
};

}  // namespace sinew::control
