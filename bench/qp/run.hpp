// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// One benchmark run of a WBC QP sequence, as the reference solvers were measured (bench/README.md, QP):
// the sequence is solved `passes` times from tick 0 with a fresh solver; a tick's time is its
// minimum over the passes (steady_clock around solve() only; loading a tick is outside the
// timer); median and p99 over the ticks. Warm: tick k starts from tick k-1's working set (tick 0
// is cold). Cold: the working set is forgotten before every tick (the workspace is reused).
#include <vector>

#include "tools/wbcqp.hpp"

namespace sinew::qp::bench {

struct RunStats {
  double median_us = 0, p99_us = 0, max_us = 0;
  double mean_iterations = 0;
  int max_iterations = 0;
  int failures = 0;                 // status other than Solved, or residuals above 1e-9
  int refactored = 0;               // ticks that factored H (not hot-started)
  double max_primal_residual = 0;   // over the ticks that did not fail
  double max_dual_residual = 0;
  double max_rel_gap = 0;           // |f - f_best| / max(1, f_best) against the reference, if given
  std::vector<double> tick_us;
};

RunStats run_sequence(const Sequence& s, bool warm, int passes = 5, const Reference* ref = nullptr);

}  // namespace sinew::qp::bench
