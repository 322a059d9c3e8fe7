// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A geared joint driven by a motor, seen from the load side (Spong, Hutchinson and Vidyasagar
// 2006, "Robot Modeling and Control", section 6.2):
//   J_total qdd = tau - b qd - tau_c sign(qd),     J_total = J_L + N^2 J_m,
//   tau = N tau_m = N K_t i,     |i| <= I_max (the drive's current limit).
// J_L load inertia, J_m rotor inertia, N gear ratio (motor turns per joint turn), b viscous and
// tau_c Coulomb friction at the joint, K_t motor torque constant.
//
// step() integrates one dt with semi-implicit Euler (v first, then q with the new v). Coulomb
// friction is a stick-slip model: a joint at rest stays at rest while |tau| <= tau_c, and a
// velocity that would cross zero within a step stops at zero when |tau| <= tau_c.
namespace sinew::control {

struct JointParams {
  double J_L = 0.5;    ///< load inertia [kg m^2]
  double J_m = 5e-5;   ///< rotor inertia [kg m^2]
  double N = 100.0;    ///< gear ratio
  double b = 0.1;      ///< viscous friction at the joint [Nm s/rad]
  double tau_c = 0.0;  ///< Coulomb friction at the joint [Nm]
  double K_t = 0.1;    ///< motor torque constant [Nm/A]
  double I_max = 10.0; ///< current limit [A]

  double J_total() const noexcept { return J_L + N * N * J_m; }
  /// Current that gives the joint torque tau: i = tau / (N K_t).
  double current_for(double tau) const noexcept { return tau / (N * K_t); }
  /// Joint torque of the current i: tau = N K_t i.
  double torque_for(double i) const noexcept { return N * K_t * i; }
  /// Throws ArgumentError unless J_L >= 0, J_m >= 0, J_total > 0, N > 0, b >= 0, tau_c >= 0,
  /// K_t > 0, I_max > 0 (all finite).
  void check() const;
};

class JointPlant {
 public:
  explicit JointPlant(const JointParams& p);
  /// Advances by dt with the joint torque tau (load side). noexcept, allocation-free.
  void step(double tau, double dt) noexcept;
  /// Advances with the motor current i (clamped to +-I_max, as the drive does).
  void step_current(double i, double dt) noexcept;
  void reset(double q = 0.0, double v = 0.0) noexcept { q_ = q, v_ = v, a_ = 0.0; }
  double q() const noexcept { return q_; }
  double v() const noexcept { return v_; }
  double a() const noexcept { return a_; }
  const JointParams& params() const noexcept { return p_; }

 private:
  JointParams p_;
  double J_ = 1.0, q_ = 0.0, v_ = 0.0, a_ = 0.0;
};

}  // namespace sinew::control
