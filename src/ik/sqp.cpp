// SPDX-License-Identifier: BSD-3-Clause
// SQP inverse kinematics on sinew::qp; equations in include/sinew/ik/sqp.hpp.
#include "sinew/ik/sqp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sinew/error.hpp"
#include "sinew/kinematics/forward.hpp"
#include "sinew/kinematics/jacobian.hpp"
#include "sinew/qp/solver.hpp"
#include "sinew/spatial/se3_lie.hpp"

namespace sinew {

struct SqpIkSolver::Qp {
  qp::Solver eq, pen;         // SQP step (6 equalities) and elastic step (bounds only)
  qp::Problem eq_p, pen_p;
  qp::Result eq_r, pen_r;
  explicit Qp(int n) : eq(n, 6, 0), pen(n, 0, 0), eq_p(n, 6, 0), pen_p(n, 0, 0), eq_r(n, 6, 0), pen_r(n, 0, 0) {}
};

SqpIkSolver::SqpIkSolver(const Model& model, const SqpIkOptions& options)
    : model_(model),
      options_(options),
      data_(model),
      J_(MatrixX::Zero(6, model.nv)),
      q_(VectorX::Zero(model.nq)),
      q_try_(VectorX::Zero(model.nq)),
      q_seed_(VectorX::Zero(model.nq)),
      rng_(options.seed) {
  std::vector<int> all;
  for (int i = 1; i < model.njoints(); ++i) all.push_back(i);
  set_dofs(all);
  result_.q = VectorX::Zero(model.nq);
}

SqpIkSolver::~SqpIkSolver() = default;

void SqpIkSolver::set_dofs(const std::vector<int>& joints) {
  idx_q_.clear();
  idx_v_.clear();
  for (int j : joints) {
    const JointModel& jm = model_.joints[j];
    if (jm.nq != 1 || jm.nv != 1) continue;  // multi-dof joints keep their seed values
    idx_q_.push_back(jm.idx_q);
    idx_v_.push_back(jm.idx_v);
  }
  n_ = static_cast<int>(idx_q_.size());
  if (n_ == 0) throw ArgumentError("SqpIkSolver: the chain has no 1-dof joint");
  Jc_ = Matrix6X::Zero(6, n_);
  p_ = VectorX::Zero(n_);
  qp_ = std::make_unique<Qp>(n_);
  qp_->eq.settings.max_iterations = 50;
  qp_->pen.settings.max_iterations = 50;
}

void SqpIkSolver::set_chain(int base_frame, int tip_frame) {
  if (base_frame < 0 || base_frame >= model_.nframes() || tip_frame < 0 || tip_frame >= model_.nframes())
    throw ArgumentError("set_chain: frame index out of range");
  const auto& below_base = model_.supports[model_.frames[base_frame].parent_joint];
  std::vector<int> chain;
  for (int j : model_.supports[model_.frames[tip_frame].parent_joint])
    if (std::find(below_base.begin(), below_base.end(), j) == below_base.end()) chain.push_back(j);
  set_dofs(chain);
}

double SqpIkSolver::evaluate(ConstVectorRef q, bool with_jacobian) noexcept {
  if (with_jacobian) compute_frame_jacobian(model_, data_, q, target_.frame, ReferenceFrame::Local, J_);
  else {
    forward_kinematics(model_, data_, q);
    update_frame_placement(model_, data_, target_.frame);
  }
  const Motion err = log6(target_.pose.actInv(data_.oMf[target_.frame]));
  e_ = err.vector();
  if (with_jacobian) {
    const Matrix6 Jl = Jr6_inv(err);
    for (int k = 0; k < n_; ++k) Jc_.col(k).noalias() = Jl * J_.col(idx_v_[k]);
  }
  return e_.squaredNorm();
}

void SqpIkSolver::begin_attempt() noexcept {
  mu_ = options_.mu0;
  radius_ = options_.max_step;
  cost_ = evaluate(q_, true);
  attempts_.begin_attempt(cost_);
}

IkAttemptLimits SqpIkSolver::limits() const noexcept {
  return {options_.tolerance, options_.max_iterations, options_.time_budget, options_.random_restarts,
          options_.max_restarts};
}

void SqpIkSolver::start(const IkTarget& t, ConstVectorRef q_seed) noexcept {
  target_ = t;
  const bool valid = t.frame >= 0 && t.frame < model_.nframes() && t.mode == IkTarget::Mode::Pose &&
                     t.pose.rotation.allFinite() && t.pose.translation.allFinite() && q_seed.size() == model_.nq &&
                     q_seed.allFinite();
  attempts_.start(result_, valid);
  if (!valid) return;
  q_ = q_seed;
  for (int k = 0; k < n_; ++k) {
    const int i = idx_q_[k];
    q_[i] = std::clamp(q_[i], model_.lower_position_limit[i], model_.upper_position_limit[i]);
  }
  q_seed_ = q_;
  result_.q = q_;
  begin_attempt();
}

bool SqpIkSolver::restart() noexcept {
  if (!attempts_.restart(result_)) return false;
  random_configuration(model_, rng_, q_try_);
  q_ = q_seed_;
  for (int k = 0; k < n_; ++k) q_[idx_q_[k]] = q_try_[idx_q_[k]];
  begin_attempt();
  return true;
}

bool SqpIkSolver::qp_step(bool equality) noexcept {
  qp::Problem& P = equality ? qp_->eq_p : qp_->pen_p;
  for (int k = 0; k < n_; ++k) {
    const int i = idx_q_[k];
    P.x_min[k] = std::max(model_.lower_position_limit[i] - q_[i], -radius_);
    P.x_max[k] = std::min(model_.upper_position_limit[i] - q_[i], radius_);
  }
  if (equality) {
    P.H.setIdentity();
    for (int k = 0; k < n_; ++k) P.g[k] = q_[idx_q_[k]] - q_seed_[idx_q_[k]];
    P.A = Jc_;
    P.b = -e_;
  } else {
    P.H.noalias() = Jc_.transpose() * Jc_;
    P.H.diagonal().array() += mu_;
    P.g.noalias() = Jc_.transpose() * e_;
  }
  qp::Result& R = equality ? qp_->eq_r : qp_->pen_r;
  const qp::SolveStatus s = (equality ? qp_->eq : qp_->pen).solve(P, R);
  if (s != qp::SolveStatus::Solved) return false;
  p_ = R.x;
  return true;
}

bool SqpIkSolver::step() noexcept {
  const IkAttemptLimits lim = limits();
  const double err = e_.cwiseAbs().maxCoeff();
  if (attempts_.begin_step(result_, err, q_, lim)) return true;
  bool ok = err < options_.near && qp_step(true);
  if (!ok) ok = qp_step(false);
  bool taken = false;
  if (ok) {
    q_try_ = q_;
    for (int k = 0; k < n_; ++k) {
      const int i = idx_q_[k];
      q_try_[i] = std::clamp(q_[i] + p_[k], model_.lower_position_limit[i], model_.upper_position_limit[i]);
    }
    const Vector6 e_keep = e_;
    const double c_try = evaluate(q_try_, false);
    if (c_try < cost_) {
      q_ = q_try_;
      cost_ = evaluate(q_, true);
      mu_ = std::max(mu_ / 3.0, 1e-12);
      radius_ = std::min(2 * radius_, options_.max_step);
      taken = true;
    } else {
      e_ = e_keep;
    }
  }
  if (!taken) {
    mu_ = std::min(mu_ * 4.0, 1e6);
    radius_ = std::max(0.5 * radius_, 1e-6);
  }
  switch (attempts_.end_step(result_, cost_, e_.cwiseAbs().maxCoeff(), q_, lim)) {
    case IkAttempts::Next::Continue: return false;
    case IkAttempts::Next::Finished: return true;
    case IkAttempts::Next::Restart: restart(); return false;
  }
  return false;
}

const IkResult& SqpIkSolver::solve(const IkTarget& t, ConstVectorRef q_seed) noexcept {
  start(t, q_seed);
  while (!step()) {
  }
  return result_;
}

}  // namespace sinew
