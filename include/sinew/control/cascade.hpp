// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The servo-drive cascade on one geared joint (Ellis 2012, "Control System Design Guide",
// chapters 17-18; Krishnan 2001, section 9.7), each loop at its own rate:
//   position P  (100-500 Hz):  v* = Kp_p (q_r - q) + v_r                       (velocity FF)
//   velocity PI (1-5 kHz):     tau* = PI_v(v* - v) + J_total a_r + b v_r       (acceleration FF)
//                              i_q* = tau* / (N K_t), |i_q*| <= I_max
//   current PI  (10-40 kHz):   v_d = PI_d(0 - i_d) - w_e L_q i_q,  v_q = PI_q(i_q* - i_q) + w_e (L_d i_d + lambda_m)
//                              (decoupling feed-forward), inverse Park, SVPWM on V_dc.
// Gains from the bandwidths: current Kp = L w_c, Ki = R w_c (the PI zero cancels the R/L pole:
// closed loop w_c / (s + w_c)); velocity Kp = J_total w_v, Ki = Kp w_v / 5; position Kp = w_p.
// Separation check: each inner loop's bandwidth should be 5 to 10 times its outer loop's.
// The measurements are those of a drive: phase currents through an ADC (lsb), the motor angle
// through an encoder (cpr counts per motor turn), velocity by differencing the encoder at the
// velocity-loop rate.
#include "sinew/control/joint_plant.hpp"
#include "sinew/control/pid.hpp"
#include "sinew/control/pmsm.hpp"
#include "sinew/control/trajectory.hpp"

namespace sinew::control {

struct CascadeConfig {
  JointParams joint;
  PmsmParams motor;
  double v_dc = 60.0;                  ///< bus voltage [V]
  double current_rate = 20000.0, velocity_rate = 2000.0, position_rate = 200.0;  ///< [Hz]
  double current_bw = 2000.0, velocity_bw = 200.0, position_bw = 30.0;        ///< [rad/s]
  bool feedforward = true;
  int encoder_cpr = 4096;
  double current_lsb = 0.01;           ///< [A]
  /// Throws ArgumentError: bad values, motor K_t != joint K_t (1e-9), rates not integer
  /// multiples of each other, or a loop bandwidth under 5 times the next outer one.
  void check() const;
};

struct LoopSeparation {
  double current_to_velocity = 0.0, velocity_to_position = 0.0;  ///< bandwidth ratios
  bool separated = false;  ///< both >= 5
  bool in_band = false;    ///< both within [5, 10]
};
LoopSeparation loop_separation(double current_bw, double velocity_bw, double position_bw) noexcept;

class Cascade {
 public:
  explicit Cascade(const CascadeConfig& c);
  /// One current-loop tick from the measured phase currents and encoder angle (motor side);
  /// the velocity and position loops run on their own ticks. Returns the SVPWM output.
  Svpwm tick(const TrajectoryPoint& ref, const Abc& i_measured, double theta_m_measured) noexcept;
  void reset(double q0 = 0.0) noexcept;
  bool current_limited() const noexcept { return vel_.saturated(); }  ///< i_q* at I_max
  bool voltage_limited() const noexcept { return last_.limited; }
  double iq_ref() const noexcept { return iq_ref_; }
  double velocity_estimate() const noexcept { return v_est_; }
  const CascadeConfig& config() const noexcept { return c_; }

 private:
  CascadeConfig c_;
  Pid id_, iq_, vel_;
  double Kp_pos_ = 0.0;
  int vel_div_ = 1, pos_div_ = 1;
  long k_ = 0;
  double q_prev_ = 0.0, v_est_ = 0.0, v_ref_ = 0.0, iq_ref_ = 0.0;
  Svpwm last_;
};

}  // namespace sinew::control
