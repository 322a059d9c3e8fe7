// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The worked single-joint example: a PD placed by pole placement on the geared
// joint J_total s^2 + b s (joint_plant.hpp, tuning.hpp), commanding the motor current through
// the drive's current limit, for a 1 rad move given as an unshaped step or as a trapezoidal or
// S-curve reference (trajectory.hpp) with velocity and acceleration feed-forward
//   tau = Kp (q_r - q) + Kd (v_r - v) + J_total a_r + b v_r,     i = tau / (N K_t).
// With the defaults J_total = 0.5 + 100^2 5e-5 = 1.0, Kp = 900, Kd = 53.9; the step asks for
// tau = Kp 1 rad = 900 Nm, 9 Nm at the motor, 90 A, nine times I_max = 10 A.
// The drive applies the commanded current at once, clamped to +-I_max; the PD runs at Ts and
// the plant is integrated at dt.
#include <string>
#include <vector>

#include "sinew/control/joint_plant.hpp"

namespace sinew::control {

enum class TrajectoryProfile { Step, Trapezoid, SCurve };
const char* to_string(TrajectoryProfile s) noexcept;
/// "step", "trapezoid", "scurve"; throws ArgumentError otherwise.
TrajectoryProfile profile_from_string(const std::string& s);

struct JointExampleConfig {
  JointParams joint;
  double wn = 30.0, zeta = 0.9;     ///< closed-loop target
  double target = 1.0;              ///< move [rad] from 0
  TrajectoryProfile profile = TrajectoryProfile::SCurve;
  double v_max = 3.0, a_max = 50.0, j_max = 2000.0;  ///< reference limits (shaped runs)
  bool feedforward = true;          ///< velocity and acceleration feed-forward
  double Ts = 2e-3;                 ///< position loop period [s] (500 Hz)
  double dt = 5e-5;                 ///< simulation step [s] (20 kHz)
  double duration = 1.0;            ///< simulated time [s]
  void check() const;               ///< throws ArgumentError on bad values
};

struct JointMetrics {
  double peak_current = 0.0;     ///< max |i| applied [A]
  double peak_command = 0.0;     ///< max |i| the PD asked for before the limit [A]
  double rise_time = 0.0;        ///< 10 % -> 90 % of the target [s] (NaN if not reached)
  double overshoot = 0.0;        ///< (max q - target) / target, >= 0
  double settling_time = 0.0;    ///< last time outside +-2 % of the target [s]
  double time_saturated = 0.0;   ///< time the command was at the current limit [s]
  double final_error = 0.0;      ///< target - q at the end [rad]
};

struct JointRun {
  JointMetrics metrics;
  /// One row per position-loop tick.
  std::vector<double> t, q_ref, q, v, i_cmd, i;
};

struct JointSummary {
  double J_total = 0.0, Kp = 0.0, Kd = 0.0;
  double step_torque = 0.0, step_motor_torque = 0.0, step_current = 0.0;  ///< of the unshaped move
};
JointSummary joint_summary(const JointExampleConfig& c);

/// Simulates the move; record = false skips the time series.
JointRun run_joint(const JointExampleConfig& c, bool record = true);

}  // namespace sinew::control
