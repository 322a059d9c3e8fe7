// SPDX-License-Identifier: BSD-3-Clause
// `sinew trot`: gait, footholds, convex MPC and whole-body control of a quadruped in the
// simulator at 1 kHz (tools/trot.hpp).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "sinew/error.hpp"
#include "sinew/kinematics/forward.hpp"
#include "sinew/model/configuration.hpp"
#include "sinew/sim/simulator.hpp"
#include "sinew/sim/urdf_scene.hpp"
#include "tools/biped_scene.hpp"
#include "tools/trot.hpp"

namespace sinew::tools {
namespace {

void check_config(const TrotConfig& c) {
  auto nonneg = [](double x, const char* name) {
    if (!std::isfinite(x) || x < 0) throw ArgumentError(std::string(name) + " must be a finite number >= 0, not " + std::to_string(x));
  };
  if (c.segments.empty()) throw ArgumentError("--speed / --duration: the run needs at least one segment");
  for (const TrotSegment& s : c.segments) {
    if (!s.speed.allFinite()) throw ArgumentError("--speed: v_x, v_y, omega_z must be finite");
    if (!(s.duration > 0.0 && s.duration <= 3600.0))
      throw ArgumentError("--duration must be in (0, 3600] s, not " + std::to_string(s.duration));
    locomotion::gait_by_name(s.gait);  // throws naming the known gaits
  }
  if (c.height >= 0 && !(c.height > 0.02 && c.height < 5.0)) throw ArgumentError("--height must be in (0.02, 5) m, not " + std::to_string(c.height));
  nonneg(c.ramp, "ramp"), nonneg(c.stand, "stand time"), nonneg(c.push_force, "--push-force"), nonneg(c.push_duration, "--push-duration");
  if (!std::isfinite(c.push_time)) throw ArgumentError("--push-time must be finite");
  if (c.push_force > 0 && c.push_direction.head<2>().norm() < 1e-9) throw ArgumentError("--push-direction must be a non-zero x,y direction");
  if (!(c.tolerance >= 0.0 && c.tolerance <= 10.0)) throw ArgumentError("--tolerance must be in [0, 10], not " + std::to_string(c.tolerance));
  if (!(c.mu_ground > 0.0 && c.mu_ground <= 2.0)) throw ArgumentError("ground friction must be in (0, 2], not " + std::to_string(c.mu_ground));
  if (c.period >= 0 && !(c.period >= 0.1 && c.period <= 5.0)) throw ArgumentError("--period must be in [0.1, 5] s, not " + std::to_string(c.period));
  if (c.swing_height >= 0 && !(c.swing_height > 0.0 && c.swing_height <= 0.5))
    throw ArgumentError("--swing-height must be in (0, 0.5] m, not " + std::to_string(c.swing_height));
  if (!(c.dt > 0) || c.dt > 0.005) throw ArgumentError("dt must be in (0, 0.005] s, not " + std::to_string(c.dt));
}

bool has_frame(const Model& m, const std::string& name) { return m.find_frame(name) >= 0; }

}  // namespace

std::array<std::string, 4> default_feet(const Model& m) {
  const std::array<std::array<const char*, 4>, 3> known = {{{"FL_foot", "FR_foot", "RL_foot", "RR_foot"},
                                                            {"FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"},
                                                            {"LF_FOOT", "RF_FOOT", "LH_FOOT", "RH_FOOT"}}};
  for (const auto& names : known) {
    bool all = true;
    for (const char* n : names) all = all && has_frame(m, n);
    if (all) return {names[0], names[1], names[2], names[3]};
  }
  throw ArgumentError("--feet: the robot has none of the usual foot frame names (FL_foot ..., FL_FOOT ...): give its four foot frames, FL,FR,RL,RR");
}

double default_height(const Model& m, const std::array<std::string, 4>& feet) {
  Data d(m);
  VectorX q = neutral(m);
  forward_kinematics(m, d, q);
  double drop = 0.0;
  for (const std::string& f : feet) {
    const int id = m.frame_id(f);
    drop = std::max(drop, d.oMi[1].translation.z() - update_frame_placement(m, d, id).translation.z());
  }
  if (!(drop > 0.02)) throw ArgumentError("--height: the feet are not below the base at the neutral configuration: give the standing height");
  return 0.75 * drop;
}

TrotResult run_trot(const TrotConfig& c, const std::function<void(double)>& progress) {
  check_config(c);
  sim::UrdfSceneOptions so;
  so.free_flyer = true;
  so.material.mu_static = so.material.mu_kinetic = c.mu_ground;
  so.material.softness.time_constant = 0.005;  // a stiff floor (2 dt at 1 ms... 5 dt: MuJoCo's advised range)
  sim::Scene scene = sim::scene_from_urdf(c.robot, so);
  const Model& m0 = scene.model;
  TrotResult r;
  std::array<std::string, 4> feet = c.feet;
  if (feet[0].empty()) feet = default_feet(m0);
  for (const std::string& f : feet) if (!has_frame(m0, f)) throw ArgumentError("--feet: the robot has no frame '" + f + "' (give its four foot frames FL,FR,RL,RR)");
  const double height = c.height > 0 ? c.height : default_height(m0, feet);
  // the foot radius: the URDF's collision sphere on the foot's body, centred at the foot frame
  double radius = c.foot_radius;
  std::array<int, 4> frames{}, bodies{};
  for (int i = 0; i < 4; ++i) {
    frames[static_cast<std::size_t>(i)] = m0.frame_id(feet[static_cast<std::size_t>(i)]);
    bodies[static_cast<std::size_t>(i)] = m0.frames[static_cast<std::size_t>(frames[static_cast<std::size_t>(i)])].parent_joint;
  }
  if (radius < 0) {
    const Frame& f = m0.frames[static_cast<std::size_t>(frames[0])];
    for (const contact::Geom& g : scene.geoms)
      if (g.body == f.parent_joint && g.shape == contact::Shape::Sphere && (g.placement.translation - f.placement.translation).norm() < 1e-3)
        radius = g.size[0];
    if (radius < 0) radius = 0.02;
  }
  if (!(radius > 0.0 && radius < 0.5 * height)) throw ArgumentError("--foot-radius must be in (0, height / 2), not " + std::to_string(radius));
  const VectorX q0 = locomotion::quadruped_stance(m0, feet, height, radius);
  locomotion::check_quadruped_torques(m0, q0, feet);
  // the scene: the ground and one sphere per foot
  contact::Geom ground = scene.geoms.front();
  const double ground_z = ground.placement.translation.z();
  scene.geoms.clear();
  scene.meshes.clear();
  scene.geoms.push_back(ground);
  for (int i = 0; i < 4; ++i) {
    const Frame& f = m0.frames[static_cast<std::size_t>(frames[static_cast<std::size_t>(i)])];
    contact::Geom g;
    g.name = f.name + "_sphere";
    g.shape = contact::Shape::Sphere;
    g.body = f.parent_joint;
    g.placement = f.placement;
    g.size = Vector3(radius, 0, 0);
    g.material = so.material;
    g.contype = 1, g.conaffinity = 2;
    scene.geoms.push_back(g);
  }
  scene.q0 = q0, scene.v0 = VectorX::Zero(m0.nv);
  scene.options.dt = c.dt;
  r.geoms = scene.geoms;
  r.foot_frames = frames;
  sim::Simulator sim(scene);
  const Model& model = sim.model();
  BipedActuation actuation(sim);
  Model cmodel = model;
  locomotion::QuadrupedOptions qo = c.controller;
  qo.feet = feet, qo.foot_radius = radius, qo.dt = c.dt;
  qo.swing_height = c.swing_height > 0 ? c.swing_height : 0.25 * height;
  const double time_scale = std::sqrt(height / 0.32);
  auto gait_of = [&](const std::string& name) {
    locomotion::Gait g = locomotion::gait_by_name(name);
    g.period = c.period > 0 ? c.period : g.period * time_scale;
    return g;
  };
  locomotion::QuadrupedController ctrl(cmodel, q0, ground_z, locomotion::gait_by_name("stand"), qo);
  r.mass = ctrl.mass(), r.height = height, r.foot_radius = radius;
  // the commands the robot can reach
  for (const TrotSegment& s : c.segments) {
    const locomotion::Gait g = gait_of(s.gait);
    const double vmax = ctrl.max_speed(g);
    const double v = s.speed.head<2>().norm() + std::abs(s.speed.z()) * 0.5 * (ctrl.reach());
    if (g.standing() && s.speed.norm() > 0)
      throw ArgumentError("--speed: the stand gait cannot move; give a moving gait (" + std::string(locomotion::gait_names()) + ")");
    if (v > vmax)
      throw ArgumentError("--speed " + std::to_string(s.speed.x()) + "," + std::to_string(s.speed.y()) + "," + std::to_string(s.speed.z()) +
                          " is beyond what the " + s.gait + " of this robot can reach: its legs' reach allows at most " +
                          std::to_string(vmax) + " m/s (stance foot travel within 1.2 x the " + std::to_string(ctrl.reach()) + " m reach)");
    r.max_speed = std::max(r.max_speed, vmax);
  }
  r.gait = c.segments.back().gait;
  double t_total = c.stand;
  for (const TrotSegment& s : c.segments) t_total += s.duration;
  const long n = static_cast<long>(std::ceil(t_total / c.dt));
  const double push_t0 = c.push_time >= 0 ? c.push_time : 0.5 * t_total;
  const Vector3 push_dir = c.push_force > 0 ? Vector3(c.push_direction.x(), c.push_direction.y(), 0.0).normalized() : Vector3::Zero();
  // measuring window: the last half of the last segment
  const double w0 = t_total - 0.5 * c.segments.back().duration;
  Vector3 vsum = Vector3::Zero();
  long vcount = 0;
  std::vector<double> mpc_us, wbc_us;
  double last_mpc_us = 0.0;
  mpc_us.reserve(static_cast<std::size_t>(n / std::max(1, qo.mpc_every) + 2));
  wbc_us.reserve(static_cast<std::size_t>(n));
  const Vector3 start(sim.q()[0], sim.q()[1], 0.0);
  double yaw_travel = 0.0, yaw_prev = 0.0;
  std::array<double, 4> force{};
  std::vector<double> starts;
  for (double t0 = c.stand; const TrotSegment& s : c.segments) starts.push_back(t0), t0 += s.duration;
  int segment = -1;
  Vector3 cmd = Vector3::Zero(), cmd_from = Vector3::Zero();
  int last_progress = -1;
  for (long k = 0; k < n; ++k) {
    const double t = k * c.dt;
    // the segment and its command, ramped from the last one over c.ramp
    while (segment + 1 < static_cast<int>(starts.size()) && t >= starts[static_cast<std::size_t>(segment + 1)]) {
      ++segment;
      cmd_from = cmd;
      ctrl.request_gait(gait_of(c.segments[static_cast<std::size_t>(segment)].gait));
    }
    if (segment >= 0) {
      const double a = c.ramp > 0 ? std::clamp((t - starts[static_cast<std::size_t>(segment)]) / c.ramp, 0.0, 1.0) : 1.0;
      cmd = cmd_from + a * (c.segments[static_cast<std::size_t>(segment)].speed - cmd_from);
    }
    ctrl.set_command(cmd);
    for (int i = 0; i < 4; ++i) force[static_cast<std::size_t>(i)] = body_normal_force(sim, bodies[static_cast<std::size_t>(i)]);
    actuation.before_tick(sim, cmodel);
    ctrl.compute(sim.q(), sim.v(), force);
    const locomotion::QuadrupedDiagnostics& dg = ctrl.diagnostics();
    if (dg.mpc_solved) mpc_us.push_back(dg.mpc_us), last_mpc_us = dg.mpc_us;
    wbc_us.push_back(dg.wbc_us);
    actuation.apply(sim, ctrl.tau());
    if (c.push_force > 0 && t >= push_t0 && t < push_t0 + c.push_duration) push_base(sim, c.push_force * push_dir);
    sim.step();
    // measures
    const Quaternion qb(sim.q()[6], sim.q()[3], sim.q()[4], sim.q()[5]);
    const Matrix3 R = qb.toRotationMatrix();
    const double yaw = std::atan2(R(1, 0), R(0, 0));
    if (k > 0) yaw_travel += std::remainder(yaw - yaw_prev, 2 * 3.14159265358979323846);
    yaw_prev = yaw;
    const Vector3 vw = R * sim.v().head<3>(), ww = R * sim.v().segment<3>(3);
    const Vector3 vb = Eigen::AngleAxisd(-yaw, Vector3::UnitZ()) * vw;
    const Vector3 vel(vb.x(), vb.y(), ww.z());
    if (t >= w0) vsum += vel, ++vcount;
    if (c.record && k % 10 == 9) {
      TrotSample smp;
      smp.t = t + c.dt;
      smp.com = Vector3(sim.q()[0], sim.q()[1], sim.q()[2]);
      smp.velocity = vel, smp.command = cmd;
      for (int i = 0; i < 4; ++i) {
        smp.stance[static_cast<std::size_t>(i)] = ctrl.leg_state(i) == locomotion::LegState::Stance;
        smp.force[static_cast<std::size_t>(i)] = force[static_cast<std::size_t>(i)];
        smp.foothold[static_cast<std::size_t>(i)] = ctrl.foothold(i);
      }
      smp.mpc_us = last_mpc_us, smp.wbc_us = dg.wbc_us;
      r.samples.push_back(smp);
      r.q.push_back(sim.q());
    }
    const double z = sim.q()[2] - ground_z;
    if (!sim.q().allFinite() || z < 0.4 * height || R(2, 2) < std::cos(1.0)) {
      r.fell = true;
      r.message = "fell at t = " + std::to_string(t) + " s (base " + std::to_string(z) + " m above the ground, tilt " +
                  std::to_string(std::acos(std::clamp(R(2, 2), -1.0, 1.0))) + " rad)";
      r.duration = t;
      break;
    }
    const int pr = static_cast<int>(100 * (k + 1) / n);
    if (progress && pr != last_progress) progress(pr / 100.0), last_progress = pr;
  }
  if (!r.fell) r.duration = t_total;
  r.distance = Vector3(sim.q()[0] - start.x(), sim.q()[1] - start.y(), yaw_travel);
  if (vcount > 0) r.mean_velocity = vsum / static_cast<double>(vcount);
  const Vector3 want = c.segments.back().speed;
  r.velocity_error = (r.mean_velocity - want).cwiseAbs().maxCoeff();
  r.mpc_us_p50 = percentile(mpc_us, 0.5), r.mpc_us_p99 = percentile(mpc_us, 0.99);
  r.wbc_us_p50 = percentile(wbc_us, 0.5), r.wbc_us_p99 = percentile(wbc_us, 0.99);
  const locomotion::QuadrupedDiagnostics& dg = ctrl.diagnostics();
  r.horizon_shortened = dg.horizon_shortened, r.mpc_fallbacks = dg.mpc_fallbacks, r.wbc_fallbacks = dg.wbc_fallbacks;
  r.mpc_solves = dg.mpc_solves;
  r.early_contacts = dg.early_contacts, r.late_contacts = dg.late_contacts, r.touchdowns = dg.touchdowns;
  r.torque_ratio_max = actuation.torque_ratio_max;
  r.model = model;
  if (!r.fell) {
    r.success = r.velocity_error <= c.tolerance;
    char buf[200];
    std::snprintf(buf, sizeof buf, "%s: mean velocity (%.3f, %.3f, %.3f) for (%.3f, %.3f, %.3f) commanded, error %.3f",
                  r.success ? "tracked" : "missed the command", r.mean_velocity.x(), r.mean_velocity.y(), r.mean_velocity.z(),
                  want.x(), want.y(), want.z(), r.velocity_error);
    r.message = buf;
  }
  return r;
}

}  // namespace sinew::tools
