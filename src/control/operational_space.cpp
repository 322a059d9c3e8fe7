// SPDX-License-Identifier: BSD-3-Clause
// Operational-space control; equations in include/sinew/control/operational_space.hpp.
#include "sinew/control/operational_space.hpp"

#include <limits>

#include "sinew/error.hpp"
#include "task_frame.hpp"

namespace sinew::control {

OperationalSpaceController::OperationalSpaceController(const Model& model, int frame, const Vector6& K, const Vector6& D,
                                                       double lambda)
    : K_(K), D_(D), lambda_(lambda), task_(std::make_unique<detail::TaskFrame>(model, frame)),
      f_(VectorX::Zero(model.nv)) {
  if ((K.array() < 0).any() || (D.array() < 0).any() || !(lambda >= 0)) throw ArgumentError("operational-space controller: gains and damping must be >= 0");
}
OperationalSpaceController::~OperationalSpaceController() = default;
OperationalSpaceController::OperationalSpaceController(OperationalSpaceController&&) noexcept = default;

bool OperationalSpaceController::tick(ConstVectorRef q, ConstVectorRef qd, const SE3& goal, const Vector6& xd_d,
                                      const Vector6& xdd_d, ConstVectorRef tau0, VectorRef tau) noexcept {
  detail::TaskFrame& t = *task_;
  t.kinematics(q, qd, goal);
  xdd_star_ = xdd_d + K_.cwiseProduct(t.e) + D_.cwiseProduct(xd_d - t.xd);
  if (!t.dynamics(q, qd, lambda_, tau)) {
    tau.setConstant(std::numeric_limits<double>::quiet_NaN());
    return false;
  }
  const Vector6 F = t.llt.solve(Vector6(xdd_star_ - t.bias));  // Lambda (xdd* - Jdot qd)
  tau.noalias() += t.J.transpose() * F;
  t.null_space_torque(tau0, f_);
  tau += f_;
  saturated_ = limit_torque_ ? detail::clamp_to_effort_limits(t.model, tau) : 0;
  return true;
}

}  // namespace sinew::control
