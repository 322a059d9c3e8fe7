// SPDX-License-Identifier: BSD-3-Clause
// Collision detection on the throughput scenes (scenario 5 of docs/testing.md): sinew's CollisionWorld::detect
// against MuJoCo's mj_collision on the same poses, in the same run, at moments of MuJoCo's own
// trajectory: the 10-box pile (models/scenes/pile10.xml) still tumbling at 0.3 s and at rest at 5 s,
// the humanoid (Debian's libmujoco-samples, when installed) lying at 5 s, the Go2 (collision-only
// copy) from its home keyframe, falling unactuated for 0.2 s.
// Both are timed after the kinematics (sinew: forward_kinematics; MuJoCo: mj_kinematics), so only
// broad phase, narrow phase and contact assembly are compared. Prints the ratio.
//   bench_collision [Google Benchmark flags]
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "sinew/contact/collision.hpp"
#include "sinew/kinematics/forward.hpp"
#include "sinew/sim/mjcf.hpp"
#include "sinew/sim/mujoco_state.hpp"

namespace {

using namespace sinew;

struct Moment {
  std::string name, path;
  bool keyframe;  // start from keyframe 0
  int steps;      // MuJoCo steps from the initial state
};
const std::string kScenes = std::string(SINEW_MODELS_DIR) + "/scenes/";
const Moment kMoments[] = {{"pile10_tumbling", kScenes + "pile10.xml", false, 300},
                           {"pile10_resting", kScenes + "pile10.xml", false, 5000},
                           {"humanoid_lying", "/usr/share/mujoco/model/humanoid/humanoid.xml", false, 1000},
                           {"go2_home", kScenes + "go2_collision.xml", true, 100}};

// One scene in both libraries at one moment.
struct Case {
  std::string name;
  mjModel* m = nullptr;
  mjData* d = nullptr;
  sim::Scene scene;
  std::unique_ptr<contact::CollisionWorld> world;
  std::unique_ptr<Data> data;
};

struct Reporter : benchmark::ConsoleReporter {
  std::map<std::string, double> ns;
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs)  // the median of repetitions when there are some, else the one run
      if (r.run_type == Run::RT_Iteration || r.aggregate_name == "median") ns[r.run_name.str()] = r.GetAdjustedRealTime();
    ConsoleReporter::ReportRuns(runs);
  }
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  std::vector<std::unique_ptr<Case>> cases;
  for (const Moment& mo : kMoments) {
    char err[1000] = "";
    mjModel* m = mj_loadXML(mo.path.c_str(), nullptr, err, sizeof err);
    if (!m) {
      std::fprintf(stderr, "bench_collision: %s skipped: %s\n", mo.path.c_str(), err);
      continue;
    }
    auto c = std::make_unique<Case>();
    c->name = mo.name, c->m = m, c->d = mj_makeData(m);
    if (mo.keyframe) mj_resetDataKeyframe(m, c->d, 0);
    for (int k = 0; k < mo.steps; ++k) mj_step(m, c->d);
    mj_kinematics(m, c->d);
    c->scene = sim::load_mjcf(mo.path);
    c->world = std::make_unique<contact::CollisionWorld>(c->scene.model, c->scene.geoms, c->scene.meshes, 256, c->scene.filter_parent);
    for (const auto& [a, b] : c->scene.excluded_bodies) c->world->exclude_body_pair(a, b);
    c->data = std::make_unique<Data>(c->scene.model);
    VectorX q(c->scene.model.nq);
    sim::q_from_mujoco(c->scene.model, c->d->qpos, q);
    forward_kinematics(c->scene.model, *c->data, q);
    cases.push_back(std::move(c));
  }
  std::vector<contact::ContactPoint> out(256);
  for (const auto& cp : cases) {
    Case* c = cp.get();
    benchmark::RegisterBenchmark(("sinew_detect/" + c->name).c_str(), [c, &out](benchmark::State& s) {
      int n = 0;
      for (auto _ : s) {
        n = c->world->detect(c->scene.model, *c->data, out);
        benchmark::DoNotOptimize(n);
      }
      s.counters["contacts"] = n;
    });
    benchmark::RegisterBenchmark(("mujoco_collision/" + c->name).c_str(), [c](benchmark::State& s) {
      for (auto _ : s) {
        mj_collision(c->m, c->d);
        benchmark::DoNotOptimize(c->d->ncon);
      }
      s.counters["contacts"] = c->d->ncon;
    });
  }
  Reporter rep;
  benchmark::RunSpecifiedBenchmarks(&rep);
  std::printf("\n%-18s %10s %10s %14s\n", "scene", "sinew ns", "MuJoCo ns", "MuJoCo/sinew");
  for (const auto& c : cases) {
    const auto a = rep.ns.find("sinew_detect/" + c->name), b = rep.ns.find("mujoco_collision/" + c->name);
    if (a == rep.ns.end() || b == rep.ns.end()) continue;
    std::printf("%-18s %10.0f %10.0f %14.2f\n", c->name.c_str(), a->second, b->second, b->second / a->second);
  }
  for (const auto& c : cases) mj_deleteData(c->d), mj_deleteModel(c->m);
  return 0;
}
