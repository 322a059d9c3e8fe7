// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Centre of mass, its velocity and its Jacobian (all bodies, a fixed base included).
//   c = sum_i m_i c_i / m;   vc = Jc qd;   Jc_k = (m_sub(i) / m) (v0_k + w_k x c_sub(i))
// where [v0_k; w_k] is the WORLD Jacobian column of dof k owned by joint i and c_sub(i), m_sub(i)
// the centre of mass and mass of the subtree of i (Orin & Goswami 2008; Pinocchio jacobianCenterOfMass).
#include "sinew/model/configuration.hpp"
#include "sinew/model/data.hpp"

namespace sinew {

/// Forward kinematics, subtree masses and centres of mass; returns data.com[0].
const Vector3& center_of_mass(const Model& model, Data& data, ConstVectorRef q) noexcept;
/// Also the centre-of-mass velocity data.vcom (computed from body velocities).
const Vector3& center_of_mass(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v) noexcept;
/// Forward kinematics, data.J, data.com and data.Jcom (3 x nv); returns data.Jcom.
const Matrix3X& jacobian_center_of_mass(const Model& model, Data& data, ConstVectorRef q) noexcept;

}  // namespace sinew
