// Collision detection on the 10-box pile (models/scenes/pile10.xml, SCENARIOS.md 5b): sinew's
// CollisionWorld::detect against MuJoCo's mj_collision on the same poses, in the same run, at two
// moments of MuJoCo's own trajectory (boxes still tumbling at 0.3 s, the resting pile at 5 s).
// Both are timed after the kinematics (sinew: forward_kinematics; MuJoCo: mj_kinematics), so only
// broad phase, narrow phase and contact assembly are compared. Prints the ratio.
//   bench_collision [Google Benchmark flags]
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "sinew/contact/collision.hpp"
#include "sinew/kinematics/forward.hpp"
#include "sinew/sim/mjcf.hpp"
#include "sinew/sim/mujoco_state.hpp"

namespace {

using namespace sinew;

const std::string kScene = std::string(SINEW_MODELS_DIR) + "/scenes/pile10.xml";

struct Moment {
  const char* name;
  int steps;  // MuJoCo steps from the initial state
};
const Moment kMoments[] = {{"tumbling_0.3s", 300}, {"resting_5s", 5000}};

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
  char err[1000] = "";
  mjModel* m = mj_loadXML(kScene.c_str(), nullptr, err, sizeof err);
  if (!m) {
    std::fprintf(stderr, "bench_collision: %s: %s\n", kScene.c_str(), err);
    return 1;
  }
  mjData* d = mj_makeData(m);
  const sim::Scene scene = sim::load_mjcf(kScene);
  contact::CollisionWorld world(scene.model, scene.geoms, scene.meshes, 256, scene.filter_parent);
  for (const auto& [a, b] : scene.excluded_bodies) world.exclude_body_pair(a, b);
  Data data(scene.model);
  std::vector<contact::ContactPoint> out(256);
  std::vector<VectorX> qs;
  std::vector<mjData*> states;
  int done = 0;
  for (const Moment& mo : kMoments) {
    for (; done < mo.steps; ++done) mj_step(m, d);
    mjData* copy = mj_copyData(nullptr, m, d);
    mj_kinematics(m, copy);
    states.push_back(copy);
    VectorX q(scene.model.nq);
    sim::q_from_mujoco(scene.model, d->qpos, q);
    qs.push_back(q);
  }
  for (std::size_t k = 0; k < states.size(); ++k) {
    const std::string tag = kMoments[k].name;
    mjData* st = states[k];
    benchmark::RegisterBenchmark(("sinew_detect/" + tag).c_str(), [&, k](benchmark::State& s) {
      forward_kinematics(scene.model, data, qs[k]);
      int n = 0;
      for (auto _ : s) {
        n = world.detect(scene.model, data, out);
        benchmark::DoNotOptimize(n);
      }
      s.counters["contacts"] = n;
    });
    benchmark::RegisterBenchmark(("mujoco_collision/" + tag).c_str(), [m, st](benchmark::State& s) {
      for (auto _ : s) {
        mj_collision(m, st);
        benchmark::DoNotOptimize(st->ncon);
      }
      s.counters["contacts"] = st->ncon;
    });
  }
  Reporter rep;
  benchmark::RunSpecifiedBenchmarks(&rep);
  std::printf("\n%-16s %12s %12s %14s\n", "pile10", "sinew ns", "MuJoCo ns", "MuJoCo/sinew");
  for (const Moment& mo : kMoments) {
    const std::string tag = mo.name;
    const auto a = rep.ns.find("sinew_detect/" + tag), b = rep.ns.find("mujoco_collision/" + tag);
    if (a == rep.ns.end() || b == rep.ns.end()) continue;
    std::printf("%-16s %12.0f %12.0f %14.2f\n", mo.name, a->second, b->second, b->second / a->second);
  }
  for (mjData* st : states) mj_deleteData(st);
  mj_deleteData(d);
  mj_deleteModel(m);
  return 0;
}
