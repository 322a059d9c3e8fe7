// Operational-space control; equations in include/sinew/control/operational_space.hpp.
#include "sinew/control/operational_space.hpp"

#include <Eigen/Cholesky>
#include <limits>

#include "sinew/dynamics/cholesky.hpp"
#include "sinew/dynamics/crba.hpp"
#include "sinew/dynamics/rnea.hpp"
#include "sinew/error.hpp"
#include "sinew/kinematics/forward.hpp"
#include "sinew/kinematics/jacobian.hpp"
#include "sinew/spatial/so3.hpp"

namespace sinew::control {

OperationalSpaceController::OperationalSpaceController(const Model& model, int frame, const Vector6& K, const Vector6& D,
                                                       double lambda)
    : model_(model), frame_(frame), K_(K), D_(D), lambda_(lambda), data_(model), J_(MatrixX::Zero(6, model.nv)),
      MinvJt_(MatrixX::Zero(model.nv, 6)), tmp_(VectorX::Zero(model.nv)), f_(VectorX::Zero(model.nv)) {
  if (frame < 0 || frame >= model.nframes()) throw ArgumentError("operational-space controller: frame index out of range");
  if ((K.array() < 0).any() || (D.array() < 0).any() || !(lambda >= 0)) throw ArgumentError("operational-space controller: gains and damping must be >= 0");
}

bool OperationalSpaceController::tick(ConstVectorRef q, ConstVectorRef qd, const SE3& goal, const Vector6& xd_d,
                                      const Vector6& xdd_d, ConstVectorRef tau0, VectorRef tau) noexcept {
  // kinematics at (q, qd, 0): pose, J (LWA) and the bias Jdot qd (classical acceleration at qdd = 0)
  tmp_.setZero();
  forward_kinematics(model_, data_, q, qd, tmp_);
  compute_joint_jacobians(model_, data_);
  const SE3& M = update_frame_placement(model_, data_, frame_);
  frame_jacobian(model_, data_, frame_, ReferenceFrame::LocalWorldAligned, J_);
  const Vector6 bias = frame_classical_acceleration(model_, data_, frame_, ReferenceFrame::LocalWorldAligned).vector();
  Vector6 e, xd;
  e.head<3>() = goal.translation - M.translation;
  e.tail<3>() = log3(goal.rotation * M.rotation.transpose());
  xd.noalias() = J_ * qd;
  xdd_star_ = xdd_d + K_.cwiseProduct(e) + D_.cwiseProduct(xd_d - xd);
  // h and the factor of M
  tau = nonlinear_effects(model_, data_, q, qd);
  crba(model_, data_, q);
  if (!factorize_mass_matrix(model_, data_)) {
    tau.setConstant(std::numeric_limits<double>::quiet_NaN());
    return false;
  }
  MinvJt_ = J_.transpose();
  solve_mass_matrix_columns(data_, MinvJt_);
  Matrix6 A;
  A.noalias() = J_ * MinvJt_;
  A.diagonal().array() += lambda_ * lambda_;
  const Eigen::LLT<Matrix6> llt(A);
  if (llt.info() != Eigen::Success) {
    tau.setConstant(std::numeric_limits<double>::quiet_NaN());
    return false;
  }
  const Vector6 F = llt.solve(Vector6(xdd_star_ - bias));  // Lambda (xdd* - Jdot qd)
  tau.noalias() += J_.transpose() * F;
  // N^T tau0 = tau0 - J^T Lambda J M^-1 tau0
  f_ = tau0;
  const Vector6 y = llt.solve(Vector6(MinvJt_.transpose() * tau0));
  f_.noalias() -= J_.transpose() * y;
  tau += f_;
  return true;
}

}  // namespace sinew::control
