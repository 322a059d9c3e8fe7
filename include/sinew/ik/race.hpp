// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Racing IK in the spirit of TRAC-IK (Beeson and Ames 2015): two different solvers on the same
// target, the first to converge wins.
//
// Why these two: the Levenberg-Marquardt of numerical.hpp (random restarts) is fast when the
// answer is away from the joint limits but stops at a limit it runs into (projection); the SQP of
// sqp.hpp (min |q - q_seed|^2 s.t. the pose, bounds inside each QP step) slides along the limits
// and minimises the distance to the seed, at a higher cost per iteration. Their failures are
// largely disjoint, so running both costs little wall time and fixes most of either's misses.
//
// Threading. The constructor starts one worker thread that runs the SQP; the calling thread runs
// the LM. solve() does not create threads or allocate: it publishes the job through an atomic
// counter (the worker polls for 200 us after a job, yielding, then parks on a condition
// variable), runs its own solver and, unless the LM won a Speed race, waits for the worker (when
// it won, the worker is told to stop and the next solve() waits for it instead; a late worker
// leaves the answer alone). Stopping: a shared std::atomic<bool> that both solvers
// read every iteration (set_stop_flag); the first converged solution sets it in Speed mode, and
// the time budget ends both in the other modes. The answer is copied under a mutex.
// Modes:
//  - Speed: the first converged solution.
//  - Distance: both solvers keep solving from random restarts for the whole budget (or until
//    their max_restarts); the converged solution closest to the seed (Euclidean in q) is returned.
//  - Manipulability: the same, keeping the one with the largest w = sqrt(det(J J^T)) (the
//    chain's LOCAL frame Jacobian).
// Determinism: with threads, which solver wins depends on timing; the interleaved variant
// (RaceOptions::threaded = false: one iteration of LM, then one of SQP, on the calling thread)
// is deterministic when the solvers are bounded by max_restarts rather than by time.
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "sinew/ik/numerical.hpp"
#include "sinew/ik/sqp.hpp"

namespace sinew {

enum class RaceMode : std::uint8_t { Speed, Distance, Manipulability };

struct RaceOptions {
  RaceMode mode = RaceMode::Speed;
  double tolerance = 1e-5;     ///< per pose component
  double time_budget = 5e-3;   ///< seconds
  bool threaded = true;        ///< false: the single-thread interleaved variant
  int max_restarts = -1;       ///< per solver; -1: bounded by the time budget only
  std::uint64_t seed = 42;     ///< restarts' random configurations (LM: seed, SQP: seed + 1)
};

struct RaceResult {
  IkStatus status = IkStatus::NotConverged;
  VectorX q;                  ///< the answer (or the best configuration found)
  double error = 0;           ///< max |e_i| at q
  int winner = -1;            ///< 0: LM, 1: SQP, -1: neither converged
  int solutions = 0;          ///< converged solutions seen (Distance / Manipulability keep searching)
  double distance = 0;        ///< |q - seed|
  double manipulability = 0;  ///< w at q (Manipulability mode)
  int lm_iterations = 0, sqp_iterations = 0;  ///< sqp_iterations -1: the LM won and the SQP was still running
  double seconds = 0;
};

class RacingIkSolver {
 public:
  explicit RacingIkSolver(const Model& model, const RaceOptions& options = {});
  ~RacingIkSolver();
  RacingIkSolver(const RacingIkSolver&) = delete;
  RacingIkSolver& operator=(const RacingIkSolver&) = delete;

  /// Pose targets only. noexcept, no allocation, no thread creation.
  const RaceResult& solve(const IkTarget& target, ConstVectorRef q_seed) noexcept;
  /// Only the joints between the frames move (both solvers). Throws ArgumentError.
  void set_chain(int base_frame, int tip_frame);
  const RaceOptions& options() const { return options_; }
  /// Changes the options (not the threading, fixed at construction).
  void set_options(const RaceOptions& options);
  const Model& model() const { return model_; }

 private:
  template <class S> bool advance(S& solver, int id) noexcept;  // one iteration; true when this solver is done
  void offer(int id, const IkResult& r) noexcept;
  double manipulability(int id, ConstVectorRef q) noexcept;
  void run_sqp() noexcept;
  void worker() noexcept;
  double elapsed() const noexcept;

  const Model& model_;
  RaceOptions options_;
  IkSolver lm_;
  SqpIkSolver sqp_;
  std::vector<int> idx_v_;       // chain dofs (manipulability)
  Data data_[2];                 // per solver thread
  MatrixX J_[2];
  Matrix6X Jc_[2];
  IkTarget target_;
  VectorX seed_;
  RaceResult result_;
  double best_score_ = 0;
  std::chrono::steady_clock::time_point start_;
  std::atomic<bool> stop_{false};
  std::mutex mutex_;             // guards result_ while both run
  std::condition_variable cv_;
  std::atomic<int> job_{0}, done_job_{0};
  std::atomic<bool> quit_{false};
  std::thread thread_;
};

}  // namespace sinew
