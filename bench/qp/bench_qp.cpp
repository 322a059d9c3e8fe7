// SPDX-License-Identifier: BSD-3-Clause
// bench_qp: sinew's QP solver on the WBC sequences (bench/qp/data), warm-started tick after tick
// and cold. Google Benchmark times whole sequences; the table printed first follows the anchors'
// method (per tick, minimum over 5 passes; median and p99 over the 500 ticks) and
// sets the anchors' medians beside sinew's. Build with -DSINEW_NATIVE=ON.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <string>

#include "run.hpp"
#include "sinew/qp/solver.hpp"

using namespace sinew::qp;

namespace {
struct Anchor {
  const char* name;
  double fastest_us;     // fastest anchor median (reference run on a 2-vCPU AMD EPYC)
  const char* fastest;
};
const Anchor kAnchors[] = {{"A_double", 107.5, "ProxQP warm (1e-5)"},
                           {"B_single", 73.0, "ProxQP warm (1e-5)"},
                           {"C_arm", 7.0, "eiquadprog cold"},
                           {"D_double_pt", 123.8, "ProxQP warm (1e-5)"}};

std::string data_file(const char* name) { return std::string(SINEW_QP_DATA_DIR) + "/" + name + ".wbcqp"; }

void BM_Sequence(benchmark::State& state, const char* name, bool warm) {
  const bench::Sequence seq = bench::load_sequence(data_file(name));
  std::vector<Problem> ticks(static_cast<std::size_t>(seq.n_ticks));
  for (int k = 0; k < seq.n_ticks; ++k) seq.tick(k, ticks[static_cast<std::size_t>(k)]);
  Solver solver(seq.n, seq.m_eq, seq.m_in);
  solver.settings.warm_start = warm;
  Result r(seq.n, seq.m_eq, seq.m_in);
  for (auto _ : state) {
    solver.reset();
    for (const Problem& p : ticks) benchmark::DoNotOptimize(solver.solve(p, r));
  }
  state.counters["s_per_tick"] = benchmark::Counter(static_cast<double>(state.iterations()) * seq.n_ticks,
                                                     benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
}  // namespace

int main(int argc, char** argv) {
  std::printf("%-12s %-5s %9s %9s %9s %8s %6s %6s %9s %9s | %9s %-20s %7s\n", "sequence", "start", "median_us", "p99_us",
              "max_us", "mean_it", "refact", "fails", "max_prim", "max_dual", "anchor_us", "fastest anchor", "ratio");
  for (const Anchor& a : kAnchors) {
    const bench::Sequence seq = bench::load_sequence(data_file(a.name));
    const bench::Reference ref = bench::load_reference(std::string(SINEW_QP_DATA_DIR) + "/ref/" + a.name + ".ref", seq.n);
    for (bool warm : {true, false}) {
      const bench::RunStats st = bench::run_sequence(seq, warm, 5, &ref);
      std::printf("%-12s %-5s %9.1f %9.1f %9.1f %8.2f %6d %6d %9.1e %9.1e | %9.1f %-20s %7.2f\n", a.name, warm ? "warm" : "cold",
                  st.median_us, st.p99_us, st.max_us, st.mean_iterations, st.refactored, st.failures, st.max_primal_residual,
                  st.max_dual_residual, a.fastest_us, a.fastest, st.median_us / a.fastest_us);
    }
  }
  std::printf("(ratio: sinew median / fastest anchor median; target <= 0.5 warm. Anchors measured on an AMD EPYC, see README)\n\n");
  for (const Anchor& a : kAnchors)
    for (bool warm : {true, false})
      benchmark::RegisterBenchmark((std::string("qp/") + a.name + (warm ? "/warm" : "/cold")).c_str(), BM_Sequence, a.name, warm)
          ->Unit(benchmark::kMillisecond);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
}
