// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Redundancy resolution at the velocity level (Liegeois 1977; Siciliano and Slotine 1991):
//   qd = J# xd + N qd0,    J# = J^T (J J^T + lambda^2 I)^-1,    N = I - J# J
// With lambda = 0 and J of full row rank, J qd = xd exactly whatever qd0 is: the secondary motion
// N qd0 lives in the null space of the task. lambda > 0 (damped, near singularities) trades task
// accuracy for bounded joint speeds, and N is then only approximately a null-space projector.
// Secondary objectives, as the joint velocity qd0 = -k grad H that decreases H:
//   joint-limit avoidance  H = 1/(2 n) sum_i ((q_i - qbar_i) / (qmax_i - qmin_i))^2      (Liegeois)
//   posture                H = 1/2 sum_i w_i (q_i - q_ref,i)^2
//   manipulability         qd0 = +k grad w, w = sqrt(det(J J^T)) of a frame, gradient by central
//                          differences through integrate (2 nv frame Jacobians)
// Joints without finite limits (continuous, free flyer) get no joint-limit gradient.
#include "sinew/model/configuration.hpp"
#include "sinew/model/data.hpp"

namespace sinew {

/// Buffers for task dimension m <= 6, sized once.
struct RedundancyWorkspace {
  explicit RedundancyWorkspace(const Model& model);
  VectorX y, Jt_y, qd_task, q_tmp, v_tmp;
  MatrixX Jf;  // 6 x nv
};

/// qd = J# xd + (I - J# J) qd0 for J (m x nv, m <= 6). Returns false if J J^T + lambda^2 I is singular.
bool redundancy_step(const Eigen::Ref<const MatrixX>& J, const Eigen::Ref<const VectorX>& xd, ConstVectorRef qd0,
                     double lambda, VectorRef qd) noexcept;

/// Gradients of the secondary objectives above (nv entries; q-space = v-space for 1-dof joints,
/// zero on the dofs of multi-dof joints for the two first).
void joint_limit_gradient(const Model& model, ConstVectorRef q, VectorRef grad) noexcept;
void posture_gradient(const Model& model, ConstVectorRef q, ConstVectorRef q_ref, ConstVectorRef weights, VectorRef grad) noexcept;
void manipulability_gradient(const Model& model, Data& data, ConstVectorRef q, int frame, RedundancyWorkspace& ws,
                             VectorRef grad) noexcept;

}  // namespace sinew
