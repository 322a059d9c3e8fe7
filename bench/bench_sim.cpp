// SPDX-License-Identifier: BSD-3-Clause
// Simulator throughput (scenario 5 of docs/testing.md): the humanoid falling onto the floor, the 10-box
// pile and the Go2 standing under PD to its `home` key, in sinew (each contact solver) and in
// MuJoCo 2.2 on the same MJCF files, in the same run. One run = `steps` steps from a fresh reset
// (the Go2 from `home`), timed on the thread's CPU clock (CLOCK_THREAD_CPUTIME_ID) around the
// stepping loop only; the figure is the median over the repetitions (5 by default, as the
// table). Prints steps/s, the sinew / MuJoCo ratio and the mean contact count per step.
//   bench_sim [--steps=N] [Google Benchmark flags, e.g. --benchmark_repetitions=3]
// The Go2 harness (scenario 5c of docs/testing.md): kp = 100, kd = 1 to the key's joint angles, torque clamped to
// the motors' ctrlrange; MuJoCo keeps the file's elliptic cone with impratio 100, sinew its
// solver defaults.
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <map>
#include <string>
#include <vector>

#include "sinew/sim/mjcf.hpp"
#include "sinew/sim/simulator.hpp"

namespace {

using namespace sinew;

int g_steps = 10000;

struct SceneCase {
  const char* name;
  std::string path;
  bool go2;
};
const std::vector<SceneCase> kScenes = {
    {"humanoid", "/usr/share/mujoco/model/humanoid/humanoid.xml", false},
    {"pile10", std::string(SINEW_MODELS_DIR) + "/scenes/pile10.xml", false},
    {"go2", std::string(SINEW_MODELS_DIR) + "/scenes/go2_collision.xml", true},
};
constexpr double kKp = 100.0, kKd = 1.0;

double thread_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct Result {
  std::vector<double> rates, contacts;
  std::string status = "ok";
};
std::map<std::string, Result> g_results;  // "scene/engine"

double median(std::vector<double> x) {
  if (x.empty()) return 0.0;
  std::sort(x.begin(), x.end());
  return x[x.size() / 2];
}

sim::Scene sinew_scene(const SceneCase& c) {
  if (!c.go2) return sim::load_mjcf(c.path);
  sim::Scene s = sim::load_mjcf(c.path, sim::MjcfOptions{"home"});
  for (sim::Actuator& a : s.actuators) {
    a.type = sim::Actuator::Type::Position, a.kp = kKp, a.kd = kKd;
    a.force_min = a.ctrl_min, a.force_max = a.ctrl_max;  // the motor's range limits the PD torque
    a.ctrl_min = -1e300, a.ctrl_max = 1e300;
  }
  return s;
}

void BM_Sinew(benchmark::State& state, const SceneCase& c, contact::SolverType solver) {
  sim::Scene scene = sinew_scene(c);
  scene.options.solver.type = solver;
  sim::Simulator sim(scene);
  VectorX ctrl = VectorX::Zero(static_cast<Eigen::Index>(scene.actuators.size()));
  if (c.go2) ctrl = sim::Scene(scene).apply_keyframe("home");
  Result& r = g_results[std::string(c.name) + "/" + contact::solver_type_name(solver)];
  for (auto _ : state) {
    sim.reset();
    sim.controls() = ctrl;
    const double t0 = thread_seconds();
    for (int k = 0; k < g_steps; ++k)
      if (sim.step() != sim::StepStatus::Running) break;
    const double t = thread_seconds() - t0;
    state.SetIterationTime(t);
    r.rates.push_back(static_cast<double>(sim.steps()) / t);  // the steps done (a stopped run is marked below)
    r.contacts.push_back(static_cast<double>(sim.total_contacts()) / std::max<long>(1, sim.steps()));
    if (sim.status() != sim::StepStatus::Running) r.status = sim.status_message();
  }
  state.counters["steps_per_s"] = median(r.rates);
  state.counters["contacts"] = median(r.contacts);
}

void BM_Mujoco(benchmark::State& state, const SceneCase& c) {
  char err[1000] = "";
  mjModel* m = mj_loadXML(c.path.c_str(), nullptr, err, sizeof err);
  if (!m) {
    state.SkipWithError(err);
    return;
  }
  mjData* d = mj_makeData(m);
  const int key = c.go2 ? mj_name2id(m, mjOBJ_KEY, "home") : -1;
  Result& r = g_results[std::string(c.name) + "/mujoco"];
  for (auto _ : state) {
    if (key >= 0) mj_resetDataKeyframe(m, d, key);
    else mj_resetData(m, d);
    long contacts = 0;
    const double t0 = thread_seconds();
    for (int k = 0; k < g_steps; ++k) {
      if (c.go2)
        for (int u = 0; u < m->nu; ++u) {
          const int j = m->actuator_trnid[2 * u];
          const double target = m->key_ctrl[key * m->nu + u];
          const double tau = kKp * (target - d->qpos[m->jnt_qposadr[j]]) - kKd * d->qvel[m->jnt_dofadr[j]];
          d->ctrl[u] = std::clamp(tau, m->actuator_ctrlrange[2 * u], m->actuator_ctrlrange[2 * u + 1]);
        }
      mj_step(m, d);
      contacts += d->ncon;
    }
    const double t = thread_seconds() - t0;
    state.SetIterationTime(t);
    r.rates.push_back(g_steps / t);
    r.contacts.push_back(static_cast<double>(contacts) / g_steps);
  }
  state.counters["steps_per_s"] = median(r.rates);
  state.counters["contacts"] = median(r.contacts);
  mj_deleteData(d);
  mj_deleteModel(m);
}

void print_table() {
  std::printf("\nthroughput, median thread-CPU steps/s over the repetitions (%d steps per run)\n", g_steps);
  std::printf("%-10s %12s %7s | %12s %7s %7s | %12s %7s %7s | %12s %7s %7s\n", "scene", "MuJoCo", "cont.", "convex",
              "ratio", "cont.", "pgs", "ratio", "cont.", "lemke", "ratio", "cont.");
  for (const SceneCase& c : kScenes) {
    const Result& mj = g_results[std::string(c.name) + "/mujoco"];
    const double ref = median(mj.rates);
    std::printf("%-10s %12.0f %7.2f", c.name, ref, median(mj.contacts));
    for (const char* s : {"convex", "pgs", "lemke"}) {
      const Result& r = g_results[std::string(c.name) + "/" + s];
      std::printf(" | %12.0f %7.2f %7.2f", median(r.rates), ref > 0 ? median(r.rates) / ref : 0.0, median(r.contacts));
    }
    std::printf("\n");
    for (const char* s : {"convex", "pgs", "lemke"}) {
      const Result& r = g_results[std::string(c.name) + "/" + s];
      if (r.status != "ok") std::printf("  %s %s: stopped: %s\n", c.name, s, r.status.c_str());
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (std::strncmp(argv[i], "--steps=", 8) == 0) g_steps = std::max(1, std::atoi(argv[i] + 8));
    else args.push_back(argv[i]);
  }
  int n = static_cast<int>(args.size());
  bool reps = false;
  for (char* a : args) reps |= std::strncmp(a, "--benchmark_repetitions", 23) == 0;
  static char five[] = "--benchmark_repetitions=5";
  if (!reps) args.push_back(five), ++n;
  benchmark::Initialize(&n, args.data());
  for (const SceneCase& c : kScenes) {
    benchmark::RegisterBenchmark((std::string("mujoco/") + c.name).c_str(), BM_Mujoco, c)
        ->UseManualTime()->Iterations(1)->Unit(benchmark::kMillisecond);
    for (contact::SolverType s : {contact::SolverType::Convex, contact::SolverType::PGS, contact::SolverType::Lemke})
      benchmark::RegisterBenchmark((std::string("sinew_") + contact::solver_type_name(s) + "/" + c.name).c_str(), BM_Sinew, c, s)
          ->UseManualTime()->Iterations(1)->Unit(benchmark::kMillisecond);
  }
  benchmark::RunSpecifiedBenchmarks();
  print_table();
  benchmark::Shutdown();
  return 0;
}
