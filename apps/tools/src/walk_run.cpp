// SPDX-License-Identifier: BSD-3-Clause
// `sinew walk`: footsteps -> walking pattern -> DCM tracking -> whole-body control -> the
// simulator, at 1 kHz (tools/walk.hpp).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <array>
#include <limits>

#include "sinew/error.hpp"
#include "sinew/kinematics/center_of_mass.hpp"
#include "sinew/kinematics/forward.hpp"
#include "sinew/locomotion/zmp.hpp"
#include "sinew/wbc/controller.hpp"
#include "tools/biped_scene.hpp"
#include "tools/walk.hpp"

namespace sinew::tools {
namespace {

using Vector2 = Eigen::Vector2d;
using locomotion::Side;

void check_config(const WalkConfig& c) {
  auto finite_pos = [](double x, const char* name, bool zero_ok) {
    if (!std::isfinite(x) || x < 0 || (!zero_ok && x == 0))
      throw ArgumentError(std::string(name) + " must be a finite number " + (zero_ok ? ">= 0" : "> 0") + ", not " + std::to_string(x));
  };
  if (c.segments.empty()) throw ArgumentError("--speed / --steps: the walk needs at least one segment");
  for (const WalkSegment& s : c.segments) {
    if (!s.speed.allFinite()) throw ArgumentError("--speed: v_x, v_y, omega_z must be finite");
    if (s.steps < 1 || s.steps > 1000) throw ArgumentError("--steps must be in [1, 1000], not " + std::to_string(s.steps));
  }
  finite_pos(c.step_height, "--step-height", true);
  if (c.step_height > 0.3) throw ArgumentError("--step-height must be at most 0.3 m, not " + std::to_string(c.step_height));
  finite_pos(c.touch_velocity, "touch-down velocity", true);
  finite_pos(c.push_force, "--push-force", true);
  finite_pos(c.push_duration, "--push-duration", true);
  if (c.push_force > 0 && c.push_direction.head<2>().norm() < 1e-9) throw ArgumentError("--push-direction must be a non-zero x,y direction");
  if (!std::isfinite(c.push_time)) throw ArgumentError("--push-time must be finite");
  finite_pos(c.settle, "settle time", true);
  finite_pos(c.mu, "mu", false);
  if (!(c.dt > 0) || c.dt > 0.01) throw ArgumentError("dt must be in (0, 0.01] s, not " + std::to_string(c.dt));
  if (c.width >= 0 && !(c.width > 0.05 && c.width < 1.0)) throw ArgumentError("--width must be in (0.05, 1) m, not " + std::to_string(c.width));
}

}  // namespace

WalkResult run_walk(const WalkConfig& c, const std::function<void(double)>& progress) {
  check_config(c);
  BipedSceneConfig bc;
  bc.robot = c.robot, bc.srdf = c.srdf, bc.posture = c.posture, bc.left_foot = c.left_foot, bc.right_foot = c.right_foot;
  bc.sole_half_x = c.sole_half_x, bc.sole_half_y = c.sole_half_y, bc.dt = c.dt, bc.crouch = c.crouch, bc.cop_margin = c.cop_margin;
  BipedScene biped = build_biped_scene(bc);
  const VectorX q0 = biped.scene.q0;
  WalkResult r;
  r.geoms = biped.scene.geoms;
  sim::Simulator sim(biped.scene);
  const Model& model = sim.model();
  const double mass = model.total_mass(), weight = mass * 9.81;
  BipedActuation actuation(sim);
  Data d(model);
  forward_kinematics(model, d, q0);
  SE3 sole0[2];
  for (int i = 0; i < 2; ++i) sole0[i] = update_frame_placement(model, d, biped.feet[i].frame);
  const Vector3 com0 = center_of_mass(model, d, q0);
  const double ground = biped.ground_z;
  const double z_com = com0.z() - ground;
  const double omega = locomotion::lip_omega(z_com, -model.gravity.linear.z());
  // ---- the plan: footsteps of every segment, chained ----
  locomotion::FootstepPlannerOptions fo;
  fo.step_period = c.timing.period();
  fo.limits = c.limits;
  const Vector3 start[2] = {locomotion::planar_pose(sole0[0]), locomotion::planar_pose(sole0[1])};
  fo.width = c.width > 0 ? c.width : (start[0] - start[1]).head<2>().norm();
  std::vector<locomotion::Footstep> steps;
  Vector3 at[2] = {start[0], start[1]};
  for (const WalkSegment& s : c.segments) {
    std::vector<locomotion::Footstep> seg = locomotion::plan_footsteps(at[0], at[1], s.speed, s.steps, fo);
    for (const locomotion::Footstep& f : seg) at[static_cast<int>(f.side)] = f.pose, steps.push_back(f);
  }
  locomotion::SwingOptions so;
  so.height = c.step_height, so.touch_velocity = c.touch_velocity;
  locomotion::WalkingPattern pattern(locomotion::sole_placement(start[0], ground), locomotion::sole_placement(start[1], ground), com0.head<2>(), steps,
                                     c.timing, omega, so, c.limits);
  locomotion::DcmTracker tracker(omega, c.dcm);
  // ---- controller ----
  wbc::Options wo;
  wo.dt = c.dt;
  Model cmodel = model;
  wbc::Controller ctrl(cmodel, wo);
  int contact[2], swing_task[2];
  for (int i = 0; i < 2; ++i) {
    wbc::Contact ct = wbc::surface_contact(model, biped.foot_names[i], biped.feet[i].half.x() - c.cop_margin,
                                           biped.feet[i].half.y() - c.cop_margin, c.mu, c.f_min);
    ct.kp = 100.0, ct.kd = 20.0;
    contact[i] = ctrl.add_contact(ct);
  }
  wbc::Task com = wbc::com_task(0.0, 0.0, c.com_weight);
  com.kp << 0, 0, c.com_height_kp, 0, 0, 0;
  com.kd << 0, 0, 2 * std::sqrt(c.com_height_kp), 0, 0, 0;
  const int com_task = ctrl.add_task(com);
  for (int i = 0; i < 2; ++i)
    swing_task[i] = ctrl.add_task(wbc::frame_task(model, biped.foot_names[i], c.swing_kp, 2 * std::sqrt(c.swing_kp), 0.0));
  // the base: the first body frame on the free flyer
  int base_frame = -1;
  for (int f = 0; f < model.nframes() && base_frame < 0; ++f)
    if (model.frames[static_cast<std::size_t>(f)].parent_joint == 1 && model.frames[static_cast<std::size_t>(f)].type == FrameType::Body)
      base_frame = f;
  if (base_frame < 0) throw ArgumentError(c.robot + ": no body frame on the free-flyer joint for the base orientation task");
  wbc::Task base = wbc::frame_task(model, model.frames[static_cast<std::size_t>(base_frame)].name, c.base_kp, 2 * std::sqrt(c.base_kp),
                                   c.base_weight);
  base.mask << 0, 0, 0, 1, 1, 1;
  const int base_task = ctrl.add_task(base);
  wbc::Task posture = wbc::posture_task(model, c.posture_kp, 2 * std::sqrt(c.posture_kp), c.posture_weight);
  posture.q_ref = q0;
  ctrl.add_task(posture);
  for (int i = 0; i < 2; ++i) ctrl.activate_contact(contact[i], q0);
  ctrl.task(com_task).com_ref = com0;
  const Matrix3 base_rot0 = update_frame_placement(model, d, base_frame).rotation;
  const double base_yaw0 = std::atan2(base_rot0(1, 0), base_rot0(0, 0));
  const Matrix3 base_tilt0 = Eigen::AngleAxisd(-base_yaw0, Vector3::UnitZ()).toRotationMatrix() * base_rot0;

  // ---- the loop ----
  const double t_end = pattern.end_time() + c.settle;
  const long n = static_cast<long>(std::ceil(t_end / c.dt));
  const double push_t0 = c.push_time >= 0 ? c.push_time : pattern.lift_time(std::min(4, pattern.steps() - 1)) + 0.5 * c.timing.single_support;
  const Vector3 push_dir = c.push_force > 0 ? Vector3(c.push_direction.x(), c.push_direction.y(), 0.0).normalized() : Vector3::Zero();
  std::vector<double> ticks_us;
  ticks_us.reserve(static_cast<std::size_t>(n));
  locomotion::SupportPolygon limits, measured;
  Vector2 p_cmd = com0.head<2>();
  double max_slip = 0, zmp_margin_min = std::numeric_limits<double>::infinity();
  bool swinging[2] = {false, false};   // the runner's view of each sole: lifted and not landed yet
  int last_swing[2] = {-1, -1};        // the step each sole swung last
  int last_progress = -1;
  const double base_z0 = q0[2];
  std::vector<int> adjusted(static_cast<std::size_t>(pattern.steps()), 0), retimed(adjusted);
  std::array<std::array<double, 3>, 5> wrench_window{};
  long last_touch[2] = {-100, -100};
  std::vector<Vector3> pts, fs;  // the simulator's contact points and forces (measures)
  for (long k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * c.dt;
    const auto t0 = std::chrono::steady_clock::now();
    const locomotion::WalkSample ws = pattern.sample(t);
    // ---- contact schedule: each sole is in support or in swing ----
    for (int i = 0; i < 2; ++i) {
      const int ct = contact[i];
      if (!swinging[i]) {
        if (ws.unloading[i] && ctrl.contact_active(ct) && !ctrl.contact_releasing(ct))
          ctrl.release_contact(ct, std::max(0.0, ws.phase_end - t));
        if (ws.swinging && static_cast<int>(ws.swing_side) == i && ws.step != last_swing[i]) {  // lift-off
          if (ctrl.contact_active(ct) && !ctrl.contact_releasing(ct)) ctrl.release_contact(ct, 0.0);
          swinging[i] = true, last_swing[i] = ws.step;
        }
      } else {
        // touch-down: the sole carries touch_force (early from 70 % of the swing on), or late_contact
        // after the planned time whatever it carries
        const double touch = pattern.touch_time(last_swing[i]);
        const double fz = body_normal_force(sim, biped.feet[i].body);
        const bool may = t >= touch - 0.3 * c.timing.single_support, late = t >= touch + c.late_contact;
        if ((may && fz >= c.touch_force * weight) || late) {
          if (ctrl.contact_active(ct)) ctrl.release_contact(ct, 0.0);  // never: the release ended at lift-off
          ctrl.activate_contact(ct, sim.q(), c.timing.double_support);
          swinging[i] = false;
          ++r.steps_taken;
          if (t < touch) ++r.early_contacts;
          else if (fz < c.touch_force * weight) ++r.late_contacts;
        }
      }
    }
    // ---- DCM ----
    center_of_mass(model, d, sim.q(), sim.v());
    const Vector3 c_now = d.com[0], v_now = d.vcom;
    const Vector2 xi = c_now.head<2>() + v_now.head<2>() / omega;
    // ZMP limits: the soles in contact, a releasing one too (it carries load until it lifts)
    limits.clear();
    for (int i = 0; i < 2; ++i)
      if (ctrl.contact_active(contact[i]))
        limits.add_sole(ctrl.contact_reference(contact[i]), biped.feet[i].half.x() - c.cop_margin, biped.feet[i].half.y() - c.cop_margin);
    limits.hull();
    if (c.step_adjustment) {
      const locomotion::StepAdjustment sa = locomotion::adjust_footstep(pattern, t, xi, limits, c.adjustment);
      if ((sa.moved || sa.retimed) && sa.step >= 0) adjusted[static_cast<std::size_t>(sa.step)] = 1;
      if (sa.retimed && sa.step >= 0) retimed[static_cast<std::size_t>(sa.step)] = 1;
    }
    const locomotion::WalkSample wr = pattern.sample(t);  // after any adjustment
    p_cmd = tracker.compute(xi, wr.ref.dcm, wr.ref.zmp, limits, c.dt);
    // ---- tasks ----
    wbc::Task& ct = ctrl.task(com_task);
    ct.com_ref = Vector3(c_now.x(), c_now.y(), com0.z());
    ct.velocity_ref.setZero();
    ct.acceleration_ref.head<3>() = Vector3(omega * omega * (c_now.x() - p_cmd.x()), omega * omega * (c_now.y() - p_cmd.y()), 0.0);
    for (int i = 0; i < 2; ++i) {
      wbc::Task& st = ctrl.task(swing_task[i]);
      // on from the release, and strong: the sole is never unconstrained
      st.weight = !ctrl.contact_active(contact[i]) || ctrl.contact_releasing(contact[i]) ? c.swing_weight : 0.0;
      if (swinging[i]) {
        const locomotion::WalkSample& sw = wr.swinging && static_cast<int>(wr.swing_side) == i ? wr : pattern.sample(pattern.touch_time(last_swing[i]) - 1e-9);
        st.pose_ref = sw.swing_pose;
        st.velocity_ref = sw.swing_velocity, st.acceleration_ref = sw.swing_acceleration;
        const double touch = pattern.touch_time(last_swing[i]);
        if (t >= touch) {  // late: keep descending
          st.pose_ref.translation.z() -= c.touch_velocity * (t - touch);
          st.velocity_ref.setZero();
          st.velocity_ref[2] = -c.touch_velocity;
          st.acceleration_ref.setZero();
        }
      } else if (ctrl.contact_active(contact[i])) {
        st.pose_ref = ctrl.contact_reference(contact[i]);
        st.velocity_ref.setZero(), st.acceleration_ref.setZero();
      }
    }
    {
      const double yaw = std::atan2(std::sin(locomotion::planar_pose(wr.foot[0]).z()) + std::sin(locomotion::planar_pose(wr.foot[1]).z()),
                                    std::cos(locomotion::planar_pose(wr.foot[0]).z()) + std::cos(locomotion::planar_pose(wr.foot[1]).z()));
      ctrl.task(base_task).pose_ref.rotation = Eigen::AngleAxisd(yaw, Vector3::UnitZ()).toRotationMatrix() * base_tilt0;
    }
    actuation.before_tick(sim, cmodel);
    const wbc::Status st = ctrl.compute(sim.q(), sim.v());
    const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
    ticks_us.push_back(us);
    if (ctrl.diagnostics().qp_status != qp::SolveStatus::Solved) ++r.qp_failures;
    (void)st;
    actuation.apply(sim, ctrl.tau());
    if (c.push_force > 0 && t >= push_t0 && t < push_t0 + c.push_duration) push_base(sim, c.push_force * push_dir);
    const sim::StepStatus ss = sim.step();
    ++r.ticks;
    // ---- measures ----
    forward_kinematics(model, d, sim.q());
    measured.clear();
    pts.clear(), fs.clear();
    for (int j = 0; j < sim.ncontacts(); ++j) {
      const contact::ContactPoint& cp = sim.contacts()[static_cast<std::size_t>(j)];
      Vector3 f = sim.contact_force(j);
      if (cp.body_a != 0 && cp.body_b == 0) f = -f;
      pts.push_back(cp.position), fs.push_back(f);
    }
    for (int i = 0; i < 2; ++i) {
      const SE3 M = update_frame_placement(model, d, biped.feet[i].frame);
      if (ctrl.contact_active(contact[i]) && !ctrl.contact_releasing(contact[i]))
        max_slip = std::max(max_slip, (M.translation - ctrl.contact_reference(contact[i]).translation).head<2>().norm());
      // the soles that touched within the ZMP's averaging window (below)
      if (body_normal_force(sim, biped.feet[i].body) > 1.0) last_touch[i] = k;
      if (k - last_touch[i] < 5) measured.add_sole(M, biped.feet[i].half.x(), biped.feet[i].half.y());
    }
    measured.hull();
    WalkSample smp;
    smp.t = t + c.dt, smp.com = d.com[0], smp.dcm = xi, smp.dcm_ref = wr.ref.dcm, smp.zmp_ref = wr.ref.zmp, smp.zmp_cmd = p_cmd;
    smp.tick_us = us;
    for (int i = 0; i < 2; ++i) smp.contact[i] = ctrl.contact_active(contact[i]);
    // The measured ZMP as a sole force sensor gives it: the contact wrench averaged over the last
    // 5 ms (one step of the simulator's contact solver can redistribute the load between points
    // while the total holds).
    {
      std::array<double, 3> w = {0, 0, 0};  // sum f_z, sum x f_z - (z - z0) f_x, sum y f_z - (z - z0) f_y
      for (std::size_t j = 0; j < pts.size(); ++j) {
        w[0] += fs[j].z();
        w[1] += pts[j].x() * fs[j].z() - (pts[j].z() - ground) * fs[j].x();
        w[2] += pts[j].y() * fs[j].z() - (pts[j].z() - ground) * fs[j].y();
      }
      wrench_window[static_cast<std::size_t>(k % 5)] = w;
      std::array<double, 3> avg = {0, 0, 0};
      for (const auto& x : wrench_window)
        for (int j = 0; j < 3; ++j) avg[static_cast<std::size_t>(j)] += x[static_cast<std::size_t>(j)] / 5.0;
      if (k >= 4 && avg[0] > 0.2 * weight && measured.size() > 0) {
        smp.zmp = Vector2(avg[1] / avg[0], avg[2] / avg[0]), smp.zmp_valid = true;
        smp.zmp_margin = measured.margin(smp.zmp);
        zmp_margin_min = std::min(zmp_margin_min, smp.zmp_margin);
      }
    }
    if (t > c.timing.hold) r.max_dcm_error = std::max(r.max_dcm_error, (xi - wr.ref.dcm).norm());
    if (c.record && k % 10 == 9) {
      r.samples.push_back(smp);
      r.q.push_back(sim.q());
    }
    const Quaternion qb(sim.q()[6], sim.q()[3], sim.q()[4], sim.q()[5]);
    const double tilt = std::acos(std::clamp((qb.toRotationMatrix() * base_tilt0.transpose()).col(2).z(), -1.0, 1.0));
    if (ss != sim::StepStatus::Running || sim.q()[2] < ground + 0.6 * (base_z0 - ground) || tilt > 0.7) {
      r.fell = true;
      r.message = ss != sim::StepStatus::Running ? "the simulation stopped: " + sim.status_message()
                                                  : "fell at t = " + std::to_string(t) + " s (the base " +
                                                        (tilt > 0.7 ? "tilted " + std::to_string(tilt) + " rad)" : "dropped below 60 % of its height)");
      break;
    }
    const int pr = static_cast<int>(100 * (k + 1) / n);
    if (progress && pr != last_progress) progress(pr / 100.0), last_progress = pr;
  }
  // ---- results ----
  r.steps_planned = pattern.steps();
  for (int a : adjusted) r.steps_adjusted += a;
  for (int a : retimed) r.steps_retimed += a;
  for (int i = 0; i < pattern.steps(); ++i) r.footsteps.push_back(pattern.step(i));
  r.start_feet[0] = start[0], r.start_feet[1] = start[1];
  forward_kinematics(model, d, sim.q());
  Vector3 end[2];
  for (int i = 0; i < 2; ++i) end[i] = locomotion::planar_pose(update_frame_placement(model, d, biped.feet[i].frame));
  auto middle = [](const Vector3& a, const Vector3& b) {
    return Vector3(0.5 * (a.x() + b.x()), 0.5 * (a.y() + b.y()),
                   std::atan2(std::sin(a.z()) + std::sin(b.z()), std::cos(a.z()) + std::cos(b.z())));
  };
  const Vector3 m0 = middle(start[0], start[1]), m1 = middle(end[0], end[1]);
  Vector3 planned_end[2] = {start[0], start[1]};  // the plan of the command, before any step adjustment
  for (const locomotion::Footstep& f : steps) planned_end[static_cast<int>(f.side)] = f.pose;
  const Vector3 mp = middle(planned_end[0], planned_end[1]);
  r.distance = Vector3(m1.x() - m0.x(), m1.y() - m0.y(), locomotion::wrap_angle(m1.z() - m0.z()));
  r.commanded = Vector3(mp.x() - m0.x(), mp.y() - m0.y(), locomotion::wrap_angle(mp.z() - m0.z()));
  // the yaw turned can exceed pi over a long turn: accumulate it from the plan instead
  double yaw_plan = 0;
  {
    Vector3 prev[2] = {start[0], start[1]};
    for (const locomotion::Footstep& f : steps) {
      const int s = static_cast<int>(f.side);
      yaw_plan += 0.5 * locomotion::wrap_angle(f.pose.z() - prev[s].z());
      prev[s] = f.pose;
    }
  }
  r.commanded.z() = yaw_plan;
  r.distance.z() = yaw_plan + locomotion::wrap_angle(r.distance.z() - locomotion::wrap_angle(yaw_plan));
  const double walking = pattern.touch_time(pattern.steps() - 1) - pattern.lift_time(0);  // first lift-off to last touch-down
  r.duration = static_cast<double>(r.ticks) * c.dt;
  r.mean_speed = r.distance.head<2>().norm() / walking;
  r.max_foot_slip = max_slip;
  r.zmp_margin_min = std::isfinite(zmp_margin_min) ? zmp_margin_min : 0.0;
  r.tick_us_p50 = percentile(ticks_us, 0.5), r.tick_us_p99 = percentile(ticks_us, 0.99);
  r.tick_us_max = ticks_us.empty() ? 0.0 : *std::max_element(ticks_us.begin(), ticks_us.end());
  r.torque_ratio_max = actuation.torque_ratio_max;
  r.model = model;
  r.ground_z = ground;
  for (int i = 0; i < 2; ++i) r.sole_frames[i] = biped.feet[i].frame, r.sole_half[i] = biped.feet[i].half;
  if (!r.fell) {
    std::string why;
    auto need = [&](bool ok, const std::string& what) {
      if (!ok && why.empty()) why = what;
    };
    const double pos_err = (r.distance.head<2>() - r.commanded.head<2>()).norm();
    need(r.qp_failures == 0, std::to_string(r.qp_failures) + " ticks without an optimal QP");
    need(r.steps_taken == r.steps_planned, std::to_string(r.steps_taken) + " of " + std::to_string(r.steps_planned) + " steps landed");
    need(r.zmp_margin_min > 0.0, "the measured ZMP reached the edge of the soles (a foot tipped)");
    need(r.max_foot_slip < 5e-3, "a sole slipped " + std::to_string(1e3 * r.max_foot_slip) + " mm in stance (limit 5)");
    if (c.push_force == 0.0) {  // a push moves the walk to where it was pushed to: not a miss
      need(pos_err <= 0.1 * std::max(r.commanded.head<2>().norm(), 0.1),
           "ended " + std::to_string(pos_err) + " m from the commanded displacement (limit 10 %)");
      need(std::abs(r.distance.z() - r.commanded.z()) <= 0.1 * std::max(std::abs(r.commanded.z()), 0.5),
           "turned " + std::to_string(r.distance.z()) + " rad of " + std::to_string(r.commanded.z()) + " (limit 10 %)");
    }
    r.success = why.empty();
    r.message = r.success ? "walked " + std::to_string(r.steps_taken) + " steps" : why;
  }
  return r;
}

}  // namespace sinew::tools
