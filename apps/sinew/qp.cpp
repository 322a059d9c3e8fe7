// SPDX-License-Identifier: BSD-3-Clause
// `sinew qp FILE --tick K`: solve one tick of a WBC QP sequence file (.wbcqp, bench/qp/data/FORMAT.md).
// Exit codes (docs/conventions.md): 1 when the file or the tick's problem is bad input (the
// solver's InvalidInput: one error line naming the tick and the defect), 3 when the problem is
// valid but does not solve (the report is printed, then one line naming the tick and the status).
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "cli.hpp"
#include "tools/wbcqp.hpp"
#include "sinew/error.hpp"
#include "sinew/qp/solver.hpp"

namespace sinew::cli {

namespace {
struct QpArgs {
  std::string file;
  int tick = 0;
  bool json = false;
};

nlohmann::json index_json(const Eigen::VectorXi& v) { return std::vector<int>(v.data(), v.data() + v.size()); }

int run_qp(const QpArgs& a) {
  const qp::bench::Sequence seq = qp::bench::load_sequence(a.file);
  qp::Problem p;
  const double c0 = seq.tick(a.tick, p);
  qp::Solver solver(seq.n, seq.m_eq, seq.m_in);
  qp::Result r(seq.n, seq.m_eq, seq.m_in);
  solver.solve(p, r);
  const std::string problem = a.file + " tick " + std::to_string(a.tick);
  if (r.status == qp::SolveStatus::InvalidInput)
    throw Error(problem + ": invalid_input: " + r.input.what +
                (r.input.index >= 0 ? " (index " + std::to_string(r.input.index) + ")" : std::string()));
  const auto verdict = [&] {
    if (r.status == qp::SolveStatus::Solved) return 0;
    std::cout.flush();
    std::cerr << "sinew: qp: " << problem << ": " << qp::to_string(r.status) << "\n";
    return 3;
  };
  if (a.json) {
    const nlohmann::json out = {{"file", a.file}, {"tick", a.tick}, {"status", qp::to_string(r.status)},
                                {"x", vector_json(r.x)}, {"objective", r.objective + c0},
                                {"iterations", r.iterations}, {"primal_residual", r.primal_residual},
                                {"dual_residual", r.dual_residual}, {"y", vector_json(r.y)}, {"z", vector_json(r.z)},
                                {"w", vector_json(r.w)}, {"active_in", index_json(r.active_in)},
                                {"active_bound", index_json(r.active_bound)}};
    std::cout << out.dump(2) << "\n";
    return verdict();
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
  return verdict();
}

}  // namespace

void setup_qp(CLI::App& app) {
  auto args = std::make_shared<QpArgs>();
  CLI::App* cmd = app.add_subcommand("qp", "solve one tick of a WBC QP sequence file (.wbcqp)");
  cmd->add_option("file", args->file, "sequence file (WBCQP001)")->required()->check(CLI::ExistingFile);
  cmd->add_flag("--json", args->json, "print JSON");
  cmd->add_option("--tick", args->tick, "tick to solve (from 0)")->check(CLI::NonNegativeNumber);
  cmd->callback([args] {
    if (const int code = run_qp(*args); code != 0) std::exit(code);
  });
}

}  // namespace sinew::cli
