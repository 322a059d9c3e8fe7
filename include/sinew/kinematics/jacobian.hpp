// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Geometric Jacobians and their time derivative.
//
// Column k of the WORLD joint Jacobian is the spatial velocity, in the world frame at the world
// origin, produced by qd_k = 1:  J_k = oMi . S_k  for the joint i owning dof k.
// A frame f with pose oMf = (R, p):
//   LOCAL_WORLD_ALIGNED  J = [J_lin - p x J_ang;  J_ang]   (velocity of the frame origin, world axes)
//   LOCAL                J = diag(R^T, R^T) J_LWA           (same, frame axes)
//   WORLD                J = J_k for supporting joints      (spatial velocity at the world origin)
// Time derivative (WORLD): dJ_k = ov_i x J_k, ov_i the world velocity of joint i (Featherstone 2008,
// eq. 2.36). Reference: Murray, Li, Sastry 1994, section 3.2; Pinocchio's conventions.
#include "sinew/model/configuration.hpp"
#include "sinew/model/data.hpp"

namespace sinew {

using MatrixRef = Eigen::Ref<MatrixX>;

/// Forward kinematics and data.J (WORLD) for all joints.
void compute_joint_jacobians(const Model& model, Data& data, ConstVectorRef q) noexcept;
/// data.J from the placements already in data.oMi.
void compute_joint_jacobians(const Model& model, Data& data) noexcept;
/// Forward kinematics with v, data.J and data.dJ (WORLD).
void compute_joint_jacobians_time_variation(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v) noexcept;

/// Jacobian (6 x nv) of joint `joint` from data.J. Columns of non-supporting joints are zero.
void joint_jacobian(const Model& model, const Data& data, int joint, ReferenceFrame rf, MatrixRef J) noexcept;
/// Jacobian (6 x nv) of frame `frame` from data.J and data.oMi.
void frame_jacobian(const Model& model, const Data& data, int frame, ReferenceFrame rf, MatrixRef J) noexcept;
/// Time derivative of frame_jacobian (after compute_joint_jacobians_time_variation).
void frame_jacobian_time_variation(const Model& model, const Data& data, int frame, ReferenceFrame rf,
                                   MatrixRef dJ) noexcept;
/// One frame's Jacobian straight from q: kinematics of the frame's supporting chain only.
/// Leaves data.oMi valid on that chain and data.oMf[frame] up to date.
void compute_frame_jacobian(const Model& model, Data& data, ConstVectorRef q, int frame, ReferenceFrame rf,
                            MatrixRef J) noexcept;

}  // namespace sinew
