// SPDX-License-Identifier: BSD-3-Clause
// Racing IK (LM with restarts against SQP); design in include/sinew/ik/race.hpp.
#include "sinew/ik/race.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "sinew/error.hpp"
#include "sinew/kinematics/jacobian.hpp"

namespace sinew {
namespace {

IkOptions lm_options(const RaceOptions& o) {
  IkOptions lm;
  lm.method = IkMethod::LevenbergMarquardt;
  lm.tolerance = o.tolerance;
  lm.time_budget = o.time_budget;
  lm.max_restarts = o.max_restarts;
  lm.seed = o.seed;
  return lm;
}

SqpIkOptions sqp_options(const RaceOptions& o) {
  SqpIkOptions s;
  s.tolerance = o.tolerance;
  s.time_budget = o.time_budget;
  s.max_restarts = o.max_restarts;
  s.seed = o.seed + 1;
  return s;
}

// Waiting loops yield: on a machine with few cores the other thread of the race may share this
// core, and a pure spin would take its time slice (seen: 200 us stalls on a 2-vCPU VM).
void cpu_relax() { std::this_thread::yield(); }

}  // namespace

RacingIkSolver::RacingIkSolver(const Model& model, const RaceOptions& options)
    : model_(model),
      options_(options),
      lm_(model, lm_options(options)),
      sqp_(model, sqp_options(options)),
      data_{Data(model), Data(model)},
      J_{MatrixX::Zero(6, model.nv), MatrixX::Zero(6, model.nv)},
      seed_(VectorX::Zero(model.nq)) {
  for (int i = 1; i < model.njoints(); ++i)
    if (model.joints[i].nv == 1) idx_v_.push_back(model.joints[i].idx_v);
  for (auto& J : Jc_) J = Matrix6X::Zero(6, static_cast<int>(idx_v_.size()));
  result_.q = VectorX::Zero(model.nq);
  lm_.set_stop_flag(&stop_);
  sqp_.set_stop_flag(&stop_);
  if (options_.threaded) thread_ = std::thread([this] { worker(); });
}

RacingIkSolver::~RacingIkSolver() {
  if (!thread_.joinable()) return;
  {
    std::lock_guard<std::mutex> lk(mutex_);
    quit_.store(true);
  }
  cv_.notify_all();
  thread_.join();
}

void RacingIkSolver::set_chain(int base_frame, int tip_frame) {
  lm_.set_chain(base_frame, tip_frame);
  sqp_.set_chain(base_frame, tip_frame);
  const auto& below_base = model_.supports[model_.frames[base_frame].parent_joint];
  idx_v_.clear();
  for (int j : model_.supports[model_.frames[tip_frame].parent_joint])
    if (std::find(below_base.begin(), below_base.end(), j) == below_base.end() && model_.joints[j].nv == 1)
      idx_v_.push_back(model_.joints[j].idx_v);
  for (auto& J : Jc_) J = Matrix6X::Zero(6, static_cast<int>(idx_v_.size()));
}

void RacingIkSolver::set_options(const RaceOptions& o) {
  const bool threaded = options_.threaded;
  options_ = o;
  options_.threaded = threaded;
  lm_.options() = lm_options(options_);
  sqp_.options() = sqp_options(options_);
}

double RacingIkSolver::elapsed() const noexcept {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

double RacingIkSolver::manipulability(int id, ConstVectorRef q) noexcept {
  compute_frame_jacobian(model_, data_[id], q, target_.frame, ReferenceFrame::Local, J_[id]);
  for (std::size_t k = 0; k < idx_v_.size(); ++k) Jc_[id].col(static_cast<int>(k)) = J_[id].col(idx_v_[k]);
  Matrix6 A;
  A.noalias() = Jc_[id] * Jc_[id].transpose();
  const Eigen::LLT<Matrix6> llt(A);
  return llt.info() == Eigen::Success ? llt.matrixLLT().diagonal().prod() : 0.0;  // sqrt(det A)
}

void RacingIkSolver::offer(int id, const IkResult& r) noexcept {
  const RaceMode mode = options_.mode;
  const double dist = (r.q - seed_).norm();
  const double w = mode == RaceMode::Manipulability ? manipulability(id, r.q) : 0.0;
  std::lock_guard<std::mutex> lk(mutex_);
  if (mode == RaceMode::Speed && result_.winner >= 0) return;  // lost: the caller may be reading result_
  ++result_.solutions;
  bool better = result_.winner < 0;
  if (!better && mode == RaceMode::Distance) better = dist < best_score_;
  if (!better && mode == RaceMode::Manipulability) better = w > best_score_;
  if (!better) return;
  result_.winner = id;
  result_.q = r.q;
  result_.error = r.error;
  result_.distance = dist;
  result_.manipulability = w;
  best_score_ = mode == RaceMode::Manipulability ? w : dist;
}

template <class S>
bool RacingIkSolver::advance(S& s, int id) noexcept {
  if (!s.step()) return false;
  const IkResult& r = s.result();
  if (r.status == IkStatus::Converged) {
    offer(id, r);
    if (options_.mode == RaceMode::Speed) {
      stop_.store(true, std::memory_order_relaxed);
      return true;
    }
  }
  // Distance / Manipulability: search again while the budget and the restarts last
  const bool restarts_left = options_.max_restarts < 0 || r.restarts < options_.max_restarts;
  if (r.status != IkStatus::Converged || !restarts_left || stop_.load(std::memory_order_relaxed) ||
      elapsed() > options_.time_budget)
    return true;
  s.restart();
  return false;
}

void RacingIkSolver::run_sqp() noexcept {
  if (stop_.load(std::memory_order_relaxed)) return;  // the LM won before this thread woke up
  sqp_.start(target_, seed_);
  while (!advance(sqp_, 1)) {
  }
}

void RacingIkSolver::worker() noexcept {
  int seen = 0;
  for (;;) {
    // spin briefly (a caller solving in a loop comes back soon), then park
    const auto t0 = std::chrono::steady_clock::now();
    while (job_.load(std::memory_order_acquire) == seen && !quit_.load(std::memory_order_relaxed) &&
           std::chrono::steady_clock::now() - t0 < std::chrono::microseconds(200))
      cpu_relax();
    if (job_.load(std::memory_order_acquire) == seen) {
      std::unique_lock<std::mutex> lk(mutex_);
      cv_.wait(lk, [&] { return quit_.load() || job_.load() != seen; });
    }
    if (quit_.load()) return;
    seen = job_.load(std::memory_order_acquire);
    run_sqp();
    done_job_.store(seen, std::memory_order_release);
  }
}

const RaceResult& RacingIkSolver::solve(const IkTarget& t, ConstVectorRef q_seed) noexcept {
  start_ = std::chrono::steady_clock::now();
  if (options_.threaded) {
    // the worker may still be ending the previous job (a Speed race returns as soon as it has won);
    // result_ is reset only after it is done, or its late offer would win this race
    while (done_job_.load(std::memory_order_acquire) != job_.load(std::memory_order_relaxed)) cpu_relax();
  }
  RaceResult& r = result_;
  r.winner = -1;
  r.solutions = 0;
  r.status = IkStatus::NotConverged;
  r.distance = r.manipulability = 0;
  if (q_seed.size() != model_.nq || t.mode != IkTarget::Mode::Pose) {
    r.status = IkStatus::InvalidTarget;
    r.q.setZero();
    return r;
  }
  target_ = t;
  seed_ = q_seed;
  stop_.store(false);
  if (options_.threaded) {
    const int job = job_.load() + 1;
    {
      std::lock_guard<std::mutex> lk(mutex_);
      job_.store(job, std::memory_order_release);
    }
    cv_.notify_one();
    lm_.start(target_, seed_);
    while (!advance(lm_, 0)) {
    }
    if (options_.mode == RaceMode::Speed && r.winner == 0) {
      // the LM won: the worker stops at its next iteration; do not wait for it
      stop_.store(true);
      r.status = IkStatus::Converged;
      r.lm_iterations = lm_.result().iterations;
      r.sqp_iterations = -1;  // still running
      r.seconds = elapsed();
      return r;
    }
    while (done_job_.load(std::memory_order_acquire) != job) cpu_relax();
  } else {  // interleaved: one iteration of each in turn
    lm_.start(target_, seed_);
    sqp_.start(target_, seed_);
    bool lm_done = false, sqp_done = false;
    while (!lm_done || !sqp_done) {
      if (!lm_done) lm_done = advance(lm_, 0);
      if (!sqp_done) sqp_done = advance(sqp_, 1);
      if (options_.mode == RaceMode::Speed && r.winner >= 0) break;
    }
  }
  const IkResult& a = lm_.result();
  const IkResult& b = sqp_.result();
  r.lm_iterations = a.iterations;
  r.sqp_iterations = b.iterations;
  if (r.winner >= 0) {  // (the SQP may not have run at all: its result is then stale)
    r.status = IkStatus::Converged;
  } else if (a.status == IkStatus::InvalidTarget || b.status == IkStatus::InvalidTarget) {
    r.status = IkStatus::InvalidTarget;
    r.q.setZero();
  } else {  // neither converged: the better of the two
    const IkResult& best = a.error <= b.error ? a : b;
    r.q = best.q;
    r.error = best.error;
    r.distance = (r.q - seed_).norm();
  }
  r.seconds = elapsed();
  return r;
}

}  // namespace sinew
