// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Analytic partial derivatives of inverse dynamics, d tau / d q and d tau / d v (d tau / d a = M),
// by one forward and one backward recursion in the world frame (Carpentier and Mansard, "Analytical
// derivatives of rigid body dynamics algorithms", RSS 2018; the same quantities as Pinocchio's
// computeRNEADerivatives). Derivatives in q are along the configuration space: column k is
// d tau(integrate(q, eps e_k)) / d eps at 0, so free-flyer columns are local-frame motions.
//
// World quantities per joint i (lambda = parent, g gravity, ad(V) the motion cross product):
//   V_i = V_lambda + J_i v_i,   A_i = A_lambda + J_i a_i + (V_i x J_i) v_i   (A_0 = -g)
//   dVdq_i = V_lambda x J_i,  dAdq_i = A_lambda x J_i + V_lambda x dVdq_i,  dAdv_i = V_i x J_i + dVdq_i
//   f_i = I_i A_i + V_i x* I_i V_i,   D_i = V_i x* I_i - I_i V_i x + (I_i V_i) xbar
// A change of q_j moves the subtree of j rigidly (which leaves tau_i = J_i^T f_i of that subtree
// unchanged) plus the uniform changes dVdq_j, dAdq_j of every body below j, so with composite
// sums Yc, Dc, fc over subtrees:
//   j ancestor of i or i:  d tau_i / d q_j = J_i^T (Yc_i dAdq_j + Dc_i dVdq_j)
//                          d tau_i / d v_j = J_i^T (Yc_i dAdv_j + Dc_i J_j)
//   j below i:             d tau_i / d q_j = J_i^T (J_j x* fc_j + Yc_j dAdq_j + Dc_j dVdq_j)
//                          d tau_i / d v_j = J_i^T (Yc_j dAdv_j + Dc_j J_j)
// External wrenches are not part of these derivatives.
#include "sinew/model/configuration.hpp"
#include "sinew/model/data.hpp"

namespace sinew {

/// d tau / d q in data.derivatives->dtau_dq, d tau / d v in dtau_dv (nv x nv each); data.tau =
/// RNEA(q, v, a). The derivative buffers are made on the first call unless reserve_derivatives made them.
void rnea_derivatives(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v, ConstVectorRef a) noexcept;

}  // namespace sinew
