// SPDX-License-Identifier: BSD-3-Clause
// `sinew impedance ROBOT --tip FRAME [--form jt|jinv|os] [--K ...] [--force ...]`: a task-space
// impedance controller holds the frame of an ABA-simulated arm against an external wrench; prints
// the deflection against F / K, the settling time, peak torque, saturation and the tick time.
// Without --q the arm starts in the most manipulable of 256 configurations drawn within its limits
// (seeded, so every run is the same), away from singularities where Lambda and J^-1 blow up.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <iostream>

#include "cli.hpp"
#include "sinew/sim/arm_simulator.hpp"
#include "sinew/control/task_impedance.hpp"
#include "sinew/detail/atomic_write.hpp"
#include "sinew/error.hpp"
#include "sinew/kinematics/analysis.hpp"
#include "sinew/kinematics/forward.hpp"
#include "sinew/kinematics/jacobian.hpp"
#include "sinew/spatial/so3.hpp"

namespace sinew::cli {

namespace {
using control::TaskImpedanceController;
using Form = TaskImpedanceController::Form;

struct ImpedanceArgs : RobotArgs {
  std::string tip, form = "jt", csv;
  std::vector<double> q, K{500, 500, 500, 50, 50, 50}, D, Md, force{10, 0, 0, 0, 0, 0};
  double zeta = 1.0, duration = 3.0, dt = 1e-3, lambda = 0.0;
};

Vector6 six(const std::vector<double>& v, const char* what) {
  if (v.size() != 6) throw sinew::ArgumentError(std::string(what) + " needs 6 values ([linear; angular]), got " + std::to_string(v.size()));
  Vector6 x;
  for (int i = 0; i < 6; ++i) {
    if (!std::isfinite(v[i])) throw sinew::ArgumentError(std::string(what) + " must be finite");
    x[i] = v[i];
  }
  return x;
}

VectorX most_manipulable(const Model& m, int frame) {
  Data d(m);
  MatrixX J(6, m.nv);
  VectorX q(m.nq), best(m.nq);
  double w_best = -1;
  std::uint64_t seed = 42;
  for (int k = 0; k < 256; ++k) {
    random_configuration(m, seed, q);
    compute_joint_jacobians(m, d, q);
    frame_jacobian(m, d, frame, ReferenceFrame::LocalWorldAligned, J);
    const double w = manipulability(J);
    if (w > w_best) w_best = w, best = q;
  }
  return best;
}

Vector6 displacement(const SE3& T, const SE3& ref) {
  Vector6 x;
  x.head<3>() = T.translation - ref.translation;
  x.tail<3>() = log3(T.rotation * ref.rotation.transpose());
  return x;
}

void run(const ImpedanceArgs& a) {
  const Model m = load_robot(a);
  const int tip = m.frame_id(a.tip);
  Form form;
  if (a.form == "jt") form = Form::JacobianTranspose;
  else if (a.form == "jinv") form = Form::JacobianInverse;
  else if (a.form == "os") form = Form::OperationalSpace;
  else throw sinew::ArgumentError("--form must be jt, jinv or os, not '" + a.form + "'");
  control::Impedance g;
  g.K = six(a.K, "--K");
  g.critical = a.D.empty();
  g.zeta = a.zeta;
  if (!a.D.empty()) g.D = six(a.D, "--D");
  const Vector6 F = six(a.force, "--force");
  TaskImpedanceController ctl(m, tip, form, g, a.lambda);
  const bool shaped = !a.Md.empty();
  if (shaped) ctl.set_desired_inertia(six(a.Md, "--Md"));
  const VectorX q0 = a.q.empty() ? most_manipulable(m, tip) : configuration_arg(m, a.q);
  Data d(m);
  forward_kinematics(m, d, q0);
  control::TaskReference ref;
  ref.pose = update_frame_placement(m, d, tip);
  sim::ArmSimulator sim(m, a.dt);
  sim.reset(q0, VectorX::Zero(m.nv));
  sim.set_external_wrench(tip, F);
  const int steps = static_cast<int>(std::lround(a.duration / a.dt));
  VectorX tau(m.nv);
  const VectorX zero = VectorX::Zero(m.nv);
  std::vector<Vector6> x(steps);
  std::vector<double> tick_us;
  tick_us.reserve(steps);
  double peak_tau = 0;
  int saturated_ticks = 0;
  std::ostringstream csv;  // written (atomically) after the run
  if (!a.csv.empty()) csv << "t,dx,dy,dz,rx,ry,rz\n";
  for (int k = 0; k < steps; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    const bool ok = ctl.tick(sim.q(), sim.v(), ref, shaped ? F : Vector6::Zero(), zero, tau);
    tick_us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
    if (!ok) throw sinew::Error("the controller reported a singular task inertia at t = " + fmt(sim.t()) + " s (try --lambda)");
    saturated_ticks += ctl.saturated() > 0;
    peak_tau = std::max(peak_tau, tau.cwiseAbs().maxCoeff());
    if (!sim.step(tau)) throw sinew::Error("the simulation diverged at t = " + fmt(sim.t()) + " s");
    forward_kinematics(m, d, sim.q());
    x[k] = displacement(update_frame_placement(m, d, tip), ref.pose);
    if (!a.csv.empty()) {
      csv << sim.t();
      for (int i = 0; i < 6; ++i) csv << "," << x[k][i];
      csv << "\n";
    }
  }
  if (!a.csv.empty()) sinew::detail::write_file_atomically(a.csv, csv.str());
  const Vector6 expect = F.cwiseQuotient(g.K);
  const Vector6 final = x.back();
  // settling: last time the displacement left the 2 % band around its final value
  double settle = 0;
  const double band = 0.02 * std::max(final.cwiseAbs().maxCoeff(), 1e-12);
  for (int k = 0; k < steps; ++k)
    if ((x[k] - final).cwiseAbs().maxCoeff() > band) settle = (k + 1) * a.dt;
  std::sort(tick_us.begin(), tick_us.end());
  const double p50 = tick_us[tick_us.size() / 2], p99 = tick_us[static_cast<size_t>(0.99 * (tick_us.size() - 1))];
  const Vector6 Ddiag = ctl.damping().diagonal();
  if (a.json) {
    std::cout << nlohmann::json{{"robot", m.name}, {"tip", a.tip}, {"form", a.form}, {"q0", vector_json(q0)},
                                {"K", vector_json(g.K)}, {"D", vector_json(Ddiag)}, {"force", vector_json(F)},
                                {"expected_deflection", vector_json(expect)}, {"deflection", vector_json(final)},
                                {"settling_time", settle}, {"peak_torque", peak_tau}, {"saturated_ticks", saturated_ticks},
                                {"final_speed", sim.v().norm()}, {"tick_us_p50", p50}, {"tick_us_p99", p99}}
                     .dump(2)
              << "\n";
    return;
  }
  std::printf("task-space impedance (%s form%s) of '%s' on '%s', %g s at %g Hz, wrench [%g %g %g | %g %g %g]\n",
              a.form.c_str(), shaped ? ", desired inertia" : "", a.tip.c_str(), m.name.c_str(), a.duration, 1.0 / a.dt,
              F[0], F[1], F[2], F[3], F[4], F[5]);
  std::printf("  %-6s %10s %10s %12s %12s %8s\n", "axis", "K", "D", "F/K", "deflection", "error");
  const char* names[6] = {"x", "y", "z", "rx", "ry", "rz"};
  for (int i = 0; i < 6; ++i) {
    const double err = expect[i] != 0 ? (final[i] - expect[i]) / std::abs(expect[i]) * 100 : 0.0;
    std::printf("  %-6s %10.4g %10.4g %12.5g %12.5g %7.3f%%\n", names[i], g.K[i], Ddiag[i], expect[i], final[i], err);
  }
  std::printf("  settling time (2 %%) %.3f s, final speed %.2e, peak torque %.2f Nm, saturated ticks %d\n", settle,
              sim.v().norm(), peak_tau, saturated_ticks);
  std::printf("  tick time median %.2f us, p99 %.2f us (this machine, not a real-time measurement)\n", p50, p99);
}
}  // namespace

void setup_impedance(CLI::App& app) {
  auto args = std::make_shared<ImpedanceArgs>();
  CLI::App* cmd = app.add_subcommand("impedance", "task-space impedance of an ABA-simulated arm under an external wrench");
  add_robot_args(*cmd, *args);
  cmd->add_option("--tip", args->tip, "controlled frame")->required();
  cmd->add_option("--form", args->form, "jt (Jacobian transpose), jinv (Jacobian inverse), os (operational space)")->capture_default_str();
  cmd->add_option("--K", args->K, "stiffness, 6 values [N/m x3, Nm/rad x3]")->delimiter(',')->expected(6);
  cmd->add_option("--D", args->D, "damping, 6 values (default: critical, D = 2 zeta sqrt(Lambda K))")->delimiter(',')->expected(6);
  cmd->add_option("--zeta", args->zeta, "damping ratio of the critical damping")->capture_default_str();
  cmd->add_option("--Md", args->Md, "desired inertia, 6 values (jinv / os forms; the wrench is then measured)")->delimiter(',')->expected(6);
  cmd->add_option("--force", args->force, "external wrench at the frame, 6 values, world axes")->delimiter(',')->expected(6);
  cmd->add_option("--q", args->q, "start configuration (default: the most manipulable of 256 random ones)")->delimiter(',')->allow_extra_args();
  cmd->add_option("--duration", args->duration, "seconds simulated")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--dt", args->dt, "time step")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--lambda", args->lambda, "damping of the task-inertia inverse near singularities")->capture_default_str();
  cmd->add_option("--csv", args->csv, "write the frame displacement over time");
  cmd->callback([args] { run(*args); });
}

}  // namespace sinew::cli
