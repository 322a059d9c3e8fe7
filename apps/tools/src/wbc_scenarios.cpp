// SPDX-License-Identifier: BSD-3-Clause
// The `sinew wbc` scenarios (tools/wbc_scenarios.hpp): scene, references, the 1 kHz loop and the
// verdicts.
#include "tools/wbc_scenarios.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "sinew/control/trajectory.hpp"
#include "sinew/error.hpp"
#include "sinew/kinematics/center_of_mass.hpp"
#include "sinew/kinematics/forward.hpp"
#include "sinew/kinematics/jacobian.hpp"
#include "sinew/spatial/se3_lie.hpp"
#include "sinew/model/configuration.hpp"
#include "sinew/model/srdf.hpp"
#include "sinew/sim/mjcf.hpp"
#include "sinew/sim/simulator.hpp"
#include "sinew/sim/urdf_scene.hpp"
#include "tools/biped_scene.hpp"

namespace sinew::tools {
namespace {

using Vector2 = Eigen::Vector2d;

// Minimum-jerk blend 0 -> 1 over [0, T] (the rest-to-rest quintic of control/trajectory.hpp, held
// at its ends outside): s, s', s''.
void min_jerk(double t, double T, double& s, double& ds, double& dds) {
  const control::TrajectoryPoint p = control::Polynomial::quintic(0, 0, 0, 1, 0, 0, T).sample(t);
  s = p.q, ds = p.v, dds = p.a;
}

struct Foot {
  int frame = -1, body = -1, contact = -1;  ///< the sole frame, the joint carrying the foot's geoms
  Vector2 half = Vector2::Zero();           ///< the simulated sole's half-sides
  SE3 start;
};

}  // namespace

WbcScenarioResult run_wbc_scenario(const WbcScenarioConfig& c, const std::function<void(double)>& progress) {
  const std::string& sc = c.scenario;
  if (sc != "stand" && sc != "com-shift" && sc != "lift-foot" && sc != "push" && sc != "reach")
    throw ArgumentError("scenario must be stand, com-shift, lift-foot, push or reach, not '" + sc + "'");
  const bool offset_ok = c.com_offset.allFinite() || c.com_offset.array().isNaN().all();  // all NaN: the default
  if (!(c.push_duration >= 0.0) || !std::isfinite(c.push_force) || !c.push_direction.allFinite() || !offset_ok)
    throw ArgumentError("--push-force, --push-duration (>= 0), --push-direction and --com-offset must be finite");
  if (sc == "push" && c.push_direction.head<2>().norm() < 1e-9)
    throw ArgumentError("--push-direction must be a non-zero x,y direction");
  const double duration = c.duration > 0 ? c.duration
                          : sc == "stand"     ? 10.0
                          : sc == "com-shift" ? 3.0
                          : sc == "lift-foot" ? 13.5
                          : sc == "push"      ? 1.0 + c.push_duration + 3.0
                                              : 3.0;
  BipedSceneConfig bc;
  bc.robot = c.urdf, bc.srdf = c.srdf, bc.posture = c.posture, bc.left_foot = c.left_foot, bc.right_foot = c.right_foot;
  bc.sole_half_x = c.sole_half_x, bc.sole_half_y = c.sole_half_y, bc.dt = c.dt, bc.crouch = c.crouch, bc.cop_margin = c.cop_margin;
  BipedScene biped = build_biped_scene(bc);
  sim::Scene& scene = biped.scene;
  const bool mjcf = biped.mjcf;
  const VectorX q0 = scene.q0;
  Foot feet[2];
  std::string foot_names[2], hand_name = c.hand;
  for (int i = 0; i < 2; ++i) {
    feet[i].frame = biped.feet[i].frame, feet[i].body = biped.feet[i].body, feet[i].half = biped.feet[i].half;
    foot_names[i] = biped.foot_names[i];
  }
  if (hand_name.empty()) hand_name = mjcf ? (sc == "reach" ? find_body_containing(scene, "right_hand", "--hand") : "") : "arm_right_7_link";
  const double fraction = biped.crouch;
  const std::vector<contact::Geom> scene_geoms = scene.geoms;
  sim::Simulator sim(scene);
  const Model& model = sim.model();
  const int na = model.nv - 6;
  BipedActuation actuation(sim);
  const double mass = model.total_mass();
  const double push_force = c.push_force >= 0 ? c.push_force : mass * 9.81 / 6.0;
  // ---- controller ----
  wbc::Options wo;
  wo.dt = c.dt;
  wo.formulation = c.formulation;
  // The controller's copy of the model: its torque limits leave room for the spring and damping
  // torques the loop adds (below), updated every tick.
  Model cmodel = model;
  wbc::Controller ctrl(cmodel, wo);
  for (int i = 0; i < 2; ++i) {
    wbc::Contact ct = wbc::surface_contact(model, foot_names[i], feet[i].half.x() - c.cop_margin,
                                           feet[i].half.y() - c.cop_margin, c.mu, c.f_min);
    ct.force_weight = c.force_weight;
    ct.kp = c.contact_kp, ct.kd = 2.0 * std::sqrt(c.contact_kp);  // a sole that starts to move is brought back
    feet[i].contact = ctrl.add_contact(ct);
  }
  const double kd_com = 2.0 * std::sqrt(c.com_kp);
  const int reach_levels = sc == "reach";
  const int com_task = ctrl.add_task(wbc::com_task(c.com_kp, kd_com, c.com_weight, 0));
  int hand_task = -1, swing_task = -1, release_task = -1;
  double release_from = 0.0;
  if (sc == "reach") {
    wbc::Task h = wbc::frame_task(model, hand_name, 10.0, 2.0 * std::sqrt(10.0), 1.0, 1);
    h.mask << 1, 1, 1, 0, 0, 0;
    h.max_error = 0.1;  // an unreachable target pulls at 1 m/s^2, not at kp times its distance
    hand_task = ctrl.add_task(h);
  }
  if (sc == "lift-foot") {
    wbc::Task s = wbc::frame_task(model, foot_names[1], 100.0, 20.0, 0.0, 1);
    swing_task = ctrl.add_task(s);
    // While the right sole is released, its normal force follows the release ramp down (a light
    // sole's optimum would otherwise wander below the ramp's bound).
    release_task = ctrl.add_task(wbc::force_task(feet[1].contact, 0.0, 0));
  }
  wbc::Task posture = wbc::posture_task(model, c.posture_kp, 2.0 * std::sqrt(c.posture_kp), c.posture_weight, 1 + reach_levels);
  posture.q_ref = q0;
  ctrl.add_task(posture);

  // ---- start state ----
  Data d(model);
  center_of_mass(model, d, q0);
  const Vector3 com0 = d.com[0];
  for (Foot& f : feet) {
    f.start = update_frame_placement(model, d, f.frame);
    ctrl.activate_contact(f.contact, q0);
  }
  ctrl.task(com_task).com_ref = com0;
  SE3 hand0;
  if (swing_task >= 0) ctrl.task(swing_task).pose_ref = feet[1].start;
  if (hand_task >= 0) {
    hand0 = update_frame_placement(model, d, ctrl.task(hand_task).frame);
    ctrl.task(hand_task).pose_ref = SE3(hand0.rotation, hand0.translation + c.reach_offset);
  }
  const Vector3 left_xy(feet[0].start.translation.x(), feet[0].start.translation.y(), com0.z());
  const Vector3 com_offset = c.com_offset.allFinite() ? c.com_offset : Vector3(0.75 * (left_xy - com0));

  WbcScenarioResult r;
  r.levels = wo.formulation == wbc::Formulation::Hierarchy ? static_cast<int>(ctrl.diagnostics().level_slack.size()) : 1;
  for (int j = 1; j < model.njoints(); ++j) r.joint_names.push_back(model.joints[static_cast<std::size_t>(j)].name);
  for (int i = 0; i < ctrl.ntasks(); ++i) r.task_names.push_back(ctrl.task(i).name);
  std::vector<double> ticks_us, model_us, build_us, solve_us;
  const long n = static_cast<long>(std::llround(duration / c.dt));
  ticks_us.reserve(static_cast<std::size_t>(n));
  VectorX tau_prev = VectorX::Zero(na);
  bool have_prev = false, released = false, recontacted = false;
  double last_fn = std::numeric_limits<double>::infinity();
  Vector3 com_ref = com0;
  double zmp_margin_min = std::numeric_limits<double>::infinity();
  double max_slip = 0.0;
  const double base_z0 = q0[2];
  int last_progress = -1;
  for (long k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * c.dt;
    // ---- references ----
    double s, ds, dds;
    Vector3 cv = Vector3::Zero(), ca = Vector3::Zero();
    if (sc == "com-shift") {
      min_jerk(t, 1.0, s, ds, dds);
      com_ref = com0 + s * com_offset, cv = ds * com_offset, ca = dds * com_offset;
    } else if (sc == "lift-foot") {
      const Vector3 over_left = Vector3(left_xy.x(), left_xy.y(), com0.z()) - com0;
      if (t < 1.5) {
        min_jerk(t, 1.5, s, ds, dds);
        com_ref = com0 + s * over_left, cv = ds * over_left, ca = dds * over_left;
      } else if (t < 11.5) {
        com_ref = com0 + over_left;
      } else {
        min_jerk(t - 11.5, 1.5, s, ds, dds);
        com_ref = com0 + (1 - s) * over_left, cv = -ds * over_left, ca = -dds * over_left;
      }
      if (t >= 1.5 && !released) {
        ctrl.release_contact(feet[1].contact, 1.0);
        released = true;
        release_from = ctrl.force(feet[1].contact)[2];
      }
      wbc::Task& rt = ctrl.task(release_task);
      rt.weight = ctrl.contact_releasing(feet[1].contact) ? 1e-3 : 0.0;
      rt.force_ref = Vector6::Zero();
      rt.force_ref[2] = release_from + (c.f_min - release_from) * std::min(1.0, (t - 1.5) / 1.0);
      wbc::Task& sw = ctrl.task(swing_task);
      sw.weight = released && !recontacted ? 100.0 : 0.0;  // on from the release, and strong: the sole is never unconstrained
      const bool swinging = released && !ctrl.contact_active(feet[1].contact) && !recontacted;
      if (swinging) {
        const Vector3 up(0, 0, 0.05);
        double s2, ds2, dds2;
        if (t < 4.5) min_jerk(t - 3.5, 1.0, s2, ds2, dds2);
        else if (t < 9.5) s2 = 1, ds2 = dds2 = 0;
        else min_jerk(t - 9.5, 1.0, s2, ds2, dds2), s2 = 1 - s2, ds2 = -ds2, dds2 = -dds2;
        sw.pose_ref = SE3(feet[1].start.rotation, feet[1].start.translation + s2 * up);
        sw.velocity_ref.head<3>() = ds2 * up, sw.acceleration_ref.head<3>() = dds2 * up;
        if (t >= 10.5) {  // down: touch again
          ctrl.activate_contact(feet[1].contact, sim.q(), 1.0);  // the load comes back over 1 s
          recontacted = true;
        }
      }
    }
    ctrl.task(com_task).com_ref = com_ref;
    ctrl.task(com_task).velocity_ref.head<3>() = cv;
    ctrl.task(com_task).acceleration_ref.head<3>() = ca;
    // ---- the tick ----
    const auto t0 = std::chrono::steady_clock::now();
    actuation.before_tick(sim, cmodel);  // the scene's springs and damping: feed-forward (tools/biped_scene.hpp)
    const wbc::Status st = ctrl.compute(sim.q(), sim.v());
    const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
    ticks_us.push_back(us);
    model_us.push_back(ctrl.diagnostics().us_model), build_us.push_back(ctrl.diagnostics().us_build);
    solve_us.push_back(ctrl.diagnostics().us_solve);
    if (ctrl.diagnostics().qp_status != qp::SolveStatus::Solved) ++r.qp_failures;
    const std::vector<double>& ls = ctrl.diagnostics().level_slack;
    r.level_residual_max.resize(ls.size(), 0.0);
    if (st == wbc::Status::Optimal)
      for (std::size_t i = 0; i < ls.size(); ++i) r.level_residual_max[i] = std::max(r.level_residual_max[i], ls[i]);
    if (st != wbc::Status::Optimal) ++r.fallbacks;
    const VectorX& tau = ctrl.tau();
    if (have_prev && (tau - tau_prev).cwiseAbs().maxCoeff() > r.max_dtau)
      r.max_dtau = (tau - tau_prev).cwiseAbs().maxCoeff(), r.max_dtau_time = t;
    tau_prev = tau, have_prev = true;
    if (sc == "lift-foot" && ctrl.contact_releasing(feet[1].contact)) {
      const double fn = ctrl.force(feet[1].contact)[2];
      if (fn > last_fn + 1e-6) r.release_monotonic = false;
      last_fn = fn;
    }
    actuation.apply(sim, tau);
    if (sc == "push" && t >= 1.0 && t < 1.0 + c.push_duration)
      push_base(sim, push_force * Vector3(c.push_direction.x(), c.push_direction.y(), 0.0).normalized());
    const sim::StepStatus ss = sim.step();
    ++r.ticks;
    // ---- measures ----
    center_of_mass(model, d, sim.q());
    const Vector3 com = d.com[0];
    const double com_err = (com - com_ref).norm();
    r.com_error_max = std::max(r.com_error_max, com_err);
    r.com_error_final = com_err;
    bool touching[2] = {false, false};
    Vector3 F = Vector3::Zero();
    Vector2 cop_num = Vector2::Zero();
    for (int j = 0; j < sim.ncontacts(); ++j) {
      const contact::ContactPoint& cp = sim.contacts()[static_cast<std::size_t>(j)];
      const Vector3 f = sim.contact_force(j);
      for (int i = 0; i < 2; ++i)
        if (cp.body_a == feet[i].body || cp.body_b == feet[i].body) touching[i] = true;
      F += f;
      cop_num += f.z() * cp.position.head<2>();
    }
    std::vector<Vector2> corners;
    for (int i = 0; i < 2; ++i) {
      const SE3 M = update_frame_placement(model, d, feet[i].frame);
      if (ctrl.contact_active(feet[i].contact) && !ctrl.contact_releasing(feet[i].contact))
        max_slip = std::max(max_slip, (M.translation - ctrl.contact_reference(feet[i].contact).translation).head<2>().norm());
      if (i == 1 && sc == "lift-foot") r.foot_lift_height = std::max(r.foot_lift_height, M.translation.z() - feet[1].start.translation.z());
      if (!touching[i]) continue;
      for (int sx = -1; sx <= 1; sx += 2)
        for (int sy = -1; sy <= 1; sy += 2) corners.push_back(M.act(Vector3(sx * feet[i].half.x(), sy * feet[i].half.y(), 0)).head<2>());
    }
    WbcSample smp;
    smp.t = t + c.dt, smp.com = com, smp.com_ref = com_ref, smp.tick_us = us, smp.status = wbc::to_string(st);
    if (F.z() > 1.0 && !corners.empty()) {
      smp.zmp = Vector3(cop_num.x() / F.z(), cop_num.y() / F.z(), 0.0), smp.zmp_valid = true;
      smp.zmp_margin = hull_margin(corners, smp.zmp.head<2>());
      zmp_margin_min = std::min(zmp_margin_min, smp.zmp_margin);
    }
    if (c.record && k % 10 == 9) {
      smp.tau.assign(tau.data(), tau.data() + tau.size());
      smp.task_error = ctrl.diagnostics().task_error;
      for (const Foot& f : feet) {
        const bool on = ctrl.contact_active(f.contact);
        smp.fz.push_back(on ? ctrl.force(f.contact)[2] : 0.0);
        smp.force.push_back(on ? Vector3(ctrl.world_wrench(f.contact).head<3>()) : Vector3::Zero());
      }
      r.samples.push_back(std::move(smp));
      r.q.push_back(sim.q());
    }
    if (ss != sim::StepStatus::Running || sim.q()[2] < base_z0 - 0.3 * base_z0) {
      r.fell = true;
      r.message = ss != sim::StepStatus::Running ? "the simulation stopped: " + sim.status_message()
                                                  : "fell: the base dropped below 70 % of its start height at t = " +
                                                        std::to_string(t) + " s";
      break;
    }
    const int pr = static_cast<int>(100 * (k + 1) / n);
    if (progress && pr != last_progress) progress(pr / 100.0), last_progress = pr;
  }
  r.max_foot_slip = max_slip;
  r.zmp_margin_min = std::isfinite(zmp_margin_min) ? zmp_margin_min : 0.0;
  r.tick_us_p50 = percentile(ticks_us, 0.5), r.tick_us_p99 = percentile(ticks_us, 0.99);
  r.us_model_p50 = percentile(model_us, 0.5), r.us_build_p50 = percentile(build_us, 0.5), r.us_solve_p50 = percentile(solve_us, 0.5);
  r.level_residual = ctrl.diagnostics().level_slack;
  r.torque_ratio_max = actuation.torque_ratio_max;
  r.model = model, r.geoms = scene_geoms, r.mass = mass, r.com_offset = com_offset, r.push_force = push_force, r.crouch = fraction;
  for (int i = 0; i < 2; ++i) r.foot_names[i] = foot_names[i], r.sole_frames[i] = feet[i].frame, r.sole_half[i] = feet[i].half;
  if (hand_task >= 0) {
    forward_kinematics(model, d, sim.q());
    r.hand_error_final = (update_frame_placement(model, d, ctrl.task(hand_task).frame).translation -
                          ctrl.task(hand_task).pose_ref.translation).norm();
  }
  // ---- verdicts ----
  if (!r.fell) {
    std::string why;
    auto need = [&](bool ok, const std::string& what) {
      if (!ok && why.empty()) why = what;
    };
    need(r.qp_failures == 0, std::to_string(r.qp_failures) + " ticks without an optimal QP");
    if (sc == "stand") {
      need(r.max_foot_slip < 1e-4, "a foot slipped " + std::to_string(1e3 * r.max_foot_slip) + " mm (limit 0.1)");
      need(r.com_error_max < 1e-3, "the CoM moved " + std::to_string(1e3 * r.com_error_max) + " mm (limit 1)");
    } else if (sc == "com-shift") {
      need(r.max_foot_slip < 1e-3, "a foot moved " + std::to_string(1e3 * r.max_foot_slip) + " mm (limit 1)");
      need(r.com_error_final < 5e-3, "final CoM error " + std::to_string(1e3 * r.com_error_final) + " mm (limit 5)");
    } else if (sc == "lift-foot") {
      need(r.max_dtau < 20.0, "a torque jumped " + std::to_string(r.max_dtau) + " Nm in one tick at t = " +
                                  std::to_string(r.max_dtau_time) + " s (limit 20)");
      need(r.release_monotonic, "the leaving sole's normal force rose during its release");
      need(std::abs(r.foot_lift_height - 0.05) < 5e-3, "the right sole rose " + std::to_string(1e3 * r.foot_lift_height) + " mm (target 50)");
      need(recontacted, "the right sole was not put back");
      need(r.max_foot_slip < 1e-3, "a foot in contact moved " + std::to_string(1e3 * r.max_foot_slip) + " mm (limit 1)");
    } else if (sc == "push") {
      need(r.zmp_margin_min >= 0.0, "the ZMP left the support polygon");
      need(r.com_error_final < 5e-3, "not back to rest 3 s after the push: CoM " + std::to_string(1e3 * r.com_error_final) + " mm away");
    } else if (sc == "reach") {
      need(r.com_error_max < 1e-3, "the CoM moved " + std::to_string(1e3 * r.com_error_max) + " mm while reaching");
      if (wo.formulation == wbc::Formulation::Hierarchy)
        need(!r.level_residual_max.empty() && r.level_residual_max[0] < 1e-12,
             "the CoM level was not met exactly (largest residual " + std::to_string(r.level_residual_max[0]) + ")");
    }
    r.success = why.empty();
    r.message = r.success ? sc + ": passed" : why;
  }
  return r;
}

PushSweepResult push_sweep(const WbcScenarioConfig& c, int directions, double max_force, double resolution,
                           const std::function<void(double)>& progress) {
  if (directions < 1 || directions > 360) throw ArgumentError("push sweep: directions must be in [1, 360], not " + std::to_string(directions));
  if (!(max_force > 0.0) || !(resolution > 0.0) || !std::isfinite(max_force))
    throw ArgumentError("push sweep: the largest force and the resolution must be finite and > 0");
  WbcScenarioConfig p = c;
  p.scenario = "push", p.record = false;
  const int probes = static_cast<int>(std::ceil(std::log2(max_force / resolution)));
  PushSweepResult out;
  for (int i = 0; i < directions; ++i) {
    const double a = 2.0 * 3.14159265358979323846 * i / directions;
    p.push_direction = Vector3(std::cos(a), std::sin(a), 0.0);
    double lo = 0.0, hi = max_force;  // survives lo; hi not known to
    for (int k = 0; k < probes; ++k) {
      p.push_force = 0.5 * (lo + hi);
      (run_wbc_scenario(p).success ? lo : hi) = p.push_force;
      if (progress) progress(static_cast<double>(i * probes + k + 1) / (directions * probes));
    }
    out.direction.push_back(p.push_direction);
    out.largest_force.push_back(lo);
  }
  return out;
}

}  // namespace sinew::tools
