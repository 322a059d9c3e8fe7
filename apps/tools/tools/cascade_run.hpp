// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A run of the servo cascade (control/cascade.hpp) on the PMSM and geared-joint models along a
// reference profile, at the current-loop rate: the worked example of `sinew joint --cascade`.
#include <vector>

#include "sinew/control/cascade.hpp"

namespace sinew::control {

struct CascadeMetrics {
  double peak_current = 0.0;      ///< max |i_q| of the motor [A]
  double max_tracking_error = 0.0;  ///< max |q_r - q| [rad]
  double final_error = 0.0;       ///< q_goal - q at the end [rad]
  double max_abs_id = 0.0;        ///< max |i_d| [A]
  double time_current_limited = 0.0, time_voltage_limited = 0.0;  ///< [s]
};
struct CascadeRun {
  CascadeMetrics metrics;
  std::vector<double> t, q_ref, q, v, iq_ref, iq, id;  ///< at the position-loop rate
};
/// Simulates the cascade on Pmsm + JointPlant along `ref` for `duration` seconds.
CascadeRun run_cascade(const CascadeConfig& c, const Profile& ref, double duration, bool record = true);

}  // namespace sinew::control
