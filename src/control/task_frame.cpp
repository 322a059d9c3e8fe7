// SPDX-License-Identifier: BSD-3-Clause
// Shared task-space quantities; see task_frame.hpp.
#include "task_frame.hpp"

#include <algorithm>

#include "sinew/dynamics/cholesky.hpp"
#include "sinew/dynamics/crba.hpp"
#include "sinew/dynamics/rnea.hpp"
#include "sinew/error.hpp"
#include "sinew/kinematics/forward.hpp"
#include "sinew/kinematics/jacobian.hpp"
#include "sinew/spatial/so3.hpp"

namespace sinew::control::detail {

TaskFrame::TaskFrame(const Model& m, int f)
    : model(m), frame(f), data(m), J(MatrixX::Zero(6, m.nv)), MinvJt(MatrixX::Zero(m.nv, 6)), llt(6),
      zero(VectorX::Zero(m.nv)) {
  if (f < 0 || f >= m.nframes()) throw ArgumentError("task-space controller: frame index out of range");
}

void TaskFrame::kinematics(ConstVectorRef q, ConstVectorRef qd, const SE3& goal) noexcept {
  forward_kinematics(model, data, q, qd, zero);
  compute_joint_jacobians(model, data);
  pose = update_frame_placement(model, data, frame);
  frame_jacobian(model, data, frame, ReferenceFrame::LocalWorldAligned, J);
  bias = frame_classical_acceleration(model, data, frame, ReferenceFrame::LocalWorldAligned).vector();
  e.head<3>() = goal.translation - pose.translation;
  e.tail<3>() = log3(goal.rotation * pose.rotation.transpose());
  xd.noalias() = J * qd;
}

bool TaskFrame::dynamics(ConstVectorRef q, ConstVectorRef qd, double lambda, VectorRef h) noexcept {
  h = nonlinear_effects(model, data, q, qd);
  crba(model, data, q);
  if (!factorize_mass_matrix(model, data)) return false;
  MinvJt = J.transpose();
  solve_mass_matrix_columns(model, data, MinvJt);
  Ainv.noalias() = J * MinvJt;
  Ainv.diagonal().array() += lambda * lambda;
  llt.compute(Ainv);
  return llt.info() == Eigen::Success;
}

void TaskFrame::null_space_torque(ConstVectorRef tau0, VectorRef out) noexcept {
  const Vector6 y = llt.solve(Vector6(MinvJt.transpose() * tau0));
  out = tau0;
  out.noalias() -= J.transpose() * y;
}

int clamp_to_effort_limits(const Model& model, VectorRef tau) noexcept {
  int clipped = 0;
  for (int i = 0; i < model.nv; ++i) {
    const double lim = model.effort_limit[i];
    if (!(lim < std::numeric_limits<double>::infinity())) continue;
    const double t = std::clamp(tau[i], -lim, lim);
    clipped += t != tau[i];
    tau[i] = t;
  }
  return clipped;
}

}  // namespace sinew::control::detail
