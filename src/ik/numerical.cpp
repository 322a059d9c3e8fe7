// SPDX-License-Identifier: BSD-3-Clause
// Numerical IK by damped least squares and Levenberg-Marquardt; equations in
// include/sinew/ik/numerical.hpp.
#include "sinew/ik/numerical.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>

#include "sinew/error.hpp"
#include "sinew/kinematics/forward.hpp"
#include "sinew/kinematics/jacobian.hpp"
#include "sinew/spatial/se3_lie.hpp"
#include "sinew/spatial/so3.hpp"

namespace sinew {

const char* to_string(IkStatus s) {
  switch (s) {
    case IkStatus::Converged: return "converged";
    case IkStatus::NotConverged: return "not converged";
    case IkStatus::InvalidTarget: return "invalid target";
  }
  return "?";
}

IkSolver::IkSolver(const Model& model, const IkOptions& options)
    : model_(model),
      options_(options),
      data_(model),
      J_(MatrixX::Zero(6, model.nv)),
      Je_(Matrix6X::Zero(6, model.nv)),
      dq_(VectorX::Zero(model.nv)),
      q_(VectorX::Zero(model.nq)),
      q_try_(VectorX::Zero(model.nq)),
      q_seed_(VectorX::Zero(model.nq)),
      active_(model.nv, 1),
      rng_(options.seed) {
  result_.q = VectorX::Zero(model.nq);
}

void IkSolver::set_chain(int base_frame, int tip_frame) {
  if (base_frame < 0 || base_frame >= model_.nframes() || tip_frame < 0 || tip_frame >= model_.nframes())
    throw ArgumentError("set_chain: frame index out of range");
  std::fill(active_.begin(), active_.end(), 0);
  const int tip_joint = model_.frames[tip_frame].parent_joint, base_joint = model_.frames[base_frame].parent_joint;
  const auto& below_base = model_.supports[base_joint];
  for (int j : model_.supports[tip_joint]) {
    if (std::find(below_base.begin(), below_base.end(), j) != below_base.end()) continue;  // above the base
    for (int k = 0; k < model_.joints[j].nv; ++k) active_[model_.joints[j].idx_v + k] = 1;
  }
}

void IkSolver::clear_chain() { std::fill(active_.begin(), active_.end(), 1); }

void IkSolver::freeze_blocked_joints() noexcept {
  for (int i = 1; i < model_.njoints(); ++i) {
    const JointModel& j = model_.joints[i];
    if (j.nq != 1 || j.unbounded) continue;
    const double qi = q_[j.idx_q], d = dq_[j.idx_v];
    if ((qi <= model_.lower_position_limit[j.idx_q] && d < 0) || (qi >= model_.upper_position_limit[j.idx_q] && d > 0))
      Je_.col(j.idx_v).setZero();
  }
}

void IkSolver::project(VectorRef q) const noexcept {
  for (int i = 1; i < model_.njoints(); ++i) {
    const JointModel& j = model_.joints[i];
    if (j.nq != 1 || j.unbounded) continue;
    const int k = j.idx_q;
    q[k] = std::min(std::max(q[k], model_.lower_position_limit[k]), model_.upper_position_limit[k]);
  }
}

double IkSolver::evaluate(const IkTarget& t, ConstVectorRef q, bool with_jacobian) noexcept {
  using Mode = IkTarget::Mode;
  const ReferenceFrame rf = t.mode == Mode::Position ? ReferenceFrame::LocalWorldAligned : ReferenceFrame::Local;
  if (with_jacobian) compute_frame_jacobian(model_, data_, q, t.frame, rf, J_);
  else {
    forward_kinematics(model_, data_, q);
    update_frame_placement(model_, data_, t.frame);
  }
  const SE3& T = data_.oMf[t.frame];
  switch (t.mode) {
    case Mode::Pose: {
      const Motion err = log6(t.pose.actInv(T));
      e_ = err.vector();
      m_ = 6;
      if (with_jacobian) Je_.noalias() = Jr6_inv(err) * J_;
      break;
    }
    case Mode::Position:
      e_.head<3>() = T.translation - t.pose.translation;
      m_ = 3;
      if (with_jacobian) Je_.topRows<3>() = J_.topRows<3>();
      break;
    case Mode::Orientation: {
      const Vector3 w = log3(t.pose.rotation.transpose() * T.rotation);
      e_.head<3>() = w;
      m_ = 3;
      if (with_jacobian) Je_.topRows<3>().noalias() = Jr3_inv(w) * J_.bottomRows<3>();
      break;
    }
  }
  if (with_jacobian)
    for (int k = 0; k < model_.nv; ++k)
      if (!active_[k]) Je_.col(k).setZero();
  // rows past m are zero, so every buffer stays 6 long (fixed-size code, no branches on m below)
  for (int r = 0; r < 6; ++r) {
    if (r >= m_) e_[r] = 0.0;
    ew_[r] = t.weights[r] * e_[r];
    if (with_jacobian) {
      if (r >= m_) Je_.row(r).setZero();
      else Je_.row(r) *= t.weights[r];
    }
  }
  return 0.5 * ew_.squaredNorm();
}

void IkSolver::start(const IkTarget& t, ConstVectorRef q_seed) noexcept {
  target_ = t;
  const bool valid = t.frame >= 0 && t.frame < model_.nframes() && t.pose.rotation.allFinite() &&
                     t.pose.translation.allFinite() && t.weights.allFinite() && (t.weights.array() > 0).all() &&
                     q_seed.size() == model_.nq && q_seed.allFinite();
  attempts_.start(result_, valid);
  if (!valid) return;
  q_ = q_seed;
  project(q_);
  q_seed_ = q_;
  result_.q = q_;
  begin_attempt();
}

void IkSolver::begin_attempt() noexcept {
  mu_ = options_.mu0;
  cost_ = evaluate(target_, q_, true);
  attempts_.begin_attempt(cost_);
}

IkAttemptLimits IkSolver::limits() const noexcept {
  return {options_.tolerance, options_.max_iterations, options_.time_budget, options_.random_restarts,
          options_.max_restarts};
}

bool IkSolver::restart() noexcept {
  if (!attempts_.restart(result_)) return false;
  random_configuration(model_, rng_, q_);
  // joints outside the chain keep their seed values (1-dof joints: q index = their only coordinate)
  for (int i = 1; i < model_.njoints(); ++i) {
    const JointModel& j = model_.joints[i];
    if (!active_[j.idx_v]) q_.segment(j.idx_q, j.nq) = q_seed_.segment(j.idx_q, j.nq);
  }
  begin_attempt();
  return true;
}

bool IkSolver::step() noexcept {
  const IkAttemptLimits lim = limits();
  if (attempts_.begin_step(result_, e_.cwiseAbs().maxCoeff(), q_, lim)) return true;
  // Joints resting on a limit that the Gauss-Newton direction pushes further out are frozen for
  // this step (their columns removed), so the others make progress instead of zig-zagging
  // against the projection: a one-pass active set on the bounds.
  if (options_.method == IkMethod::LevenbergMarquardt) {
    dq_.noalias() = -Je_.transpose() * ew_;  // steepest-descent direction decides which bounds bind
    freeze_blocked_joints();
  }
  Matrix6 A;
  A.noalias() = Je_ * Je_.transpose();
  for (int k = m_; k < 6; ++k) A(k, k) = 1.0;  // unused rows: identity
  double damping = mu_;
  if (options_.method == IkMethod::DampedLeastSquares) {
    // w = sqrt(det(J J^T)) = product of the Cholesky diagonal (the unused rows of A are identity)
    const Eigen::LLT<Matrix6> chol(A);
    const double w = chol.info() == Eigen::Success ? chol.matrixLLT().diagonal().prod() : 0.0;
    const double lambda = w >= options_.w0 ? 0.0 : options_.lambda_max * (1.0 - w / options_.w0) * (1.0 - w / options_.w0);
    damping = std::max(lambda * lambda, 1e-12);
  }
  for (int k = 0; k < m_; ++k) A(k, k) += damping;
  const Eigen::LLT<Matrix6> llt(A);
  const Vector6 y = llt.solve(ew_);
  dq_.noalias() = -Je_.transpose() * y;
  const double biggest = dq_.cwiseAbs().maxCoeff();
  if (biggest > options_.max_step) dq_ *= options_.max_step / biggest;  // trust region
  integrate(model_, q_, dq_, q_try_);
  project(q_try_);
  if (options_.method == IkMethod::DampedLeastSquares) {
    q_ = q_try_;
    cost_ = evaluate(target_, q_, true);
  } else {
    const double c_try = evaluate(target_, q_try_, false);
    if (c_try < cost_) {
      q_ = q_try_;
      mu_ = std::max(mu_ / 3.0, 1e-12);
      cost_ = evaluate(target_, q_, true);
    } else {
      mu_ = std::min(mu_ * 4.0, 1e6);
      evaluate(target_, q_, true);  // restore e and J at q
    }
  }
  switch (attempts_.end_step(result_, cost_, e_.cwiseAbs().maxCoeff(), q_, lim)) {
    case IkAttempts::Next::Continue: return false;
    case IkAttempts::Next::Finished: return true;
    case IkAttempts::Next::Restart: restart(); return false;
  }
  return false;
}

const IkResult& IkSolver::solve(const IkTarget& t, ConstVectorRef q_seed) noexcept {
  start(t, q_seed);
  while (!step()) {
  }
  return result_;
}

}  // namespace sinew
