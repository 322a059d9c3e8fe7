// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The attempt lifecycle of the iterative IK solvers (IkSolver, SqpIkSolver): a solve is a series
// of attempts, the first from the seed, the next from random configurations. An attempt ends at
// its iteration limit, when it stalls (the cost did not drop by 1e-3 relative over the last 10
// iterations), when the time budget is spent (read every 8 iterations) or when the stop flag is
// set; the solve then restarts if restarts are on and none of time, stop or the restart cap
// forbids it. The best configuration of all attempts is the result. Each solver supplies its own
// iteration and its own restart configuration; this class keeps the bookkeeping.
#include <atomic>
#include <chrono>
#include <limits>

#include "sinew/model/configuration.hpp"

namespace sinew {

enum class IkStatus : std::uint8_t { Converged, NotConverged, InvalidTarget };
const char* to_string(IkStatus s);

struct IkResult {
  IkStatus status = IkStatus::NotConverged;
  VectorX q;            ///< the solution, or the best configuration found (within limits)
  double error = 0.0;   ///< max |e_i| at q
  int iterations = 0;   ///< over all attempts
  int restarts = 0;
  double seconds = 0.0;
};

/// The limits of a solve, common to the solvers' options.
struct IkAttemptLimits {
  double tolerance;     ///< max |e_i| of a solution
  int max_iterations;   ///< per attempt
  double time_budget;   ///< seconds for all attempts
  bool random_restarts;
  int max_restarts;     ///< -1: as many as the budget allows
};

class IkAttempts {
 public:
  enum class Next : std::uint8_t { Continue, Finished, Restart };

  /// A new solve: resets the result and the clock. With valid == false the solve ends at once
  /// with InvalidTarget (r.q zero).
  void start(IkResult& r, bool valid) noexcept {
    start_time_ = std::chrono::steady_clock::now();
    r.iterations = 0, r.restarts = 0, r.seconds = 0.0;
    r.status = IkStatus::NotConverged;
    r.error = std::numeric_limits<double>::infinity();
    done_ = false;
    if (!valid) {
      r.q.setZero();
      finish(r, IkStatus::InvalidTarget);
    }
  }
  /// An attempt begins at cost `cost`.
  void begin_attempt(double cost) noexcept { last_check_ = cost, it_ = 0; }
  /// Before a new attempt from a random configuration; false after an invalid target. After a
  /// finished solve it starts a new search (the result forgets its answer).
  bool restart(IkResult& r) noexcept {
    if (r.status == IkStatus::InvalidTarget) return false;
    if (done_) {
      done_ = false;
      r.status = IkStatus::NotConverged;
      r.error = std::numeric_limits<double>::infinity();
    }
    ++r.restarts;
    return true;
  }
  /// Keeps q as the result when its error is the best so far.
  void keep_if_best(IkResult& r, double error, ConstVectorRef q) noexcept {
    if (error < r.error) r.error = error, r.q = q;
  }
  bool finish(IkResult& r, IkStatus status) noexcept {
    r.status = status;
    r.seconds = elapsed();
    done_ = true;
    return true;
  }
  /// Called at the top of a solver's step: counts the iteration, keeps the best, and finishes
  /// when q already meets the tolerance. True when the solve is over.
  bool begin_step(IkResult& r, double error, ConstVectorRef q, const IkAttemptLimits& lim) noexcept {
    if (done_) return true;
    ++r.iterations;
    keep_if_best(r, error, q);
    return error < lim.tolerance && finish(r, IkStatus::Converged);
  }
  /// Called after a solver's iteration with the attempt's cost and the error at q: whether to go
  /// on, the solve is finished (converged or not), or a restart is due.
  Next end_step(IkResult& r, double cost, double error, ConstVectorRef q, const IkAttemptLimits& lim) noexcept {
    ++it_;
    bool over = it_ >= lim.max_iterations;
    if (it_ % 10 == 0) {
      if (cost > (1.0 - 1e-3) * last_check_) over = true;  // stalled
      last_check_ = cost;
    }
    const bool stop = stop_ && stop_->load(std::memory_order_relaxed);
    const bool out_of_time = (it_ & 7) == 0 && elapsed() > lim.time_budget;
    if (!(over || stop || out_of_time)) return Next::Continue;
    keep_if_best(r, error, q);
    if (r.error < lim.tolerance) return finish(r, IkStatus::Converged), Next::Finished;
    const bool may_restart = !stop && lim.random_restarts && !out_of_time && elapsed() <= lim.time_budget &&
                             (lim.max_restarts < 0 || r.restarts < lim.max_restarts);
    if (!may_restart) return finish(r, IkStatus::NotConverged), Next::Finished;
    return Next::Restart;
  }
  double elapsed() const noexcept {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time_).count();
  }
  bool done() const noexcept { return done_; }
  void set_stop_flag(const std::atomic<bool>* stop) noexcept { stop_ = stop; }

 private:
  std::chrono::steady_clock::time_point start_time_;
  double last_check_ = 0.0;
  int it_ = 0;
  bool done_ = true;
  const std::atomic<bool>* stop_ = nullptr;
};

}  // namespace sinew
