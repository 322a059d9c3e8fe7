// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The per-tick quantities every task-space controller of one frame needs (private to control):
//   pose T = (R, p) of the frame, J (LOCAL_WORLD_ALIGNED, [linear; angular]), the bias Jdot qd,
//   the error e = [p_d - p; log3(R_d R^T)] (world axes), the task velocity J qd, and on demand
//   h(q, qd), the factor of M, M^-1 J^T and the damped inverse task inertia
//   Lambda^-1 = J M^-1 J^T + lambda^2 I (its Cholesky factor; Siciliano et al. 2009, 9.6).
#include <Eigen/Cholesky>

#include "sinew/model/configuration.hpp"
#include "sinew/model/data.hpp"

namespace sinew::control::detail {

class TaskFrame {
 public:
  TaskFrame(const Model& model, int frame);
  /// Kinematics at (q, qd): pose, J, bias, e and xd against `goal`.
  void kinematics(ConstVectorRef q, ConstVectorRef qd, const SE3& goal) noexcept;
  /// h into `h`, then M, its factor, M^-1 J^T and the factor of Lambda^-1 (after kinematics()).
  /// False when M or Lambda^-1 is not positive definite.
  bool dynamics(ConstVectorRef q, ConstVectorRef qd, double lambda, VectorRef h) noexcept;
  /// N^T tau0 = tau0 - J^T Lambda J M^-1 tau0 (dynamically consistent null space), into out.
  void null_space_torque(ConstVectorRef tau0, VectorRef out) noexcept;

  const Model& model;
  int frame;
  Data data;
  SE3 pose;
  MatrixX J, MinvJt;           // 6 x nv, nv x 6
  Vector6 bias = Vector6::Zero(), e = Vector6::Zero(), xd = Vector6::Zero();
  Matrix6 Ainv = Matrix6::Identity();  // Lambda^-1 (damped)
  Eigen::LLT<Matrix6> llt;     // of Ainv: llt.solve(x) = Lambda x
  VectorX zero;                // nv zeros (qdd = 0 for the bias)
};

/// Clamps tau to the Model's effort limits where they are finite; returns how many were clipped.
int clamp_to_effort_limits(const Model& model, VectorRef tau) noexcept;

}  // namespace sinew::control::detail
