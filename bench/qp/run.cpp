// SPDX-License-Identifier: BSD-3-Clause
#include "run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "sinew/qp/solver.hpp"

namespace sinew::qp::bench {

namespace {
double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  const std::size_t i = static_cast<std::size_t>(std::ceil(p * static_cast<double>(v.size()))) - 1;
  return v[std::min(i, v.size() - 1)];
}
}  // namespace

RunStats run_sequence(const Sequence& s, bool warm, int passes, const Reference* ref) {
  RunStats st;
  st.tick_us.assign(static_cast<std::size_t>(s.n_ticks), 1e300);
  std::vector<Problem> ticks(static_cast<std::size_t>(s.n_ticks));
  std::vector<double> c0(ticks.size());
  for (int k = 0; k < s.n_ticks; ++k) c0[static_cast<std::size_t>(k)] = s.tick(k, ticks[static_cast<std::size_t>(k)]);
  Result r(s.n, s.m_eq, s.m_in);
  long total_iterations = 0;
  for (int pass = 0; pass < passes; ++pass) {
    Solver solver(s.n, s.m_eq, s.m_in);
    solver.settings.warm_start = warm;
    for (int k = 0; k < s.n_ticks; ++k) {
      const Problem& p = ticks[static_cast<std::size_t>(k)];
      const auto t0 = std::chrono::steady_clock::now();
      solver.solve(p, r);
      const auto t1 = std::chrono::steady_clock::now();
      double& best = st.tick_us[static_cast<std::size_t>(k)];
      best = std::min(best, std::chrono::duration<double, std::micro>(t1 - t0).count());
      if (pass > 0) continue;
      total_iterations += r.iterations;
      st.refactored += r.refinements < 0;
      st.max_iterations = std::max(st.max_iterations, r.iterations);
      if (r.status != SolveStatus::Solved || !(r.primal_residual <= 1e-9) || !(r.dual_residual <= 1e-9)) {
        ++st.failures;
        continue;
      }
      st.max_primal_residual = std::max(st.max_primal_residual, r.primal_residual);
      st.max_dual_residual = std::max(st.max_dual_residual, r.dual_residual);
      if (ref && std::isfinite(ref->f_best[static_cast<std::size_t>(k)])) {
        const double fb = ref->f_best[static_cast<std::size_t>(k)];
        st.max_rel_gap = std::max(st.max_rel_gap, std::abs(r.objective + c0[static_cast<std::size_t>(k)] - fb) / std::max(1.0, std::abs(fb)));
      }
    }
  }
  st.mean_iterations = static_cast<double>(total_iterations) / s.n_ticks;
  st.median_us = percentile(st.tick_us, 0.5);
  st.p99_us = percentile(st.tick_us, 0.99);
  st.max_us = *std::max_element(st.tick_us.begin(), st.tick_us.end());
  return st;
}

}  // namespace sinew::qp::bench
