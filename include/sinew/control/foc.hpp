// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Field-oriented control transforms and space-vector PWM (Krishnan 2001, "Electric Motor
// Drives", sections 3.2 and 2.8; Holmes and Lipo 2003, "Pulse Width Modulation for Power
// Converters", section 6.4). Amplitude-invariant Clarke transform:
//   alpha = 2/3 (a - b/2 - c/2),  beta = (b - c) / sqrt 3;   inverse: a = alpha,
//   b = -alpha/2 + sqrt3/2 beta,  c = -alpha/2 - sqrt3/2 beta.
// Park (rotor frame at electrical angle theta):  d = alpha cos + beta sin,
//   q = -alpha sin + beta cos;   inverse Park:  alpha = d cos - q sin,  beta = d sin + q cos.
// SVPWM by min-max (zero-sequence) injection, which gives the same duty cycles as the sector
// form: v_x' = v_x - (max + min) / 2, duty_x = 1/2 + v_x' / V_dc. Its linear range is the circle
// |v_alpha beta| <= V_dc / sqrt 3; a longer vector is shortened to it, keeping its angle (the bus
// voltage limit), and reported.
namespace sinew::control {

struct AlphaBeta {
  double alpha = 0.0, beta = 0.0;
};
struct Dq {
  double d = 0.0, q = 0.0;
};
struct Abc {
  double a = 0.0, b = 0.0, c = 0.0;
};

AlphaBeta clarke(const Abc& x) noexcept;
Abc inverse_clarke(const AlphaBeta& x) noexcept;
Dq park(const AlphaBeta& x, double theta) noexcept;
AlphaBeta inverse_park(const Dq& x, double theta) noexcept;

struct Svpwm {
  Abc duty;                ///< duty cycles in [0, 1]
  AlphaBeta applied;       ///< the voltage vector the duties produce
  bool limited = false;    ///< the request exceeded V_dc / sqrt 3
};
/// Duty cycles of the voltage vector v on the bus voltage v_dc > 0.
Svpwm svpwm(const AlphaBeta& v, double v_dc) noexcept;

/// Average model of the two-level inverter: phase voltages (star, neutral-free) of the duties,
///   v_x = V_dc (duty_x - (duty_a + duty_b + duty_c) / 3).
Abc inverter_voltages(const Abc& duty, double v_dc) noexcept;

}  // namespace sinew::control
