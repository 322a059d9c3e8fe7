// SPDX-License-Identifier: BSD-3-Clause
// Contact-solver benchmark: solve() of one fixed assembled problem, the last step of the 10-box
// pile after 2 s (40 contacts, 60 dofs, ten trees coupled by box-box contacts), for each solver at
// its defaults (Lemke with Pyramid4), from lambda = 0 (cold) and, for the convex solver, also from
// the solution itself (warm: the cost of the checks when the warm start is exact, as at rest).
// Times the solve only (assemble is part of bench_sim's steps).
//   bench_contact_solver [Google Benchmark flags]
#include <benchmark/benchmark.h>

#include <cstdio>
#include <string>

#include "sinew/contact/problem.hpp"
#include "sinew/sim/mjcf.hpp"
#include "sinew/sim/simulator.hpp"

namespace {

using namespace sinew;

struct Problem {
  sim::Simulator sim;
  contact::SolverWorkspace ws;
  VectorX warm;
  explicit Problem(sim::Scene s) : sim(std::move(s)), ws(sim.model(), 64) {
    sim.run(2.0);
    ws = sim.contact_workspace();  // the last step's problem, with the simulator's Data as assembled
    warm = ws.lambda;              // the solution: restart from it, as a warm start would
  }
};

Problem& pile() {
  static Problem p(sim::load_mjcf(std::string(SINEW_MODELS_DIR) + "/scenes/pile10.xml"));
  return p;
}

void BM_Solve(benchmark::State& state, contact::SolverType type, bool warm) {
  Problem& p = pile();
  contact::SolverOptions o;
  o.type = type;
  if (type == contact::SolverType::Lemke) o.cone = contact::ConeType::Pyramid4;
  contact::SolveStatus st = contact::SolveStatus::Converged;
  for (auto _ : state) {
    if (warm)
      p.ws.lambda = p.warm;
    else
      p.ws.lambda.setZero();
    st = contact::solve(p.sim.model(), p.sim.data(), o, p.ws);
    benchmark::DoNotOptimize(p.ws.dv.data());
  }
  state.counters["contacts"] = p.ws.nc;
  state.counters["iterations"] = p.ws.iterations;
  state.SetLabel(contact::to_string(st));
}

BENCHMARK_CAPTURE(BM_Solve, convex_cold, contact::SolverType::Convex, false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Solve, convex_warm, contact::SolverType::Convex, true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Solve, pgs_cold, contact::SolverType::PGS, false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Solve, lemke, contact::SolverType::Lemke, false)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
