// SPDX-License-Identifier: BSD-3-Clause
// `sinew sim SCENE [--duration T] [--dt H] [--solver NAME] [--integrator NAME] [--set NAME.FIELD=VALUE]...
//  [--csv FILE] [--log FILE] [--json]`: runs a scene (an MJCF file, or a URDF / bundled robot on a
// ground plane with a free-flyer base) and prints a summary: final time, status, steps, wall time,
// the largest penetration and every body's final pose and velocity (world frame).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <iostream>
#include <sstream>

#include "cli.hpp"
#include "sinew/error.hpp"
#include "sinew/sim/log.hpp"
#include "sinew/sim/mjcf.hpp"
#include "sinew/sim/simulator.hpp"
#include "sinew/sim/urdf_scene.hpp"

namespace sinew::cli {

namespace {

struct SimArgs {
  std::string scene, solver = "convex", integrator, keyframe, csv, log;
  double duration = 2.0, dt = 0.0, height = 0.5;
  bool dt_given = false;
  int log_every = 1;
  bool fixed_base = false, json = false;
  std::vector<std::string> sets;
};

std::vector<double> numbers(const std::string& text, const std::string& what) {
  std::vector<double> x;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    double v = 0;
    try {
      std::size_t used = 0;
      v = std::stod(item, &used);
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::out_of_range&) {
      v = std::numeric_limits<double>::infinity();  // 1e999: beyond a double
    } catch (const std::exception&) {
      throw ArgumentError("--set " + what + ": '" + item + "' is not a number");
    }
    if (!std::isfinite(v)) throw ArgumentError("--set " + what + ": '" + item + "' is not a finite number");
    x.push_back(v);
  }
  return x;
}

Vector3 vector3(const std::string& text, const std::string& what) {
  const std::vector<double> x = numbers(text, what);
  if (x.size() != 3) throw ArgumentError("--set " + what + ": expected three comma-separated numbers, got '" + text + "'");
  return Vector3(x[0], x[1], x[2]);
}

// NAME.FIELD=VALUE: a body's linear_velocity / angular_velocity (world frame, free bodies), or a
// geom's friction / restitution / solref.
void apply_set(sim::Scene& s, const std::string& spec) {
  const auto eq = spec.find('=');
  const auto dot = spec.rfind('.', eq);
  if (eq == std::string::npos || dot == std::string::npos || dot == 0)
    throw ArgumentError("--set '" + spec + "': expected NAME.FIELD=VALUE, e.g. box.linear_velocity=2,0,0");
  const std::string name = spec.substr(0, dot), field = spec.substr(dot + 1, eq - dot - 1), value = spec.substr(eq + 1);
  const int b = s.find_body(name), g = s.find_geom(name);
  if (field == "linear_velocity" || field == "angular_velocity") {
    if (b < 0) throw ArgumentError("--set: scene '" + s.name + "' has no body '" + name + "'");
    // sets one half of the body's velocity and keeps the other
    const Vector3 x = vector3(value, name + "." + field);
    Vector3 lin, ang;
    s.body_velocity(name, lin, ang);
    if (field == "linear_velocity") s.set_body_velocity(name, x, ang);
    else s.set_body_velocity(name, lin, x);
    return;
  }
  if (field == "friction" || field == "restitution" || field == "solref") {
    if (g < 0) throw ArgumentError("--set: scene '" + s.name + "' has no geom '" + name + "'");
    contact::Material& m = s.geoms[static_cast<std::size_t>(g)].material;
    const std::vector<double> x = numbers(value, name + "." + field);
    if (field == "solref") {
      if (x.size() != 2) throw ArgumentError("--set " + name + ".solref: expected two numbers (time constant, damping ratio)");
      m.softness.time_constant = x[0], m.softness.damping_ratio = x[1];
      return;
    }
    if (x.size() != 1 || x[0] < 0) throw ArgumentError("--set " + name + "." + field + ": expected one finite number >= 0, got '" + value + "'");
    if (field == "friction") m.mu_static = m.mu_kinetic = x[0];
    else m.restitution = x[0];
    return;
  }
  throw ArgumentError("--set: unknown field '" + field + "' (bodies: linear_velocity, angular_velocity; geoms: friction, "
                      "restitution, solref)");
}

sim::Scene load_scene(const SimArgs& a) {
  const bool mjcf = a.scene.size() > 4 && a.scene.substr(a.scene.size() - 4) == ".xml";
  sim::Scene s;
  if (mjcf) {
    s = sim::load_mjcf(a.scene, sim::MjcfOptions{a.keyframe});
  } else {
    sim::UrdfSceneOptions o;
    o.free_flyer = !a.fixed_base, o.height = a.height;
    s = sim::scene_from_urdf(resolve_robot(a.scene), o);
    if (!a.keyframe.empty()) throw ArgumentError("--keyframe: URDF scenes have no keyframes");
  }
  if (a.dt_given) s.options.dt = a.dt;
  auto option = [](const char* name, auto parse) {  // the parse error, prefixed with the option
    try {
      return parse();
    } catch (const ArgumentError& e) {
      throw ArgumentError(std::string(name) + ": " + e.what());
    }
  };
  s.options.solver.type = option("--solver", [&] { return sim::solver_from_name(a.solver); });
  if (!a.integrator.empty()) s.options.integrator = option("--integrator", [&] { return sim::integrator_from_name(a.integrator); });
  for (const auto& spec : a.sets) apply_set(s, spec);
  return s;
}

nlohmann::json vec(const Vector3& x) { return {x.x(), x.y(), x.z()}; }

std::string number(double x) {
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%g", x);
  return buf;
}

// DeepPenetration is a result of the run (the scene or the step is wrong), not a usage error:
// exit code 3 (docs/sim.md), after the summary.
constexpr int kExitDeepPenetration = 3;

void run(const SimArgs& a) {
  if (!std::isfinite(a.duration) || a.duration < 0)
    throw ArgumentError("--duration " + number(a.duration) + ": expected a finite number of seconds >= 0");
  if (a.dt_given && !(std::isfinite(a.dt) && a.dt > 0))
    throw ArgumentError("--dt " + number(a.dt) + ": expected a finite number of seconds > 0");
  if (a.log_every < 1) throw ArgumentError("--log-every must be >= 1");
  sim::Simulator sim(load_scene(a));
  const double dt = sim.options().dt;
  const double steps = std::round(a.duration / dt);
  if (!(steps <= static_cast<double>(sim::kMaxRunSteps)))
    throw ArgumentError("--duration " + number(a.duration) + " at --dt " + number(dt) + " is " + number(steps) +
                        " steps: at most " + number(static_cast<double>(sim::kMaxRunSteps)) + " (sim::kMaxRunSteps)");
  const bool logging = !a.csv.empty() || !a.log.empty();
  sim::TrajectoryLog log(sim);
  const long n = static_cast<long>(steps);
  // reserved up to a million records; a longer log grows as it records
  if (logging) log.reserve(static_cast<std::size_t>(std::min<long>(n / a.log_every + 2, 1'000'000))), log.record(sim);
  const auto t0 = std::chrono::steady_clock::now();
  for (long k = 1; k <= n; ++k) {
    if (sim.step() != sim::StepStatus::Running) break;
    if (logging && k % a.log_every == 0) log.record(sim);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!a.csv.empty()) log.write_csv(a.csv);
  if (!a.log.empty()) log.write_binary(a.log);
  const bool ok = sim.status() == sim::StepStatus::Running;
  const std::string status = ok ? "ok" : sim.status_message();
  const sim::Scene& s = sim.scene();
  nlohmann::json bodies = nlohmann::json::array();
  for (std::size_t b = 0; b < s.body_names.size(); ++b) {
    SE3 X;
    Vector3 lin, ang;
    sim.body_state(static_cast<int>(b), X, lin, ang);
    const Quaternion Q(X.rotation);
    bodies.push_back({{"name", s.body_names[b]}, {"position", vec(X.translation)}, {"quaternion", {Q.x(), Q.y(), Q.z(), Q.w()}},
                      {"linear_velocity", vec(lin)}, {"angular_velocity", vec(ang)}});
  }
  if (a.json) {
    const nlohmann::json out = {{"time", sim.time()}, {"status", status}, {"steps", sim.steps()}, {"wall_s", wall},
                                {"max_penetration", sim.max_penetration()}, {"bodies", bodies}};
    std::cout << out.dump(2) << "\n";
  } else {
    std::printf("scene '%s': %d bodies, %zu geoms, nq %d, nv %d; %s solver, %s, dt %g s\n", s.name.c_str(),
                static_cast<int>(s.body_names.size()), s.geoms.size(), s.model.nq, s.model.nv,
                contact::solver_type_name(s.options.solver.type), sim::integrator_name(s.options.integrator), s.options.dt);
    for (std::size_t i = 0; i < s.warnings.size() && i < 3; ++i) std::printf("  warning: %s\n", s.warnings[i].c_str());
    if (s.warnings.size() > 3) std::printf("  ... and %zu more warnings\n", s.warnings.size() - 3);
    std::printf("%s: t = %.4f s after %ld steps in %.3f s wall (%.0f steps/s); mean contacts %.2f, max penetration %.3e m\n",
                status.c_str(), sim.time(), sim.steps(), wall, wall > 0 ? sim.steps() / wall : 0.0,
                sim.steps() ? static_cast<double>(sim.total_contacts()) / sim.steps() : 0.0, sim.max_penetration());
    std::printf("%-20s %28s %34s %24s\n", "body", "position (m)", "quaternion (x y z w)", "|v| (m/s), |w| (rad/s)");
    for (const auto& b : bodies) {
      const auto& p = b["position"];
      const auto& q = b["quaternion"];
      const Vector3 lin(b["linear_velocity"][0], b["linear_velocity"][1], b["linear_velocity"][2]);
      const Vector3 ang(b["angular_velocity"][0], b["angular_velocity"][1], b["angular_velocity"][2]);
      std::printf("%-20s %9s %9s %9s %8s %8s %8s %8s %11.2e %11.2e\n", b["name"].get<std::string>().c_str(),
                  fmt(p[0], 4).c_str(), fmt(p[1], 4).c_str(), fmt(p[2], 4).c_str(), fmt(q[0], 4).c_str(),
                  fmt(q[1], 4).c_str(), fmt(q[2], 4).c_str(), fmt(q[3], 4).c_str(), lin.norm(), ang.norm());
    }
    if (!a.csv.empty()) std::printf("trajectory: %s (%zu records)\n", a.csv.c_str(), log.size());
    if (!a.log.empty()) std::printf("binary log: %s (%zu records)\n", a.log.c_str(), log.size());
  }
  if (sim.status() == sim::StepStatus::DeepPenetration) {
    std::cout.flush();
    std::cerr << "sinew: error: simulation stopped: " << status << "\n";
    std::exit(kExitDeepPenetration);
  }
  if (!ok) throw Error("simulation stopped: " + status);
}

}  // namespace

void setup_sim(CLI::App& app) {
  auto args = std::make_shared<SimArgs>();
  CLI::App* cmd = app.add_subcommand("sim", "run a scene (MJCF file, or URDF / bundled robot on a plane) and summarise it");
  cmd->add_option("scene", args->scene, "MJCF file (.xml), URDF file, or a bundled robot name (go2, solo12, ...)")->required();
  cmd->add_option("--duration", args->duration, "simulated time (s, finite, >= 0, default 2; at most 1e9 steps)");
  cmd->add_option("--dt", args->dt, "time step (s, finite, > 0; default: the scene's, 1 ms for URDF)")
      ->each([args](const std::string&) { args->dt_given = true; });
  cmd->add_option("--solver", args->solver, "contact solver: convex (default), pgs, lemke");
  cmd->add_option("--integrator", args->integrator, "euler (default for contacts), rk4, implicit (contact-free scenes)");
  cmd->add_option("--set", args->sets, "NAME.FIELD=VALUE: body linear_velocity / angular_velocity, geom friction / restitution / solref");
  cmd->add_option("--keyframe", args->keyframe, "start from this MJCF <key> (e.g. home)");
  cmd->add_option("--height", args->height, "URDF scenes: initial base height (m, default 0.5)");
  cmd->add_flag("--fixed-base", args->fixed_base, "URDF scenes: no free-flyer base");
  cmd->add_option("--csv", args->csv, "write the trajectory as CSV");
  cmd->add_option("--log", args->log, "write the trajectory as a binary log (include/sinew/sim/log_format.md)");
  cmd->add_option("--log-every", args->log_every, "record every N-th step (default 1)");
  cmd->add_flag("--json", args->json, "machine-readable summary");
  cmd->callback([args] { run(*args); });
}

}  // namespace sinew::cli
