// SPDX-License-Identifier: BSD-3-Clause
// The DCM push scenarios on the linear inverted pendulum (tools/dcm_push.hpp): the LIP
//   x'' = omega^2 (x - p) + F / m d,   xi = x + x' / omega,   omega = sqrt(g / z)
// under the DCM tracking law p = p_ref + (1 + kp / omega) e + (ki / omega) I + (kd / omega) e'
// (Englsberger et al., IEEE T-RO 2015; the gains of Caron's lipm_walking_controller) with the ZMP
// confined to the stance soles, and, walking, the step adjustment of locomotion/step_adjustment.hpp
// (after Khadiv et al., Humanoids 2016).
#include "tools/dcm_push.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

#include "sinew/error.hpp"
#include "sinew/locomotion/footsteps.hpp"
#include "sinew/locomotion/walking_pattern.hpp"

namespace sinew::tools {

using locomotion::lip_omega;
using locomotion::SupportPolygon;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string num(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}

/// Throws "<prefix><name> must be <range>, not <x>" unless lo <= x <= hi (open ends when strict).
void check_range(const std::string& prefix, const char* name, double x, double lo, double hi, const char* unit,
                 bool lo_open = false) {
  const bool ok = std::isfinite(x) && (lo_open ? x > lo : x >= lo) && x <= hi;
  if (ok) return;
  std::ostringstream os;
  os << prefix << name << " must be a finite number in " << (lo_open ? '(' : '[') << lo << ", " << hi << ']';
  if (*unit) os << ' ' << unit;
  os << ", not " << x;
  throw ArgumentError(os.str());
}

/// What the scenario uses once the defaults are filled in.
struct Push {
  double force = 0, duration = 0, time = 0;
  Vector2 dir = Vector2::UnitX();
  bool active(double t) const noexcept { return t >= time - 1e-9 && t < time + duration - 1e-9; }
  double end() const noexcept { return time + duration; }
};

locomotion::WalkingPattern make_walk(const DcmPushConfig& c, double omega) {
  using namespace locomotion;
  const double y = 0.5 * c.width;
  FootstepPlannerOptions fo;
  fo.width = c.width, fo.step_period = c.single_support + c.double_support;
  std::vector<Footstep> steps = plan_footsteps(Vector3(0, y, 0), Vector3(0, -y, 0), Vector3(c.speed, 0, 0), c.steps, fo);
  WalkTiming wt;
  wt.single_support = c.single_support, wt.double_support = c.double_support;
  return WalkingPattern(sole_placement(Vector3(0, y, 0), 0.0), sole_placement(Vector3(0, -y, 0), 0.0), Vector2::Zero(),
                        std::move(steps), wt, omega, {}, fo.limits);
}

/// The polygon of the soles in contact, shrunk by `margin` on each side.
void support(const DcmPushConfig& c, const locomotion::WalkSample& s, double margin, SupportPolygon& poly) {
  poly.clear();
  for (int i = 0; i < 2; ++i)
    if (s.contact[i]) poly.add_sole(s.foot[i], c.sole_half_x - margin, c.sole_half_y - margin);
  poly.hull();
}

/// Distance from c (inside) to the polygon's boundary along the unit direction d.
double room(const SupportPolygon& poly, const Vector2& c, const Vector2& d) {
  double best = kInf;
  for (int i = 0; i < poly.size(); ++i) {
    const Vector2 a = poly.vertex(i), b = poly.vertex((i + 1) % poly.size());
    const Vector2 n = Vector2(b.y() - a.y(), a.x() - b.x()).normalized();  // outward (counter-clockwise)
    const double nd = n.dot(d);
    if (nd > 1e-12) best = std::min(best, n.dot(a - c) / nd);
  }
  return best;
}

/// The overshoot count and the settling measures, fed tick by tick.
struct Measures {
  const DcmPushConfig& c;
  const Push& push;
  int sign = 0, overshoots = 0;
  double last_out = -kInf, max_error = 0, max_zmp_fraction = 0;
  void add(double t, const Vector2& e) {
    if (t < push.time) return;
    max_error = std::max(max_error, e.norm());
    const double ed = e.dot(push.dir);
    const int s = ed > c.overshoot_tolerance ? 1 : ed < -c.overshoot_tolerance ? -1 : 0;
    if (s != 0 && sign != 0 && s != sign) ++overshoots;
    if (s != 0) sign = s;
    if (e.norm() >= c.settle_tolerance) last_out = t;
  }
  double settle_time() const { return std::max(0.0, last_out - push.end()); }
};

void record(DcmPushResult& r, long k, double t, const locomotion::LipState& s, double w, const Vector2& xi_ref,
            const Vector2& p, const Vector2& p_ref, bool saturated) {
  if (k % 10) return;
  r.samples.push_back({t, s.x, s.dcm(w), xi_ref, p, p_ref, saturated});
}

/// Standing on both soles; a free ZMP (no limits) when `free_zmp`.
DcmPushResult run_standing(const DcmPushConfig& c, const Push& push, bool free_zmp) {
  using namespace locomotion;
  const double w = lip_omega(c.height, c.gravity), y = 0.5 * c.width;
  WalkSample both;  // both soles down at the start
  both.foot[0] = sole_placement(Vector3(0, y, 0), 0.0), both.foot[1] = sole_placement(Vector3(0, -y, 0), 0.0);
  SupportPolygon poly, limits, none;
  support(c, both, 0.0, poly);
  support(c, both, c.zmp_margin, limits);
  const Vector2 rest = Vector2::Zero();
  const double room_d = room(poly, rest, push.dir);
  DcmTracker tracker(w, c.gains);
  LipState s;
  Measures m{c, push};
  DcmPushResult r;
  const double t_end = push.end() + c.settle_window + 2.0;
  const long n = std::lround(t_end / c.dt);
  for (long k = 0; k <= n; ++k) {
    const double t = k * c.dt;
    const Vector2 xi = s.dcm(w);
    m.add(t, xi - rest);
    if (!free_zmp && t >= push.end() && !poly.contains(xi)) {
      r.fell = true, r.fall_time = t;
      break;
    }
    if (k == n) break;
    const Vector2 p = tracker.compute(xi, rest, rest, free_zmp ? none : limits, c.dt);
    m.max_zmp_fraction = std::max(m.max_zmp_fraction, (p - rest).dot(push.dir) / room_d);
    if (c.record) record(r, k, t, s, w, rest, p, rest, tracker.saturated());
    s = lip_step(s, p, w, c.dt, push.active(t) ? Vector2(push.force / c.mass * push.dir) : Vector2::Zero());
    ++r.ticks;
  }
  r.end_time = r.ticks * c.dt;
  r.dcm_error_final = (s.dcm(w) - rest).norm();
  r.max_dcm_error = m.max_error, r.overshoots = m.overshoots, r.max_zmp_fraction = m.max_zmp_fraction;
  r.settle_time = r.fell ? kInf : m.settle_time();
  const bool settled = !r.fell && r.settle_time <= c.settle_window && r.dcm_error_final < c.settle_tolerance;
  r.success = settled && r.overshoots <= c.max_overshoots;
  std::ostringstream msg;
  if (r.fell)
    msg << "fell: the DCM left the support polygon at t = " << r.fall_time << " s";
  else if (!settled)
    msg << "the DCM did not settle within " << c.settle_tolerance * 1e3 << " mm in " << c.settle_window << " s";
  else if (!r.success)
    msg << r.overshoots << " overshoots (at most " << c.max_overshoots << ")";
  else
    msg << "the DCM is back within " << c.settle_tolerance * 1e3 << " mm after " << r.settle_time << " s, "
        << r.overshoots << " overshoot(s)";
  r.message = msg.str();
  return r;
}

DcmPushResult run_walking(const DcmPushConfig& c, const Push& push) {
  using namespace locomotion;
  const double w = lip_omega(c.height, c.gravity);
  WalkingPattern walk = make_walk(c, w);
  DcmTracker tracker(w, c.gains);
  SupportPolygon poly, limits;
  LipState s;
  s.x = walk.sample(0.0).ref.dcm;
  Measures m{c, push};
  DcmPushResult r;
  std::set<int> moved;
  const double t_end = walk.end_time() + 2.0;
  const long n = std::lround(t_end / c.dt);
  for (long k = 0; k <= n; ++k) {
    const double t = k * c.dt;
    const Vector2 xi = s.dcm(w);
    if (c.step_adjustment) {
      const StepAdjustment a = adjust_footstep(walk, t, xi, limits, c.adjustment);  // last tick's ZMP limits
      if (a.moved) moved.insert(a.step);
    }
    const WalkSample ws = walk.sample(t);
    support(c, ws, 0.0, poly);
    support(c, ws, c.zmp_margin, limits);
    const Vector2 e = xi - ws.ref.dcm;
    m.add(t, e);
    if (e.norm() > c.fall_error || (k == n && !poly.contains(xi))) {
      r.fell = true, r.fall_time = t;
      break;
    }
    if (k == n) break;
    const Vector2 p = tracker.compute(xi, ws.ref.dcm, ws.ref.zmp, limits, c.dt);
    if (c.record) record(r, k, t, s, w, ws.ref.dcm, p, ws.ref.zmp, tracker.saturated());
    s = lip_step(s, p, w, c.dt, push.active(t) ? Vector2(push.force / c.mass * push.dir) : Vector2::Zero());
    ++r.ticks;
  }
  r.end_time = r.ticks * c.dt;
  r.dcm_error_final = (s.dcm(w) - walk.sample(r.end_time).ref.dcm).norm();
  r.max_dcm_error = m.max_error, r.overshoots = m.overshoots;
  r.settle_time = r.fell ? kInf : m.settle_time();
  r.steps_adjusted = static_cast<int>(moved.size());
  r.success = !r.fell;
  std::ostringstream msg;
  if (r.fell)
    msg << "fell at t = " << r.fall_time << " s: the DCM error exceeded " << c.fall_error << " m"
        << (c.step_adjustment ? "" : " (no step adjustment)");
  else
    msg << "walked the " << c.steps << " steps, " << r.steps_adjusted << " adjusted; largest DCM error "
        << r.max_dcm_error * 1e3 << " mm";
  r.message = msg.str();
  return r;
}

/// The push with its force left at 0.
Push unforced(const DcmPushConfig& c) {
  Push p;
  p.dir = c.direction.value_or(c.walking ? Vector2::UnitY() : Vector2::UnitX()).normalized();
  p.duration = c.duration.value_or(c.walking ? 0.05 : 0.1);
  if (c.walking) {
    const locomotion::WalkingPattern walk = make_walk(c, lip_omega(c.height, c.gravity));
    p.time = c.time.value_or(walk.lift_time(c.push_step) + c.phase * c.single_support);
  } else {
    p.time = c.time.value_or(0.5);
  }
  return p;
}

Push resolve(const DcmPushConfig& c) {
  Push p = unforced(c);
  p.force = c.force ? *c.force : c.walking ? 150.0 : standing_default_force(c);
  return p;
}

}  // namespace

void check_dcm_push(const DcmPushConfig& c, const std::string& o) {
  check_range(o, "height", c.height, 0.0, 100.0, "m", true);
  check_range(o, "gravity", c.gravity, 0.0, 1000.0, "m/s^2", true);
  check_range(o, "mass", c.mass, 0.0, 1e5, "kg", true);
  if (c.force) check_range(o, "force", *c.force, 0.0, 1e5, "N");
  if (c.duration) check_range(o, "duration", *c.duration, 0.0, 10.0, "s");
  if (c.direction && (!c.direction->allFinite() || !(c.direction->norm() > 1e-9)))
    throw ArgumentError(o + "direction must be a finite, non-zero x,y vector, not " + num(c.direction->x()) + "," +
                        num(c.direction->y()));
  check_range(o, "kp", c.gains.kp, 0.0, 1e4, "1/s");
  check_range(o, "ki", c.gains.ki, 0.0, 1e5, "1/s^2");
  check_range(o, "kd", c.gains.kd, 0.0, 1e3, "");
  check_range(o, "integrator-time-constant", c.gains.integrator_time_constant, 0.0, 1e6, "s", true);
  check_range(o, "sole-half-x", c.sole_half_x, 0.0, 1.0, "m", true);
  check_range(o, "sole-half-y", c.sole_half_y, 0.0, 1.0, "m", true);
  check_range(o, "zmp-margin", c.zmp_margin, 0.0, 0.9 * std::min(c.sole_half_x, c.sole_half_y), "m");
  check_range(o, "width", c.width, 0.0, 2.0, "m", true);
  check_range(o, "target-zmp-fraction", c.target_zmp_fraction, 0.0, 1.0, "", true);
  check_range(o, "dt", c.dt, 0.0, 0.01, "s", true);
  check_range(o, "settle-tolerance", c.settle_tolerance, 0.0, 1.0, "m", true);
  check_range(o, "overshoot-tolerance", c.overshoot_tolerance, 0.0, 1.0, "m", true);
  check_range(o, "settle-window", c.settle_window, 0.0, 60.0, "s", true);
  check_range(o, "fall-error", c.fall_error, 0.0, 10.0, "m", true);
  if (!c.walking) {
    if (c.time) check_range(o, "time", *c.time, 0.0, 60.0, "s");
    return;
  }
  check_range(o, "speed", c.speed, -1.0, 1.0, "m/s");
  if (c.steps < 1 || c.steps > 200) throw ArgumentError(o + "steps must be in [1, 200], not " + std::to_string(c.steps));
  check_range(o, "single-support", c.single_support, 0.1, 10.0, "s");
  check_range(o, "double-support", c.double_support, 0.0, 10.0, "s");
  if (c.push_step < 0 || c.push_step >= c.steps)
    throw ArgumentError(o + "push-step must be in [0, " + std::to_string(c.steps - 1) + "] (steps - 1), not " +
                        std::to_string(c.push_step));
  check_range(o, "phase", c.phase, 0.0, 1.0, "");
  locomotion::WalkingPattern walk = [&] {
    try {
      return make_walk(c, lip_omega(c.height, c.gravity));
    } catch (const ArgumentError& e) {
      throw ArgumentError(o + "speed " + num(c.speed) + " m/s: " + e.what());
    }
  }();
  const double end = walk.end_time(), dur = c.duration.value_or(0.05);
  const double t = c.time.value_or(walk.lift_time(c.push_step) + c.phase * c.single_support);
  if (!std::isfinite(t) || t < 0.0 || t + dur > end)
    throw ArgumentError(o + "time: the push (" + num(t) + " s for " + num(dur) + " s) must lie within the walk, [0, " +
                        num(end) + "] s");
}

double standing_default_force(const DcmPushConfig& c) {
  // the unconstrained closed loop is linear: the ZMP excursion of a 1 N push scales with F
  DcmPushConfig u = c;
  u.walking = false, u.record = false;
  Push p = unforced(u);
  p.force = 1.0;
  const double per_newton = run_standing(u, p, true).max_zmp_fraction;
  return per_newton > 0 ? c.target_zmp_fraction / per_newton : 0.0;
}

DcmPushResult run_dcm_push(const DcmPushConfig& c) {
  check_dcm_push(c);
  const Push p = resolve(c);
  DcmPushResult r = c.walking ? run_walking(c, p) : run_standing(c, p, false);
  r.force = p.force, r.duration = p.duration, r.time = p.time, r.direction = p.dir;
  return r;
}

}  // namespace sinew::tools
