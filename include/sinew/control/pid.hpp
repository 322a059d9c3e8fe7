// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// PID controller at a sample time Ts, positional and incremental (velocity) forms
// (Astrom and Hagglund 2006, "Advanced PID Control", sections 3.3-3.5 and 13.3).
//
//   v = Kp (b r - y) + I + D + u_ff,             u = sat(rate_limit(v))
//   I_{k+1} = I_k + Ki Ts (r - y)                                   (forward Euler)
//   Tf dD/dt + D = Kd d(c r - y)/dt  ->  D_k = (Tf D_{k-1} + Kd (e_d,k - e_d,k-1)) / (Tf + Ts)
//                                                                  (backward difference)
// b, c: setpoint weights of the proportional and derivative terms (c = 0: derivative on the
// measurement, no derivative kick; the closed loop of a PD on J s^2 + b s is then exactly
// Kp / (J s^2 + (b + Kd) s + Kp)).
//
// Anti-windup (u saturated at [u_min, u_max] or by the rate limit):
//   Conditional  the integrator stops while the output is saturated and the error would
//                drive it further into saturation;
//   BackCalc     I_{k+1} = I_k + Ki Ts e + (Ts / Tt) (u - v), tracking time Tt (0: sqrt(Ti Td),
//                or Ti for a PI, with Ti = Kp / Ki, Td = Kd / Kp);
//   Clamping     I is clamped so that it never pushes v past a limit:
//                I in [min(0, u_min - P - D), max(0, u_max - P - D)].
//
// Incremental form: u_k = sat(u_{k-1} + du_k),
//   du_k = Kp (b r_k - y_k - b r_{k-1} + y_{k-1}) + Ki Ts e_k + D_k - D_{k-1} + u_ff,k - u_ff,k-1.
// Its state is the output itself, so storing the saturated output is the anti-windup
// (BackCalc and Clamping behave so); Conditional in addition drops Ki Ts e_k while saturated in
// the error's direction; None stores the unsaturated output (the integrator winds up).
//
// tick() is noexcept and allocation-free; Pid is configured once (configure() throws
// sinew::ArgumentError on bad gains).
#include <limits>

namespace sinew::control {

enum class AntiWindup { None, Conditional, BackCalc, Clamping };
const char* to_string(AntiWindup a) noexcept;

/// Which limit the last tick's output hit.
enum class Saturation { None, Upper, Lower, Rate };

struct PidGains {
  double Kp = 0.0, Ki = 0.0, Kd = 0.0;
  double Tf = 0.0;       ///< derivative filter time constant [s] (0: no filter)
  double b = 1.0, c = 1.0;  ///< setpoint weights of P and D
  double u_min = -std::numeric_limits<double>::infinity();
  double u_max = std::numeric_limits<double>::infinity();
  double rate_max = std::numeric_limits<double>::infinity();  ///< |du/dt| limit [units/s]
  AntiWindup anti_windup = AntiWindup::BackCalc;
  double Tt = 0.0;       ///< tracking time of BackCalc [s] (0: default above)
};

enum class PidForm { Positional, Incremental };

class Pid {
 public:
  Pid() = default;
  /// Throws ArgumentError unless Ts > 0, gains finite, u_min <= u_max, rate_max > 0, Tf >= 0.
  Pid(const PidGains& g, double Ts, PidForm form = PidForm::Positional) { configure(g, Ts, form); }
  void configure(const PidGains& g, double Ts, PidForm form = PidForm::Positional);

  /// One sample: setpoint r, measurement y, feed-forward u_ff; the derivative is the filtered
  /// backward difference of c r - y. Returns the saturated, rate-limited output.
  double tick(double r, double y, double u_ff = 0.0) noexcept;
  /// Same with the derivative of c r - y given as c rd - yd (measured velocity, reference
  /// velocity), through the same filter.
  double tick(double r, double y, double rd, double yd, double u_ff) noexcept;

  /// Clears the state; the first tick after a reset has no derivative kick and, when u0 is
  /// given, starts the integrator (positional) or the output (incremental) at u0 (bumpless).
  void reset(double u0 = 0.0) noexcept;

  double output() const noexcept { return u_; }
  double unsaturated() const noexcept { return v_; }  ///< v before the limits
  double integral() const noexcept { return I_; }
  Saturation saturation() const noexcept { return sat_; }
  bool saturated() const noexcept { return sat_ != Saturation::None; }
  const PidGains& gains() const noexcept { return g_; }
  double Ts() const noexcept { return Ts_; }
  PidForm form() const noexcept { return form_; }

 private:
  double step(double r, double y, double ed_rate, bool have_rate, double u_ff) noexcept;
  double limit(double v) noexcept;
  PidGains g_;
  double Ts_ = 1e-3, Tt_ = 1.0;
  PidForm form_ = PidForm::Positional;
  bool first_ = true;
  double I_ = 0.0, D_ = 0.0, u_ = 0.0, v_ = 0.0, ed_prev_ = 0.0, p_prev_ = 0.0, ff_prev_ = 0.0;
  Saturation sat_ = Saturation::None;
};

}  // namespace sinew::control
