// SPDX-License-Identifier: BSD-3-Clause
// The sample run of `sinew report-example` (tools/report_example.hpp): UR5, joint impedance
// (K per joint, critically damped at the start), simulated by sim::ArmSimulator (ABA,
// semi-implicit Euler at 1 kHz).
// The desired configuration steps at t_step; the tool reference is the tool frame at q_d.
#include "tools/report_example.hpp"

#include <filesystem>
#include <tuple>

#include "sinew/control/joint_space.hpp"
#include "sinew/error.hpp"
#include "sinew/kinematics/forward.hpp"
#include "sinew/model/urdf.hpp"
#include "sinew/report/replay.hpp"
#include "sinew/report/report.hpp"
#include "sinew/sim/arm_simulator.hpp"

namespace sinew::report {

ExampleResult write_example(const std::string& urdf_path, const std::string& out_dir, double duration) {
  if (!(duration > 0.6) || duration > 60.0) throw ArgumentError("report example: duration must be in (0.6, 60] s");
  const Model m = load_urdf(urdf_path);
  if (m.nv != 6) throw ArgumentError("report example: '" + urdf_path + "' is not a 6-joint arm (UR5)");
  const int tool = m.frame_id("tool0");
  const double dt = 1e-3, t_step = 0.5;
  VectorX q0(6), step(6), K(6);
  q0 << 0.0, -1.2, 1.4, -0.5, 1.2, 0.2;
  step << 0.4, -0.3, 0.35, 0.3, -0.4, 0.5;
  K << 400, 400, 200, 40, 40, 20;
  control::JointSpaceController ctrl(m, control::JointSpaceController::Law::Impedance, K,
                                     control::JointSpaceController::critical_damping(m, q0, K));
  Data data(m), data_ref(m);
  VectorX q = q0, v = VectorX::Zero(6), tau(6), q_d = q0;
  sim::ArmSimulator arm(m, dt);
  arm.reset(q, v);
  const VectorX zero = VectorX::Zero(6);

  Report rep("UR5 joint impedance: a step in the desired joint position");
  std::vector<std::string> qn, taun;
  for (int i = 1; i < m.njoints(); ++i) qn.push_back(m.joints[static_cast<std::size_t>(i)].name);
  for (const auto& n : qn) taun.push_back("tau " + n);
  Plot& qplot = rep.add_plot("Joint positions", "rad", qn);
  Plot& tplot = rep.add_plot("Joint torques", "Nm", taun);
  Plot& eplot = rep.add_plot("Tool position (tool0) against its reference", "m",
                             {"x", "y", "z", "x ref", "y ref", "z ref"});
  Replay rp("UR5 joint impedance: a step in the desired joint position");
  const int first = add_robot(rp, m);  // body first + i is joint i
  const int target = rp.add_body("tool reference");
  Shape marker = Shape::sphere(0.03, target, SE3(), "#59a14f");
  marker.opacity = 0.5;
  rp.add_shape(marker);
  rp.add_shape(Shape::box({0.12, 0.12, 0.01}, -1, SE3(Matrix3::Identity(), {0, 0, -0.012}), "#7f7f7f"));  // base plate
  // a tool on the flange: a capsule along tool0's z axis, fixed to the last joint's body
  const Frame& flange = m.frames[static_cast<std::size_t>(tool)];
  const SE3 X_tool = flange.placement * SE3(Matrix3::Identity(), {0, 0, 0.04});
  rp.add_shape(Shape::capsule(0.015, 0.05, first + flange.parent_joint, X_tool, "#e15759"));
  // a pad on the ground under the reference after the step (a plane), so every shape type is shown
  Data data_goal(m);
  forward_kinematics(m, data_goal, q0 + step);
  Vector3 pad = update_frame_placement(m, data_goal, tool).translation;
  pad.z() = 0.001;
  Shape pad_shape = Shape::plane(0.08, 0.08, -1, SE3(Matrix3::Identity(), pad), "#59a14f");
  pad_shape.opacity = 0.4;
  rp.add_shape(pad_shape);

  ExampleResult res;
  std::vector<SE3> poses(static_cast<std::size_t>(rp.nbodies()));
  const int steps = static_cast<int>(std::lround(duration / dt));
  for (int k = 0; k <= steps; ++k) {
    const double t = k * dt;
    if (t >= t_step) q_d = q0 + step;
    ctrl.tick(q, v, q_d, zero, zero, tau);
    forward_kinematics(m, data, q);
    forward_kinematics(m, data_ref, q_d);
    const SE3 X = update_frame_placement(m, data, tool), X_ref = update_frame_placement(m, data_ref, tool);
    qplot.add_sample(t, q);
    tplot.add_sample(t, tau);
    eplot.add_sample(t, {X.translation[0], X.translation[1], X.translation[2], X_ref.translation[0],
                         X_ref.translation[1], X_ref.translation[2]});
    std::copy(data.oMi.begin(), data.oMi.end(), poses.begin() + first);
    poses[static_cast<std::size_t>(target)] = X_ref;
    rp.add_frame(t, poses);
    res.peak_torque = std::max(res.peak_torque, tau.cwiseAbs().maxCoeff());
    res.final_joint_error = (q_d - q).cwiseAbs().maxCoeff();
    res.final_tool_error = (X.translation - X_ref.translation).norm();
    if (k == steps) break;
    if (!arm.step(tau)) throw Error("report example: the simulation diverged at t = " + std::to_string(t) + " s");
    q = arm.q();
    v = arm.v();
  }
  for (const auto& [name, t0, t1] : {std::tuple{"hold", 0.0, t_step}, std::tuple{"step response", t_step, duration}}) {
    rep.add_phase(name, t0, t1);
    rp.add_phase(name, t0, t1);
  }
  rep.add_summary("robot", m.name + " (" + std::filesystem::path(urdf_path).filename().string() + ")");
  rep.add_summary("controller", "joint impedance, K = [400 400 200 40 40 20] Nm/rad, critically damped");
  rep.add_summary("simulation", "ABA, semi-implicit Euler, 1 kHz, " + std::to_string(steps) + " steps");
  rep.add_summary("final joint error (max)", res.final_joint_error, "rad");
  rep.add_summary("final tool position error", res.final_tool_error, "m");
  rep.add_summary("peak joint torque", res.peak_torque, "Nm");

  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) throw Error("cannot create '" + out_dir + "': " + ec.message());
  res.report_path = (std::filesystem::path(out_dir) / "report.html").string();
  res.replay_path = (std::filesystem::path(out_dir) / "replay.html").string();
  rep.write(res.report_path);
  rp.write(res.replay_path);
  res.replay_frames = rp.nframes();
  return res;
}

}  // namespace sinew::report
