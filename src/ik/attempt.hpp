#pragma once
// Attempt bookkeeping shared by the iterative IK solvers (numerical.cpp, sqp.cpp): an attempt
// ends at its iteration limit, when it stalls (the cost did not drop by 1e-3 relative over the
// last 10 iterations), when the time budget is spent (read every 8 iterations) or when the stop
// flag is set; the solve then restarts from a random configuration if restarts are on, none of
// time, stop or the restart cap forbids it.
#include <atomic>

namespace sinew::ik_detail {

struct AttemptEnd {
  bool over = false, out_of_time = false, stop = false;
};

/// After iteration `it` (already counted) of an attempt with cost `cost`.
template <class Elapsed>
AttemptEnd end_of_iteration(int it, double cost, double& last_check, int max_iterations, const std::atomic<bool>* stop,
                            double budget, Elapsed elapsed) {
  AttemptEnd e;
  e.over = it >= max_iterations;
  if (it % 10 == 0) {
    if (cost > (1.0 - 1e-3) * last_check) e.over = true;  // stalled
    last_check = cost;
  }
  e.stop = stop && stop->load(std::memory_order_relaxed);
  e.out_of_time = (it & 7) == 0 && elapsed() > budget;
  e.over = e.over || e.stop || e.out_of_time;
  return e;
}

/// Whether an attempt that ended without converging may be followed by a restart.
inline bool restart_allowed(const AttemptEnd& e, bool random_restarts, int restarts, int max_restarts, bool past_budget) {
  return !e.stop && random_restarts && !e.out_of_time && !past_budget && (max_restarts < 0 || restarts < max_restarts);
}

}  // namespace sinew::ik_detail
