// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The sample run behind `sinew report-example`: a UR5 under joint impedance control
// (control::JointSpaceController, Law::Impedance) simulated with ABA and semi-implicit Euler at
// 1 kHz, a step in the desired joint position at t = 0.5 s, 2 s in all; it writes report.html
// (joint positions, torques, tool position against its reference, two phase bands) and
// replay.html. A fixture for the browser test and a showcase of the report API.
#include <string>

namespace sinew::report {

struct ExampleResult {
  std::string report_path, replay_path;
  double final_joint_error = 0.0;  ///< max |q_d - q| at the end [rad]
  double final_tool_error = 0.0;   ///< |p_tool - p_ref| at the end [m]
  double peak_torque = 0.0;        ///< max |tau_i| over the run [Nm]
  int replay_frames = 0;
};

/// Runs the example on the UR5 description at urdf_path and writes both pages into out_dir
/// (created if missing). Throws sinew::Error when a file cannot be read or written.
ExampleResult write_example(const std::string& urdf_path, const std::string& out_dir, double duration = 2.0);

}  // namespace sinew::report
