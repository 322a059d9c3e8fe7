// SPDX-License-Identifier: BSD-3-Clause
// `sinew bench qp FILE`: time a WBC QP sequence file warm-started and cold (bench/qp/run.hpp).
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "cli.hpp"
#include "run.hpp"

namespace sinew::cli {

namespace {
struct QpArgs {
  std::string file;
  int passes = 5;
  bool json = false;
};

nlohmann::json stats_json(const qp::bench::RunStats& s) {
  return {{"median_us", s.median_us},         {"p99_us", s.p99_us},
          {"max_us", s.max_us},               {"mean_iterations", s.mean_iterations},
          {"max_iterations", s.max_iterations}, {"failures", s.failures}, {"refactored_ticks", s.refactored},
          {"max_primal_residual", s.max_primal_residual}, {"max_dual_residual", s.max_dual_residual}};
}

void run_bench_qp(const QpArgs& a) {
  const qp::bench::Sequence seq = qp::bench::load_sequence(a.file);
  const qp::bench::RunStats warm = qp::bench::run_sequence(seq, true, a.passes);
  const qp::bench::RunStats cold = qp::bench::run_sequence(seq, false, a.passes);
  if (a.json) {
    const nlohmann::json out = {{"file", a.file}, {"n", seq.n}, {"m_eq", seq.m_eq}, {"m_in", seq.m_in},
                                {"ticks", seq.n_ticks}, {"passes", a.passes}, {"warm", stats_json(warm)},
                                {"cold", stats_json(cold)}};
    std::cout << out.dump(2) << "\n";
  } else {
    std::cout << "QP sequence " << a.file << " (n " << seq.n << ", m_eq " << seq.m_eq << ", m_in " << seq.m_in << ", "
              << seq.n_ticks << " ticks; per tick the minimum of " << a.passes << " passes)\n\n";
    std::printf("  %-5s %10s %10s %16s %9s %20s %18s\n", "start", "median_us", "p99_us", "mean_iterations", "failures",
                "max_primal_residual", "max_dual_residual");
    for (const auto* s : {&warm, &cold})
      std::printf("  %-5s %10.1f %10.1f %16.2f %9d %20.2e %18.2e\n", s == &warm ? "warm" : "cold", s->median_us, s->p99_us,
                  s->mean_iterations, s->failures, s->max_primal_residual, s->max_dual_residual);
  }
  // ticks that did not solve: the task ran and failed
  if (warm.failures > 0 || cold.failures > 0) {
    std::cout.flush();
    std::fprintf(stderr, "sinew: bench qp: %s: %d warm and %d cold ticks did not solve\n", a.file.c_str(), warm.failures,
                 cold.failures);
    std::exit(3);
  }
}
}  // namespace

void add_bench_qp(CLI::App& bench) {
  auto args = std::make_shared<QpArgs>();
  CLI::App* cmd = bench.add_subcommand("qp", "QP solver on a WBC sequence file: warm and cold, median and p99");
  cmd->add_option("file", args->file, "sequence file (WBCQP001)")->required()->check(CLI::ExistingFile);
  cmd->add_flag("--json", args->json, "print JSON");
  cmd->add_option("--passes", args->passes, "passes over the sequence (per tick: the fastest)")->check(CLI::PositiveNumber);
  cmd->callback([args] { run_bench_qp(*args); });
}

}  // namespace sinew::cli
