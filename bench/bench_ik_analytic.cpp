// SPDX-License-Identifier: BSD-3-Clause
// Google Benchmark of the closed-form 6R IK (every solution) against sinew's numerical LM on the
// same targets, in the same run: UR5 (models/ur5_robot.urdf, base_link to tool0) and a PUMA 560
// (Craig 2005, Table 3.4; lengths of Corke's mdl_puma560). 1000 targets by FK of configurations
// uniform within the limits (mt19937_64 seed 42); the LM starts from the middle of the limits with
// the TRAC-IK protocol's 1e-5 tolerance. IKFast (the reference class, under 1 us) is not on this
// machine, so the yardstick is the LM in the same binary. Prints the median per solve and the ratio.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <random>

#include "bench_models.hpp"
#include "sinew/ik/analytic6r.hpp"
#include "sinew/ik/numerical.hpp"
#include "sinew/kinematics/forward.hpp"
#include "sinew/model/dh.hpp"
#include "sinew/model/urdf.hpp"

namespace {

using namespace sinew;

struct Case {
  Model model;
  int tip = 0;
  std::vector<SE3> targets;
  VectorX mid;
  Analytic6RArm arm;
};

Model puma560() {
  auto row = [](double a, double alpha, double d) {
    DHRow r;
    r.a = a;
    r.alpha = alpha;
    r.d = d;
    r.limits.lower = -M_PI;
    r.limits.upper = M_PI;
    return r;
  };
  return build_dh({row(0, 0, 0), row(0, -M_PI / 2, 0), row(0.4318, 0, 0.15005), row(0.0203, -M_PI / 2, 0.4318),
                   row(0, M_PI / 2, 0), row(0, -M_PI / 2, 0)},
                  DHConvention::Modified, "puma560");
}

Case make_case(Model model, const std::string& tip) {
  Case c{std::move(model), 0, {}, {}, {}};
  c.tip = c.model.frame_id(tip);
  c.arm = *detect_analytic_6r(c.model, c.tip);
  c.mid = 0.5 * (c.model.lower_position_limit + c.model.upper_position_limit);
  std::mt19937_64 rng(42);
  Data d(c.model);
  for (int s = 0; s < 1000; ++s) {
    VectorX q(c.model.nq);
    for (int k = 0; k < c.model.nq; ++k)
      q[k] = std::uniform_real_distribution<double>(c.model.lower_position_limit[k], c.model.upper_position_limit[k])(rng);
    forward_kinematics(c.model, d, q);
    c.targets.push_back(update_frame_placement(c.model, d, c.tip));
  }
  return c;
}

const Case& ur5() {
  static const Case c = make_case(load_urdf(std::string(SINEW_MODELS_DIR) + "/ur5_robot.urdf"), "tool0");
  return c;
}
const Case& puma() {
  static const Case c = make_case(puma560(), "flange");
  return c;
}

void analytic(benchmark::State& state, const Case& c) {
  Analytic6RSolutions sol;
  std::size_t i = 0;
  long solutions = 0;
  for (auto _ : state) {
    analytic_6r_ik(c.arm, c.targets[i], c.mid, sol);
    benchmark::DoNotOptimize(sol.q[0]);
    solutions += sol.count;
    i = (i + 1) % c.targets.size();
  }
  state.counters["solutions"] = static_cast<double>(solutions) / static_cast<double>(state.iterations());
}

void numerical(benchmark::State& state, const Case& c) {
  IkSolver solver(c.model);
  IkTarget t;
  t.frame = c.tip;
  std::size_t i = 0;
  long ok = 0;
  for (auto _ : state) {
    t.pose = c.targets[i];
    ok += solver.solve(t, c.mid).status == IkStatus::Converged;
    i = (i + 1) % c.targets.size();
  }
  state.counters["success"] = static_cast<double>(ok) / static_cast<double>(state.iterations());
}

void BM_analytic_ur5(benchmark::State& s) { analytic(s, ur5()); }
void BM_lm_ur5(benchmark::State& s) { numerical(s, ur5()); }
void BM_analytic_puma560(benchmark::State& s) { analytic(s, puma()); }
void BM_lm_puma560(benchmark::State& s) { numerical(s, puma()); }

}  // namespace

#define IK_BENCH(f) BENCHMARK(f)->Unit(benchmark::kNanosecond)->Repetitions(7)->ReportAggregatesOnly(true)
IK_BENCH(BM_analytic_ur5);
IK_BENCH(BM_lm_ur5);
IK_BENCH(BM_analytic_puma560);
IK_BENCH(BM_lm_puma560);

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  sinew::bench::MedianCollector reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  auto& m = reporter.median_ns;
  std::printf("\nClosed-form 6R IK, every solution, against sinew LM on the same targets (median ns per solve):\n");
  for (const char* robot : {"ur5", "puma560"}) {
    const std::string a = std::string("BM_analytic_") + robot, l = std::string("BM_lm_") + robot;
    if (!m.count(a) || !m.count(l)) continue;
    std::printf("  %-8s analytic %8.0f ns   LM %8.0f ns   LM / analytic %6.1f   (target: analytic < 1000 ns)\n", robot,
                m[a], m[l], m[l] / m[a]);
  }
  return 0;
}
