// SPDX-License-Identifier: BSD-3-Clause
// Task-space impedance control; equations in include/sinew/control/task_impedance.hpp.
#include "sinew/control/task_impedance.hpp"

#include <limits>

#include "sinew/control/critical_damping.hpp"
#include "sinew/dynamics/cholesky.hpp"
#include "sinew/error.hpp"
#include "task_frame.hpp"

namespace sinew::control {
namespace {

bool valid(const Impedance& g) {
  return g.K.allFinite() && g.D.allFinite() && (g.K.array() >= 0).all() && (g.D.array() >= 0).all() && g.zeta >= 0 &&
         std::isfinite(g.zeta);
}

}  // namespace

TaskImpedanceController::TaskImpedanceController(const Model& model, int frame, Form form, const Impedance& gains,
                                                 double lambda)
    : form_(form), gains_(gains), lambda_(lambda), task_(std::make_unique<detail::TaskFrame>(model, frame)),
      f_(VectorX::Zero(model.nv)), y_(VectorX::Zero(model.nv)) {
  if (!valid(gains)) throw ArgumentError("task impedance: gains must be finite and >= 0");
  if (!(lambda >= 0) || !std::isfinite(lambda)) throw ArgumentError("task impedance: the singularity damping must be >= 0");
}
TaskImpedanceController::~TaskImpedanceController() = default;
TaskImpedanceController::TaskImpedanceController(TaskImpedanceController&&) noexcept = default;

bool TaskImpedanceController::set_gains(const Impedance& gains) noexcept {
  if (!valid(gains)) return false;
  gains_ = gains;
  return true;
}

void TaskImpedanceController::set_desired_inertia(const Vector6& Md) {
  if (!Md.allFinite() || (Md.array() <= 0).any()) throw ArgumentError("task impedance: the desired inertia must be > 0");
  Md_ = Md;
  has_md_ = true;
}

void TaskImpedanceController::reset() noexcept {
  saturated_ = 0;
  D_.setZero();
  Lambda_.setZero();
}

const Vector6& TaskImpedanceController::error() const { return task_->e; }
const SE3& TaskImpedanceController::pose() const { return task_->pose; }

bool TaskImpedanceController::tick(ConstVectorRef q, ConstVectorRef qd, const TaskReference& ref, const Vector6& F_ext,
                                   ConstVectorRef tau0, VectorRef tau) noexcept {
  detail::TaskFrame& t = *task_;
  t.kinematics(q, qd, ref.pose);
  if (!t.dynamics(q, qd, lambda_, tau)) {  // tau = h
    tau.setConstant(std::numeric_limits<double>::quiet_NaN());
    return false;
  }
  Lambda_ = t.llt.solve(Matrix6::Identity());
  const bool shaped = has_md_ && form_ != Form::JacobianTranspose;
  if (gains_.critical) {
    const Matrix6 inertia = shaped ? Matrix6(Md_.asDiagonal()) : Lambda_;
    if (!critical_damping(inertia, Matrix6(gains_.K.asDiagonal()), gains_.zeta, D_)) {
      tau.setConstant(std::numeric_limits<double>::quiet_NaN());
      return false;
    }
  } else {
    D_ = gains_.D.asDiagonal();
  }
  // K e + D (xd_d - xd) + F_ff
  const Vector6 imp = gains_.K.cwiseProduct(t.e) + D_ * (ref.velocity - t.xd) + ref.wrench;
  switch (form_) {
    case Form::JacobianTranspose:
      tau.noalias() += t.J.transpose() * imp;
      break;
    case Form::OperationalSpace: {
      Vector6 F;
      if (shaped) {
        const Vector6 xdd = ref.acceleration + (imp + F_ext).cwiseQuotient(Md_);
        F = Lambda_ * (xdd - t.bias) - F_ext;
      } else {
        F = Lambda_ * (ref.acceleration - t.bias) + imp;
      }
      tau.noalias() += t.J.transpose() * F;
      break;
    }
    case Form::JacobianInverse: {
      const Vector6 xdd = ref.acceleration + (shaped ? Vector6((imp + F_ext).cwiseQuotient(Md_)) : Vector6(t.Ainv * (imp + F_ext)));
      Matrix6 JJt;
      JJt.noalias() = t.J * t.J.transpose();
      JJt.diagonal().array() += lambda_ * lambda_;
      const Eigen::LLT<Matrix6> jj(JJt);
      if (jj.info() != Eigen::Success) {
        tau.setConstant(std::numeric_limits<double>::quiet_NaN());
        return false;
      }
      // qdd = J# (xdd - Jdot qd) + (I - J# J) M^-1 tau0,  J# = J^T (J J^T + lambda^2 I)^-1
      y_ = tau0;
      solve_mass_matrix(t.model, t.data, y_);
      f_ = y_;
      f_.noalias() += t.J.transpose() * jj.solve(Vector6(xdd - t.bias - t.J * y_));
      tau.noalias() += t.data.M * f_;
      tau.noalias() -= t.J.transpose() * F_ext;
      saturated_ = limit_torque_ ? detail::clamp_to_effort_limits(t.model, tau) : 0;
      return true;
    }
  }
  t.null_space_torque(tau0, f_);
  tau += f_;
  saturated_ = limit_torque_ ? detail::clamp_to_effort_limits(t.model, tau) : 0;
  return true;
}

}  // namespace sinew::control
