// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Permanent-magnet synchronous motor in the rotor (d-q) frame (Krishnan 2001, "Electric Motor
// Drives", section 9.3), electrical angle theta_e = p theta_m, omega_e = p omega_m:
//   L_d di_d/dt = v_d - R i_d + omega_e L_q i_q
//   L_q di_q/dt = v_q - R i_q - omega_e (L_d i_d + lambda_m)
//   tau_m = 3/2 p (lambda_m i_q + (L_d - L_q) i_d i_q)      (amplitude-invariant d-q)
// so with i_d = 0 the torque constant is K_t = 3/2 p lambda_m. The mechanics (rotor inertia,
// gear, load) are the JointPlant's; the motor only turns voltages into currents and torque.
// step() integrates the currents with forward Euler over n_sub sub-steps of dt (dt / n_sub well
// below L / R).
//
// Sensing: a current sensor quantises to lsb (ideal ADC, round to nearest); an incremental
// encoder of cpr counts per motor revolution reports floor(theta_m cpr / 2 pi) counts.
#include "sinew/control/foc.hpp"

namespace sinew::control {

struct PmsmParams {
  double R = 0.5;            ///< phase resistance [Ohm]
  double Ld = 5e-4, Lq = 5e-4;  ///< d, q inductances [H]
  double lambda_m = 0.1 / 6.0;  ///< flux linkage [Wb] (K_t = 3/2 p lambda_m = 0.1 Nm/A)
  int pole_pairs = 4;
  double K_t() const noexcept { return 1.5 * pole_pairs * lambda_m; }
  /// Throws ArgumentError unless R, Ld, Lq, lambda_m > 0 and pole_pairs >= 1.
  void check() const;
};

class Pmsm {
 public:
  explicit Pmsm(const PmsmParams& p);
  /// Advances the currents by dt under v (d-q) at motor speed omega_m [rad/s].
  void step(const Dq& v, double omega_m, double dt, int n_sub = 4) noexcept;
  double torque() const noexcept;
  const Dq& current() const noexcept { return i_; }
  void reset() noexcept { i_ = {}; }
  const PmsmParams& params() const noexcept { return p_; }

 private:
  PmsmParams p_;
  Dq i_;
};

/// Round to the nearest multiple of lsb (lsb > 0).
double quantize(double x, double lsb) noexcept;
/// Motor angle seen through an encoder of cpr counts per revolution: floor(theta cpr / 2 pi) 2 pi / cpr.
double encoder_angle(double theta_m, int cpr) noexcept;

}  // namespace sinew::control
