// SPDX-License-Identifier: BSD-3-Clause
// The worked single-joint example; see include/tools/joint_example.hpp.
#include "tools/joint_example.hpp"

#include <cmath>
#include <limits>

#include "sinew/control/pid.hpp"
#include "sinew/control/trajectory.hpp"
#include "sinew/control/tuning.hpp"
#include "sinew/error.hpp"

namespace sinew::control {

const char* to_string(TrajectoryProfile s) noexcept {
  switch (s) {
    case TrajectoryProfile::Step: return "step";
    case TrajectoryProfile::Trapezoid: return "trapezoid";
    case TrajectoryProfile::SCurve: return "scurve";
  }
  return "?";
}

TrajectoryProfile profile_from_string(const std::string& s) {
  if (s == "step") return TrajectoryProfile::Step;
  if (s == "trapezoid") return TrajectoryProfile::Trapezoid;
  if (s == "scurve") return TrajectoryProfile::SCurve;
  throw ArgumentError("unknown reference shape '" + s + "' (step, trapezoid, scurve)");
}

void JointExampleConfig::check() const {
  joint.check();
  const auto pos = [](double x) { return std::isfinite(x) && x > 0.0; };
  if (!(pos(wn) && pos(zeta))) throw ArgumentError("joint example: w_n and zeta must be > 0");
  if (!(std::isfinite(target) && target != 0.0)) throw ArgumentError("joint example: the target must be finite and non-zero");
  if (!(pos(v_max) && pos(a_max) && pos(j_max))) throw ArgumentError("joint example: v_max, a_max, j_max must be > 0");
  if (!(pos(Ts) && pos(dt) && pos(duration))) throw ArgumentError("joint example: Ts, dt and duration must be > 0");
  if (dt > Ts) throw ArgumentError("joint example: the simulation step dt must not exceed the loop period Ts");
}

JointSummary joint_summary(const JointExampleConfig& c) {
  c.check();
  JointSummary s;
  s.J_total = c.joint.J_total();
  const PdGains g = pd_pole_placement(s.J_total, c.joint.b, c.wn, c.zeta);
  s.Kp = g.Kp, s.Kd = g.Kd;
  s.step_torque = g.Kp * c.target;
  s.step_motor_torque = s.step_torque / c.joint.N;
  s.step_current = c.joint.current_for(s.step_torque);
  return s;
}

JointRun run_joint(const JointExampleConfig& c, bool record) {
  const JointSummary s = joint_summary(c);
  const JointParams& jp = c.joint;
  const double tau_max = jp.torque_for(jp.I_max);
  PidGains g;
  g.Kp = s.Kp, g.Kd = s.Kd, g.u_min = -tau_max, g.u_max = tau_max;
  Pid pd(g, c.Ts);
  JointPlant plant(jp);
  Profile ref;
  if (c.profile == TrajectoryProfile::Trapezoid) ref = Profile::trapezoid(0.0, c.target, c.v_max, c.a_max);
  if (c.profile == TrajectoryProfile::SCurve) ref = Profile::scurve(0.0, c.target, c.v_max, c.a_max, c.j_max);

  JointRun run;
  JointMetrics& m = run.metrics;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  double t10 = nan, t90 = nan, q_peak = 0.0, t_out = 0.0;
  const double x = c.target, sx = x > 0.0 ? 1.0 : -1.0;
  const int ticks = static_cast<int>(std::llround(c.duration / c.Ts));
  const int sub = std::max(1, static_cast<int>(std::llround(c.Ts / c.dt)));
  const double h = c.Ts / sub;
  for (int k = 0; k <= ticks; ++k) {
    const double t = k * c.Ts;
    const TrajectoryPoint r = c.profile == TrajectoryProfile::Step ? TrajectoryPoint{x, 0.0, 0.0, 0.0} : ref.sample(t);
    const double ff = c.feedforward ? s.J_total * r.a + jp.b * r.v : 0.0;
    const double tau = pd.tick(r.q, plant.q(), r.v, plant.v(), ff);
    const double i_cmd = jp.current_for(pd.unsaturated()), i = jp.current_for(tau);
    m.peak_command = std::max(m.peak_command, std::abs(i_cmd));
    m.peak_current = std::max(m.peak_current, std::abs(i));
    if (pd.saturated() && k < ticks) m.time_saturated += c.Ts;
    // metrics of the measured motion, in the direction of the move
    const double y = sx * plant.q(), X = sx * x;
    if (std::isnan(t10) && y >= 0.1 * X) t10 = t;
    if (std::isnan(t90) && y >= 0.9 * X) t90 = t;
    q_peak = std::max(q_peak, y);
    if (std::abs(y - X) > 0.02 * X) t_out = t + c.Ts;
    if (record) {
      run.t.push_back(t), run.q_ref.push_back(r.q), run.q.push_back(plant.q()), run.v.push_back(plant.v());
      run.i_cmd.push_back(i_cmd), run.i.push_back(i);
    }
    if (k == ticks) break;
    for (int n = 0; n < sub; ++n) plant.step(tau, h);
  }
  m.rise_time = t90 - t10;
  m.overshoot = std::max(0.0, (q_peak - sx * x) / (sx * x));
  m.settling_time = std::min(t_out, c.duration);
  m.final_error = x - plant.q();
  return run;
}

}  // namespace sinew::control
