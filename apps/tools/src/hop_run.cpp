// SPDX-License-Identifier: BSD-3-Clause
// `sinew hop`: Raibert's hopper in the simulator, the hops it made, and the measures of issue 17's
// acceptance (tools/hop.hpp gives the definitions).
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "sinew/error.hpp"
#include "sinew/model/resources.hpp"
#include "sinew/sim/mjcf.hpp"
#include "sinew/sim/simulator.hpp"
#include "tools/hop.hpp"

namespace sinew::tools {
namespace {
namespace fs = std::filesystem;
using locomotion::HopperPhase;

constexpr double kMaxSpeed = 2.0;                   // m/s, the commands' range
constexpr double kMinHeight = 0.05, kMaxHeight = 0.4;  // m
constexpr double kMaxSegment = 600.0, kMaxDuration = 3600.0;  // s
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string num(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", x);
  return b;
}

// The hopper's coordinates in the scene: q and v indices of its five joints, its motors, its geoms.
struct Layout {
  int qx, qz, qp, qh, ql, vx, vz, vp, vh, vl;
  int hip_motor, thrust_motor;
  int foot, floor;
  double foot_radius, rest_length;
};

Layout layout(const sim::Scene& s) {
  const Model& m = s.model;
  auto joint = [&](const char* name, int& q, int& v) {
    const int j = m.find_joint(name);
    if (j < 0 || m.joints[static_cast<std::size_t>(j)].nv != 1)
      throw ModelError(s.source, std::string("joint '") + name + "'", "the hopper scene needs a 1-dof joint of that name");
    q = m.joints[static_cast<std::size_t>(j)].idx_q, v = m.joints[static_cast<std::size_t>(j)].idx_v;
  };
  Layout l{};
  joint("x", l.qx, l.vx), joint("z", l.qz, l.vz), joint("pitch", l.qp, l.vp), joint("hip", l.qh, l.vh), joint("leg", l.ql, l.vl);
  l.hip_motor = l.thrust_motor = -1;
  for (std::size_t a = 0; a < s.actuators.size(); ++a) {
    if (s.actuators[a].name == "hip") l.hip_motor = static_cast<int>(a);
    if (s.actuators[a].name == "thrust") l.thrust_motor = static_cast<int>(a);
  }
  if (l.hip_motor < 0 || l.thrust_motor < 0) throw ModelError(s.source, "actuator", "the hopper scene needs motors 'hip' and 'thrust'");
  l.foot = s.find_geom("foot"), l.floor = s.find_geom("floor");
  if (l.foot < 0 || l.floor < 0) throw ModelError(s.source, "geom", "the hopper scene needs geoms 'foot' and 'floor'");
  const contact::Geom& f = s.geoms[static_cast<std::size_t>(l.foot)];
  l.foot_radius = f.size.x();
  // the foot's centre in the leg joint's frame (the hip), at q_leg = its spring's rest position
  l.rest_length = f.placement.translation.norm() + s.q_spring[l.ql];
  return l;
}

// The controller's model constants from the scene.
locomotion::HopperOptions machine(const sim::Scene& s, const Layout& l, locomotion::HopperOptions o) {
  const Model& m = s.model;
  const int jp = m.find_joint("pitch"), jl = m.find_joint("leg");
  o.body_mass = m.inertias[static_cast<std::size_t>(jp)].mass;
  o.leg_mass = m.inertias[static_cast<std::size_t>(jl)].mass;
  o.spring_stiffness = s.stiffness[l.vl];
  o.rest_length = l.rest_length;
  o.leg_com = l.rest_length - m.inertias[static_cast<std::size_t>(jl)].lever.norm();
  o.gravity = -m.gravity.linear.z();
  return o;
}

void validate(const HopConfig& c) {
  if (c.speeds.empty()) throw ArgumentError("--speeds: give at least one speed (m/s, in [0, " + num(kMaxSpeed) + "])");
  for (const double v : c.speeds)
    if (!(v >= 0.0 && v <= kMaxSpeed))
      throw ArgumentError("--speeds: each speed must be a number in [0, " + num(kMaxSpeed) + "] m/s, not " + num(v));
  if (!(c.segment > 0.0 && c.segment <= kMaxSegment))
    throw ArgumentError("--segment must be in (0, " + num(kMaxSegment) + "] s, not " + num(c.segment));
  if (!(c.segment * static_cast<double>(c.speeds.size()) <= kMaxDuration))
    throw ArgumentError("--segment times the number of --speeds must be at most " + num(kMaxDuration) + " s, not " +
                        num(c.segment * static_cast<double>(c.speeds.size())));
  if (!(c.height >= kMinHeight && c.height <= kMaxHeight))
    throw ArgumentError("--height must be in [" + num(kMinHeight) + ", " + num(kMaxHeight) + "] m, not " + num(c.height));
  if (!(c.tolerance > 0.0) || !std::isfinite(c.tolerance)) throw ArgumentError("tolerance must be a positive speed (m/s), not " + num(c.tolerance));
  if (c.track_within < 1) throw ArgumentError("track_within must be at least 1 hop, not " + std::to_string(c.track_within));
  if (c.settle_hops < 0) throw ArgumentError("settle_hops must be >= 0, not " + std::to_string(c.settle_hops));
  if (!(c.contact_force >= 0.0) || !std::isfinite(c.contact_force)) throw ArgumentError("contact_force must be >= 0 N, not " + num(c.contact_force));
  if (c.sweep && !(c.sweep_step > 0.0 && c.sweep_max >= c.sweep_step && c.sweep_max <= kMaxSpeed))
    throw ArgumentError("the sweep needs 0 < sweep_step <= sweep_max <= " + num(kMaxSpeed) + " m/s");
}

// The first hop (1-based) from which every hop of `hops` is within tol of v; -1 when none is.
int first_tracked(const std::vector<const Hop*>& hops, double v, double tol) {
  int first = -1;
  for (std::size_t k = hops.size(); k-- > 0;) {
    if (std::abs(hops[k]->speed - v) > tol) break;
    first = static_cast<int>(k) + 1;
  }
  return first;
}

struct Touchdown {
  double t, x, z, foot_x;
};

// One run: the hopper dropped from the command's apex, then the segments in turn.
HopResult simulate(const HopConfig& c, const sim::Scene& scene, const Layout& l, const std::vector<double>& speeds, bool record,
                   const std::function<void(double)>& progress) {
  HopResult r;
  sim::Simulator sim(scene);
  locomotion::HopperOptions o = machine(scene, l, c.controller);
  o.height = c.height, o.speed = speeds.front();
  locomotion::RaibertHopper ctl(o);
  // at rest, the foot's bottom h above the floor: the apex of a hop of height h in place
  VectorX q = VectorX::Zero(scene.model.nq), v = VectorX::Zero(scene.model.nv);
  q[l.qz] = l.rest_length + l.foot_radius + c.height;
  sim.set_state(q, v);
  const double dt = scene.options.dt, total = c.segment * static_cast<double>(speeds.size());
  const long n = std::lround(total / dt);
  const long every = std::max(1L, std::lround(0.01 / dt));
  if (record) r.samples.reserve(static_cast<std::size_t>(n / every + 2)), r.q.reserve(static_cast<std::size_t>(n / every + 2));

  std::vector<Touchdown> tds;
  std::vector<double> lifts, apexes, thrusts, peaks;
  double apex = -1e9, peak = 0.0;
  HopperPhase last = ctl.phase();
  bool contact = false, lifting = false;
  Vector3 foot_force = Vector3::Zero();
  r.stable = true;
  int seg = 0;
  for (long k = 0; k < n; ++k) {
    const double t = sim.time();
    seg = std::min(static_cast<int>(t / c.segment), static_cast<int>(speeds.size()) - 1);
    ctl.set_speed(speeds[static_cast<std::size_t>(seg)]);
    const VectorX& sq = sim.q();
    const VectorX& sv = sim.v();
    locomotion::HopperState s;
    s.t = t;
    s.x = sq[l.qx], s.z = sq[l.qz], s.pitch = sq[l.qp], s.hip = sq[l.qh], s.leg_length = l.rest_length + sq[l.ql];
    s.xdot = sv[l.vx], s.zdot = sv[l.vz], s.pitch_rate = sv[l.vp], s.hip_rate = sv[l.vh], s.leg_rate = sv[l.vl];
    s.contact = contact;
    const locomotion::HopperCommand u = ctl.update(s);
    const double theta = locomotion::RaibertHopper::leg_angle(s);
    // the hops, from the controller's phase changes (its contact switch is the simulator's force)
    const HopperPhase ph = ctl.phase();
    if (ph != last) {
      if (ph == HopperPhase::Compression) {
        tds.push_back({t, s.x, s.z, s.x + s.leg_length * std::sin(theta)});
        if (tds.size() > 1) apexes.push_back(apex), peaks.push_back(peak);
        peak = 0.0;
      } else if (ph == HopperPhase::Thrust) {
        thrusts.push_back(ctl.thrust());
      } else if (ph == HopperPhase::Flight) {
        lifting = !tds.empty();
      }
      last = ph;
    }
    if (lifting && !contact) {  // the lift-off: the foot off the ground after the thrust
      lifting = false;
      lifts.push_back(t);
      apex = s.z;
      r.max_slip = std::max(r.max_slip, std::abs(s.x + s.leg_length * std::sin(theta) - tds.back().foot_x));
    }
    if (ph == HopperPhase::Flight) apex = std::max(apex, s.z);
    r.pitch_max = std::max(r.pitch_max, std::abs(s.pitch));
    if (record && k % every == 0) {
      HopSample h;
      h.t = t, h.x = s.x, h.z = s.z, h.pitch = s.pitch, h.leg_length = s.leg_length, h.leg_angle = theta, h.xdot = s.xdot;
      h.foot_force_x = foot_force.x(), h.foot_force_z = foot_force.z();
      h.hip_torque = u.hip_torque, h.thrust = u.leg_force, h.speed_command = speeds[static_cast<std::size_t>(seg)];
      h.phase = ph, h.contact = contact;
      r.samples.push_back(h);
      r.q.push_back(sq);
    }
    // fall: too low, pitched over, the body on the floor
    std::string fell;
    if (s.z < c.fall_height) fell = "the body fell below " + num(c.fall_height) + " m";
    else if (std::abs(s.pitch) > c.fall_pitch) fell = "the body pitched beyond " + num(c.fall_pitch) + " rad";
    if (!fell.empty()) {
      r.stable = false, r.message = "fell at t = " + num(t) + " s: " + fell;
      break;
    }
    sim.controls()[l.hip_motor] = u.hip_torque;
    sim.controls()[l.thrust_motor] = u.leg_force;
    if (sim.step() != sim::StepStatus::Running) {
      r.stable = false, r.message = "the simulation stopped: " + sim.status_message();
      break;
    }
    // the foot's contact switch and force for the next tick (the ground's force on the foot)
    foot_force.setZero();
    bool body_down = false;
    for (int i = 0; i < sim.ncontacts(); ++i) {
      const contact::ContactPoint& p = sim.contacts()[static_cast<std::size_t>(i)];
      const Vector3 f = sim.contact_force(i);  // on geom b
      if (p.geom_b == l.foot) foot_force += f;
      else if (p.geom_a == l.foot) foot_force -= f;
      else body_down = true;
    }
    contact = foot_force.z() > c.contact_force;
    if (contact) peak = std::max(peak, foot_force.z());
    if (body_down) {
      r.stable = false, r.message = "fell at t = " + num(sim.time()) + " s: the body touched the floor";
      break;
    }
    if (progress && k % 1000 == 0) progress(static_cast<double>(k) / static_cast<double>(n));
  }
  r.duration = sim.time();
  if (progress) progress(1.0);

  // the hops: touch-down k to touch-down k + 1
  for (std::size_t k = 0; k + 1 < tds.size() && k < lifts.size() && k < apexes.size(); ++k) {
    Hop h;
    h.t_touchdown = tds[k].t, h.t_liftoff = lifts[k], h.t_next = tds[k + 1].t;
    h.segment = std::min(static_cast<int>(h.t_touchdown / c.segment), static_cast<int>(speeds.size()) - 1);
    h.speed_command = speeds[static_cast<std::size_t>(h.segment)];
    h.foothold = tds[k].foot_x;
    h.speed = (tds[k + 1].x - tds[k].x) / (h.t_next - h.t_touchdown);
    h.height = apexes[k] - tds[k + 1].z;
    h.stance_time = h.t_liftoff - h.t_touchdown, h.flight_time = h.t_next - h.t_liftoff;
    h.peak_force = peaks[k], h.thrust = k < thrusts.size() ? thrusts[k] : 0.0;
    r.hop_list.push_back(h);
  }
  r.hops = static_cast<int>(r.hop_list.size());
  // the segments
  r.success = r.stable;
  for (std::size_t s = 0; s < speeds.size(); ++s) {
    HopSegmentResult sr;
    sr.speed_command = speeds[s];
    std::vector<const Hop*> mine;
    for (const Hop& h : r.hop_list)
      if (h.segment == static_cast<int>(s)) mine.push_back(&h);
    sr.hops = static_cast<int>(mine.size());
    double sum = 0.0;
    for (std::size_t k = mine.size() / 2; k < mine.size(); ++k) sum += mine[k]->speed;
    sr.speed_mean = mine.empty() ? kNaN : sum / static_cast<double>(mine.size() - mine.size() / 2);
    sr.hops_to_track = first_tracked(mine, speeds[s], c.tolerance);
    sr.tracked = sr.hops_to_track >= 1 && sr.hops_to_track <= c.track_within;
    if (sr.hops_to_track >= 1)
      for (std::size_t k = static_cast<std::size_t>(sr.hops_to_track - 1); k < mine.size(); ++k)
        sr.speed_error_max = std::max(sr.speed_error_max, std::abs(mine[k]->speed - speeds[s]));
    r.success = r.success && sr.tracked;
    r.segments.push_back(sr);
  }
  // the height after the settling hops
  double worst = kNaN, sum = 0.0;
  int counted = 0;
  for (std::size_t k = static_cast<std::size_t>(c.settle_hops); k < r.hop_list.size(); ++k) {
    const double e = std::abs(r.hop_list[k].height - c.height) / c.height;
    worst = counted == 0 ? e : std::max(worst, e);
    sum += r.hop_list[k].height, ++counted;
  }
  r.height_error = worst, r.height_mean = counted > 0 ? sum / counted : kNaN;
  if (r.stable && !r.success) r.message = "a segment's speed was not tracked within " + std::to_string(c.track_within) + " hops";
  if (r.success) r.message = "hopped " + std::to_string(r.hops) + " hops, every segment tracked";
  r.acceptance = r.success && r.pitch_max <= c.max_pitch && r.height_error <= c.max_height_error;
  return r;
}

}  // namespace

std::string hopper_scene_path() {
  std::vector<fs::path> dirs;
  if (const char* env = std::getenv("SINEW_MODELS"); env && *env) dirs.emplace_back(env);
  dirs.emplace_back(resource_dir("models"));
  for (const fs::path& d : dirs)
    if (fs::is_regular_file(d / "scenes" / "hopper.xml")) return (d / "scenes" / "hopper.xml").string();
  throw Error("the hopper scene scenes/hopper.xml is in none of the model directories ($SINEW_MODELS, " + resource_dir("models") + ")");
}

HopResult run_hop(const HopConfig& c, const std::function<void(double)>& progress) {
  validate(c);
  const locomotion::RaibertHopper check(c.controller);  // its options, before any run (ArgumentError)
  (void)check;
  const sim::Scene scene = sim::load_mjcf(c.scene.empty() ? hopper_scene_path() : c.scene);
  const Layout l = layout(scene);
  // the sweep takes as long as the main run per swept speed, at two segments each
  const int nsweep = c.sweep ? static_cast<int>(std::floor(c.sweep_max / c.sweep_step + 1e-9)) : 0;
  const double main_share = static_cast<double>(c.speeds.size()) / (static_cast<double>(c.speeds.size()) + 2.0 * nsweep);
  HopResult r = simulate(c, scene, l, c.speeds, c.record, [&](double f) {
    if (progress) progress(main_share * f);
  });
  r.model = scene.model, r.geoms = scene.geoms;
  if (c.sweep) {
    for (int i = 1; i <= nsweep; ++i) {
      const double v = i * c.sweep_step;
      const HopResult s = simulate(c, scene, l, {0.0, v}, false, {});
      SweepPoint p;
      p.speed = v, p.stable = s.stable;
      std::vector<const Hop*> mine;
      for (const Hop& h : s.hop_list)
        if (h.segment == 1) mine.push_back(&h);
      p.hops_to_track = first_tracked(mine, v, std::max(c.sweep_abs, c.sweep_rel * v));
      p.tracked = s.stable && p.hops_to_track >= 1 && p.hops_to_track <= c.track_within;
      p.speed_mean = s.segments.size() > 1 ? s.segments[1].speed_mean : kNaN;
      r.sweep.push_back(p);
      if (progress) progress(main_share + (1.0 - main_share) * i / nsweep);
    }
    for (std::size_t i = r.sweep.size(); i-- > 0;) {
      if (!r.sweep[i].tracked) break;
      r.lowest_trackable_speed = r.sweep[i].speed;
    }
  }
  return r;
}

}  // namespace sinew::tools
