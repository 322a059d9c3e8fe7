// SPDX-License-Identifier: BSD-3-Clause
// The peg-in-hole run: the task and the controller closed around the simulator at 1 / dt
// (include/tools/peg_in_hole.hpp). The controller and the simulator never see each other:
// this loop reads (q, v) and the contact forces on the peg (a wrist force sensor) from the
// simulator, and writes the joint torques back.
#include <algorithm>
#include <chrono>
#include <cstdio>

#include "sinew/control/task_impedance.hpp"
#include "tools/peg_in_hole.hpp"
#include "sinew/kinematics/forward.hpp"
#include "sinew/sim/simulator.hpp"

namespace sinew::demo {

namespace {
constexpr int kPegGeom = 1;  // make_scene: ground, peg, block walls

// world force of all contacts on the peg (the simulator reports the force on geom b)
Vector3 peg_force(const sim::Simulator& sim) {
  Vector3 f = Vector3::Zero();
  for (int k = 0; k < sim.ncontacts(); ++k) {
    const contact::ContactPoint& c = sim.contacts()[k];
    if (c.geom_b == kPegGeom) f += sim.contact_force(k);
    else if (c.geom_a == kPegGeom) f -= sim.contact_force(k);
  }
  return f;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(p * static_cast<double>(v.size() - 1))];
}
}  // namespace

PegInHoleResult run_peg_in_hole(const PegInHoleConfig& config, const std::function<void(double)>& progress) {
  PegInHoleResult r;
  sim::Simulator sim(make_scene(config, &r.true_hole));
  const Model& m = sim.model();
  const int tip = m.frame_id("peg_tip");
  Data d(m);
  forward_kinematics(m, d, sim.q());
  const SE3 start = update_frame_placement(m, d, tip);
  PegInHoleTask task(config, start);
  control::TaskImpedanceController ctl(m, tip, control::TaskImpedanceController::Form::OperationalSpace, task.gains(), 1e-3);
  const VectorX q_posture = sim.q();
  VectorX tau(m.nv), tau0(m.nv);
  const int steps = static_cast<int>(std::lround(config.duration / config.dt));
  const int every = std::max(1, config.record_every);
  const int rows = steps / every + 1;
  r.q.resize(rows, m.nv), r.tau.resize(rows, m.nv), r.tip.resize(rows, 3), r.tip_ref.resize(rows, 3);
  r.force.resize(rows, 3), r.stiffness.resize(rows, 2);
  std::vector<double> tick_us;
  tick_us.reserve(static_cast<std::size_t>(steps));
  PegInHoleTask::Phase last = task.phase();
  r.phases.push_back({PegInHoleTask::phase_name(last), 0.0, 0.0});
  Vector3 tip_prev = start.translation;
  int row = 0;
  const auto wall0 = std::chrono::steady_clock::now();
  for (int k = 0; k <= steps; ++k) {
    const double t = sim.time();
    forward_kinematics(m, d, sim.q());
    const SE3& T = update_frame_placement(m, d, tip);
    const double speed = k == 0 ? 0.0 : (T.translation - tip_prev).norm() / config.dt;
    tip_prev = T.translation;
    const Vector3 F = peg_force(sim);
    r.peak_force = std::max(r.peak_force, F.norm());
    // the controller tick: task, gains, torques (timed)
    const auto c0 = std::chrono::steady_clock::now();
    const control::TaskReference& ref = task.tick(t, T, speed, F);
    ctl.set_gains(task.gains());
    tau0 = 5.0 * (q_posture - sim.q()) - 1.0 * sim.v();  // posture, through the null space
    const bool ok = ctl.tick(sim.q(), sim.v(), ref, Vector6::Zero(), tau0, tau);
    tick_us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - c0).count());
    if (task.phase() != last) {
      r.phases.back().t_end = t;
      last = task.phase();
      if (last != PegInHoleTask::Phase::Done && last != PegInHoleTask::Phase::Failed)
        r.phases.push_back({PegInHoleTask::phase_name(last), t, t});
    }
    if (k % every == 0 && row < rows) {
      r.t.push_back(t);
      r.q.row(row) = sim.q().transpose();
      r.tau.row(row) = tau.transpose();
      r.tip.row(row) = T.translation.transpose();
      r.tip_ref.row(row) = ref.pose.translation.transpose();
      r.force.row(row) = F.transpose();
      r.stiffness.row(row) << task.gains().K[0], task.gains().K[2];
      r.phase.push_back(static_cast<int>(r.phases.size()) - 1);
      ++row;
    }
    r.final_force = F.norm();
    r.insertion_depth = std::max(0.0, task.depth(T));
    if (!ok) {
      r.message = "the controller reported a singular task inertia";
      break;
    }
    if (task.phase() == PegInHoleTask::Phase::Done || task.phase() == PegInHoleTask::Phase::Failed) {
      r.message = task.message();
      break;
    }
    if (k == steps) {
      r.message = std::string("out of time in phase '") + PegInHoleTask::phase_name(task.phase()) + "'";
      break;
    }
    sim.joint_torque() = tau;
    if (sim.step() != sim::StepStatus::Running) {
      r.message = "the simulation stopped: " + sim.status_message();
      break;
    }
    if (progress && k % 200 == 0) progress(static_cast<double>(k) / steps);
  }
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  r.sim_time = sim.time();
  r.real_time_factor = r.wall_s > 0 ? r.sim_time / r.wall_s : 0.0;
  r.sim_status = sim.status_message();
  r.phases.back().t_end = sim.time();
  r.q.conservativeResize(row, Eigen::NoChange), r.tau.conservativeResize(row, Eigen::NoChange);
  r.tip.conservativeResize(row, Eigen::NoChange), r.tip_ref.conservativeResize(row, Eigen::NoChange);
  r.force.conservativeResize(row, Eigen::NoChange), r.stiffness.conservativeResize(row, Eigen::NoChange);
  r.tick_us_p50 = percentile(tick_us, 0.5);
  r.tick_us_p99 = percentile(tick_us, 0.99);
  r.success = task.phase() == PegInHoleTask::Phase::Done && r.insertion_depth >= config.required_depth;
  if (r.success) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "inserted %.1f mm (required %.1f mm)", 1e3 * r.insertion_depth, 1e3 * config.required_depth);
    r.message = buf;
  }
  if (progress) progress(1.0);
  return r;
}

}  // namespace sinew::demo
