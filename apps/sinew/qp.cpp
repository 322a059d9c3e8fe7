// `sinew qp FILE --tick K`: solve one tick of a WBC QP sequence file (.wbcqp, bench/qp/data/FORMAT.md).
// `sinew bench qp FILE`: time the whole sequence warm-started and cold (bench/qp/run.hpp).
#include <cstdio>
#include <iostream>

#include "cli.hpp"
#include "run.hpp"
#include "sinew/error.hpp"
#include "sinew/qp/solver.hpp"

namespace sinew::cli {

namespace {
struct QpArgs {
  std::string file;
  int tick = 0;
  int passes = 5;
  bool json = false;
};

nlohmann::json index_json(const Eigen::VectorXi& v) { return std::vector<int>(v.data(), v.data() + v.size()); }

void run_qp(const QpArgs& a) {
  const qp::bench::Sequence seq = qp::bench::load_sequence(a.file);
  qp::Problem p;
  const double c0 = seq.tick(a.tick, p);
  qp::Solver solver(seq.n, seq.m_eq, seq.m_in);
  qp::Result r(seq.n, seq.m_eq, seq.m_in);
  solver.solve(p, r);
  if (a.json) {
    const nlohmann::json out = {{"file", a.file}, {"tick", a.tick}, {"status", qp::to_string(r.status)},
                                {"x", vector_json(r.x)}, {"objective", r.objective + c0},
                                {"iterations", r.iterations}, {"primal_residual", r.primal_residual},
                                {"dual_residual", r.dual_residual}, {"y", vector_json(r.y)}, {"z", vector_json(r.z)},
                                {"w", vector_json(r.w)}, {"active_in", index_json(r.active_in)},
                                {"active_bound", index_json(r.active_bound)}};
    std::cout << out.dump(2) << "\n";
    return;
  }
  std::cout << a.file << " tick " << a.tick << " (n " << seq.n << ", m_eq " << seq.m_eq << ", m_in " << seq.m_in << ")\n"
            << "  status           " << qp::to_string(r.status) << "\n"
            << "  objective        " << fmt(r.objective + c0, 10) << "\n"
            << "  iterations       " << r.iterations << "\n"
            << "  primal residual  " << fmt(r.primal_residual, 3) << "\n"
            << "  dual residual    " << fmt(r.dual_residual, 3) << "\n"
            << "  active rows      " << r.active_in.cwiseAbs().sum() << " of " << seq.m_in << ", active bounds "
            << r.active_bound.cwiseAbs().sum() << "\n  x               ";
  for (Eigen::Index i = 0; i < r.x.size(); ++i) std::cout << " " << fmt(r.x[i], 6);
  std::cout << "\n";
}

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
    return;
  }
  std::cout << "QP sequence " << a.file << " (n " << seq.n << ", m_eq " << seq.m_eq << ", m_in " << seq.m_in << ", "
            << seq.n_ticks << " ticks; per tick the minimum of " << a.passes << " passes)\n\n";
  std::printf("  %-5s %10s %10s %16s %9s %20s %18s\n", "start", "median_us", "p99_us", "mean_iterations", "failures",
              "max_primal_residual", "max_dual_residual");
  for (const auto* s : {&warm, &cold})
    std::printf("  %-5s %10.1f %10.1f %16.2f %9d %20.2e %18.2e\n", s == &warm ? "warm" : "cold", s->median_us, s->p99_us,
                s->mean_iterations, s->failures, s->max_primal_residual, s->max_dual_residual);
}
}  // namespace

namespace {
// A subcommand taking a sequence file and --json.
CLI::App* file_command(CLI::App& parent, const char* name, const char* help, QpArgs& args) {
  CLI::App* cmd = parent.add_subcommand(name, help);
  cmd->add_option("file", args.file, "sequence file (WBCQP001)")->required()->check(CLI::ExistingFile);
  cmd->add_flag("--json", args.json, "print JSON");
  return cmd;
}
}  // namespace

void setup_qp(CLI::App& app) {
  auto args = std::make_shared<QpArgs>();
  CLI::App* cmd = file_command(app, "qp", "solve one tick of a WBC QP sequence file (.wbcqp)", *args);
  cmd->add_option("--tick", args->tick, "tick to solve (from 0)")->check(CLI::NonNegativeNumber);
  cmd->callback([args] { run_qp(*args); });
}

void add_bench_qp(CLI::App& bench) {
  auto args = std::make_shared<QpArgs>();
  CLI::App* cmd = file_command(bench, "qp", "QP solver on a WBC sequence file: warm and cold, median and p99", *args);
  cmd->add_option("--passes", args->passes, "passes over the sequence (per tick: the fastest)")->check(CLI::PositiveNumber);
  cmd->callback([args] { run_bench_qp(*args); });
}

}  // namespace sinew::cli
