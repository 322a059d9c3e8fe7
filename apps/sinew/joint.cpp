// SPDX-License-Identifier: BSD-3-Clause
// `sinew joint --example [--json] [--csv FILE]`: the worked single-joint example
// (include/tools/joint_example.hpp): pole-placement PD on the geared joint, an unshaped
// 1 rad step (which asks for more current than the drive has) and a shaped reference
// (S-curve by default) with feed-forward, then the same reference through the drive's cascade
// (PMSM with FOC current PI, velocity PI, position P, each at its own rate; cascade.hpp).
// Every parameter has an option.
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli.hpp"
#include "tools/cascade_run.hpp"
#include "tools/joint_example.hpp"
#include "sinew/control/trajectory.hpp"
#include "sinew/detail/atomic_write.hpp"
#include "sinew/error.hpp"

namespace sinew::cli {

namespace {
struct JointArgs {
  control::JointExampleConfig c;
  control::CascadeConfig cascade;
  std::string shape = "scurve", csv;
  bool example = false, json = false, no_ff = false;
  double rate = 500.0;
};

nlohmann::json metrics_json(const control::JointMetrics& m) {
  return {{"peak_current", m.peak_current},   {"peak_command_current", m.peak_command},
          {"rise_time", m.rise_time},         {"overshoot", m.overshoot},
          {"settling_time", m.settling_time}, {"time_saturated", m.time_saturated},
          {"final_error", m.final_error}};
}

// Shortest decimal form (6 significant digits): 0.5, 5e-05, 53.9.
std::string num(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}

void print_metrics(const char* title, const control::JointMetrics& m, double I_max) {
  std::cout << title << "\n"
            << "  peak current     " << fmt(m.peak_current, 4) << " A (asked " << fmt(m.peak_command, 4) << " A, limit "
            << fmt(I_max, 4) << " A)\n"
            << "  rise time        " << fmt(m.rise_time, 4) << " s (10-90 %)\n"
            << "  overshoot        " << fmt(100.0 * m.overshoot, 4) << " %\n"
            << "  settling time    " << fmt(m.settling_time, 4) << " s (2 %)\n"
            << "  time saturated   " << fmt(m.time_saturated, 4) << " s\n"
            << "  final error      " << fmt(m.final_error, 3) << " rad\n";
}

void run(JointArgs& a) {
  control::JointExampleConfig& c = a.c;
  c.profile = control::profile_from_string(a.shape);
  c.feedforward = !a.no_ff;
  if (!(a.rate > 0.0)) throw ArgumentError("--rate must be > 0");
  c.Ts = 1.0 / a.rate;
  const control::JointSummary s = control::joint_summary(c);
  control::JointExampleConfig step = c;
  step.profile = control::TrajectoryProfile::Step;
  const control::JointRun rs = control::run_joint(step, false);
  const control::JointRun r = control::run_joint(c, true);
  // the same reference through the drive's cascade: PMSM + FOC current loop, velocity PI, position P
  control::CascadeConfig& cc = a.cascade;
  cc.joint = c.joint, cc.feedforward = c.feedforward, cc.motor.lambda_m = c.joint.K_t / (1.5 * cc.motor.pole_pairs);
  const bool with_cascade = c.profile != control::TrajectoryProfile::Step;
  control::CascadeRun rc;
  if (with_cascade) {
    const control::Profile ref = c.profile == control::TrajectoryProfile::Trapezoid
                                     ? control::Profile::trapezoid(0.0, c.target, c.v_max, c.a_max)
                                     : control::Profile::scurve(0.0, c.target, c.v_max, c.a_max, c.j_max);
    rc = control::run_cascade(cc, ref, c.duration, false);
  }
  const control::LoopSeparation sep = control::loop_separation(cc.current_bw, cc.velocity_bw, cc.position_bw);
  const control::CascadeMetrics& mc = rc.metrics;
  if (!a.csv.empty()) {
    std::ostringstream f;
    f << "t,q_ref,q,v,i_cmd,i\n";
    f.precision(9);
    for (std::size_t k = 0; k < r.t.size(); ++k)
      f << r.t[k] << "," << r.q_ref[k] << "," << r.q[k] << "," << r.v[k] << "," << r.i_cmd[k] << "," << r.i[k] << "\n";
    detail::write_file_atomically(a.csv, f.str());
  }
  const control::JointParams& j = c.joint;
  if (a.json) {
    nlohmann::json out = {
        {"J_total", s.J_total}, {"Kp", s.Kp}, {"Kd", s.Kd}, {"omega_n", c.wn}, {"zeta", c.zeta},
        {"target", c.target}, {"I_max", j.I_max},
        {"step_torque", s.step_torque}, {"step_motor_torque", s.step_motor_torque}, {"step_current", s.step_current},
        {"step", metrics_json(rs.metrics)},
        {"shaped", metrics_json(r.metrics)},
        {"params", {{"J_L", j.J_L}, {"J_m", j.J_m}, {"N", j.N}, {"b", j.b}, {"tau_c", j.tau_c}, {"K_t", j.K_t},
                    {"shape", control::to_string(c.profile)}, {"v_max", c.v_max}, {"a_max", c.a_max}, {"j_max", c.j_max},
                    {"feedforward", c.feedforward}, {"rate", a.rate}, {"dt", c.dt}, {"duration", c.duration}}}};
    out["shaped"]["shape"] = control::to_string(c.profile);
    if (with_cascade)
      out["cascade"] = {{"peak_current", mc.peak_current}, {"max_tracking_error", mc.max_tracking_error},
                        {"final_error", mc.final_error}, {"max_abs_id", mc.max_abs_id},
                        {"time_current_limited", mc.time_current_limited}, {"time_voltage_limited", mc.time_voltage_limited},
                        {"rates_hz", {cc.current_rate, cc.velocity_rate, cc.position_rate}},
                        {"bandwidths", {cc.current_bw, cc.velocity_bw, cc.position_bw}},
                        {"separation", {sep.current_to_velocity, sep.velocity_to_position}}, {"separation_in_5_to_10", sep.in_band},
                        {"v_dc", cc.v_dc}};
    std::cout << out.dump(2) << "\n";
    return;
  }
  std::cout << "joint: J_total = J_L + N^2 J_m = " << num(j.J_L) << " + " << num(j.N) << "^2 * " << num(j.J_m) << " = "
            << num(s.J_total) << " kg m^2\n"
            << "PD by pole placement (w_n " << num(c.wn) << " rad/s, zeta " << num(c.zeta) << "): Kp = J w_n^2 = " << num(s.Kp)
            << ", Kd = 2 zeta w_n J - b = " << num(s.Kd) << "\n"
            << "a " << num(c.target) << " rad step asks for " << num(s.step_torque) << " Nm, " << num(s.step_motor_torque)
            << " Nm at the motor, " << num(s.step_current) << " A" << (s.step_current > j.I_max ? " (over I_max = " : " (I_max = ")
            << num(j.I_max) << " A)\n";
  print_metrics("unshaped step:", rs.metrics, j.I_max);
  print_metrics((std::string(control::to_string(c.profile)) + " reference:").c_str(), r.metrics, j.I_max);
  if (with_cascade)
    std::cout << "cascade (PMSM + FOC, current PI " << num(cc.current_rate / 1000) << " kHz, velocity PI " << num(cc.velocity_rate / 1000)
              << " kHz, position P " << num(cc.position_rate) << " Hz; bandwidths " << num(cc.current_bw) << " / " << num(cc.velocity_bw)
              << " / " << num(cc.position_bw) << " rad/s, ratios " << fmt(sep.current_to_velocity, 1) << " and "
              << fmt(sep.velocity_to_position, 1) << (sep.in_band ? ", within 5-10x" : ", outside 5-10x") << "):\n"
              << "  peak current     " << fmt(mc.peak_current, 4) << " A\n"
              << "  tracking error   " << fmt(mc.max_tracking_error, 5) << " rad (max)\n"
              << "  final error      " << fmt(mc.final_error, 6) << " rad\n"
              << "  max |i_d|        " << fmt(mc.max_abs_id, 4) << " A\n"
              << "  current limited  " << fmt(mc.time_current_limited, 4) << " s, voltage limited " << fmt(mc.time_voltage_limited, 4) << " s\n";
  if (!a.csv.empty()) std::cout << "time series of the " << control::to_string(c.profile) << " run: " << a.csv << "\n";
}
}  // namespace

void setup_joint(CLI::App& app) {
  auto a = std::make_shared<JointArgs>();
  CLI::App* cmd = app.add_subcommand("joint", "single-joint control: the worked example (PD, geared joint, current limit, shaped reference)");
  control::JointExampleConfig& c = a->c;
  cmd->add_flag("--example", a->example, "the worked example (the defaults of every option below)");
  cmd->add_flag("--json", a->json, "print the figures as JSON");
  cmd->add_option("--csv", a->csv, "write the time series of the shaped run (t, q_ref, q, v, i_cmd, i) to FILE");
  cmd->add_option("--shape", a->shape, "reference: step, trapezoid or scurve")->capture_default_str();
  cmd->add_option("--J-load", c.joint.J_L, "load inertia J_L [kg m^2]")->capture_default_str();
  cmd->add_option("--J-motor", c.joint.J_m, "rotor inertia J_m [kg m^2]")->capture_default_str();
  cmd->add_option("--gear", c.joint.N, "gear ratio N")->capture_default_str();
  cmd->add_option("--b", c.joint.b, "viscous friction at the joint [Nm s/rad]")->capture_default_str();
  cmd->add_option("--coulomb", c.joint.tau_c, "Coulomb friction at the joint [Nm]")->capture_default_str();
  cmd->add_option("--Kt", c.joint.K_t, "motor torque constant [Nm/A]")->capture_default_str();
  cmd->add_option("--I-max", c.joint.I_max, "current limit [A]")->capture_default_str();
  cmd->add_option("--wn", c.wn, "closed-loop natural frequency [rad/s]")->capture_default_str();
  cmd->add_option("--zeta", c.zeta, "closed-loop damping ratio")->capture_default_str();
  cmd->add_option("--target", c.target, "move [rad]")->capture_default_str();
  cmd->add_option("--v-max", c.v_max, "reference velocity limit [rad/s]")->capture_default_str();
  cmd->add_option("--a-max", c.a_max, "reference acceleration limit [rad/s^2]")->capture_default_str();
  cmd->add_option("--j-max", c.j_max, "reference jerk limit [rad/s^3] (S-curve)")->capture_default_str();
  cmd->add_flag("--no-feedforward", a->no_ff, "no velocity and acceleration feed-forward");
  cmd->add_option("--rate", a->rate, "position loop rate [Hz]")->capture_default_str();
  cmd->add_option("--duration", c.duration, "simulated time [s]")->capture_default_str();
  control::CascadeConfig& cc = a->cascade;
  cmd->add_option("--current-rate", cc.current_rate, "cascade: current loop rate [Hz]")->capture_default_str();
  cmd->add_option("--velocity-rate", cc.velocity_rate, "cascade: velocity loop rate [Hz]")->capture_default_str();
  cmd->add_option("--position-rate", cc.position_rate, "cascade: position loop rate [Hz]")->capture_default_str();
  cmd->add_option("--current-bw", cc.current_bw, "cascade: current loop bandwidth [rad/s]")->capture_default_str();
  cmd->add_option("--velocity-bw", cc.velocity_bw, "cascade: velocity loop bandwidth [rad/s]")->capture_default_str();
  cmd->add_option("--position-bw", cc.position_bw, "cascade: position loop bandwidth [rad/s]")->capture_default_str();
  cmd->add_option("--vdc", cc.v_dc, "cascade: bus voltage [V]")->capture_default_str();
  cmd->callback([a] { run(*a); });
}

}  // namespace sinew::cli
