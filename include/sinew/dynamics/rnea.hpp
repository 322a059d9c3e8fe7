// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Inverse dynamics by the recursive Newton-Euler algorithm (Featherstone 2008, table 5.1):
//   forward:  v_i = iXp v_p + S_i qd_i,   a_i = iXp a_p + S_i qdd_i + v_i x (S_i qd_i),  a_0 = -g
//             f_i = I_i a_i + v_i x* (I_i v_i) - f_ext,i
//   backward: tau_i = S_i^T f_i + armature_i qdd_i,   f_p += pXi* f_i
// so that tau = M(q) qdd + C(q, qd) qd + G(q) - sum_i J_i^T f_ext,i. Gravity enters as the
// fictitious base acceleration -g (model.gravity). External wrenches are given per joint, in the
// joint's own frame (a std::vector<Force> of njoints entries; entry 0 is ignored).
// Armature (rotor inertia reflected through the gear, N^2 J_m, model.armature) is on the diagonal
// of M in every algorithm of this layer, so rnea, crba and aba agree with each other.
// URDF damping and friction are not in these functions (as in Pinocchio and KDL): they are
// joint_friction_torque() in friction.hpp, for the simulator and controllers to add.
#include <vector>

#include "sinew/model/configuration.hpp"
#include "sinew/model/data.hpp"

namespace sinew {

/// tau = M qdd + C qd + G; also fills data.v, data.a, data.f, data.liMi, data.oMi. Returns data.tau.
const VectorX& rnea(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v, ConstVectorRef a) noexcept;
/// Same, with external wrenches f_ext[i] on body i (joint frame): tau = M a + h - sum J_i^T f_ext,i.
const VectorX& rnea(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v, ConstVectorRef a,
                    const std::vector<Force>& f_ext) noexcept;
/// h(q, v) = C(q, v) v + G(q), in data.nle.
const VectorX& nonlinear_effects(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v) noexcept;
/// G(q), in data.g.
const VectorX& generalized_gravity(const Model& model, Data& data, ConstVectorRef q) noexcept;
/// Joint torque holding the robot still against gravity and the wrenches f_ext: G(q) - sum J^T f_ext.
/// Result in data.tau.
const VectorX& static_torque(const Model& model, Data& data, ConstVectorRef q, const std::vector<Force>& f_ext) noexcept;

}  // namespace sinew
