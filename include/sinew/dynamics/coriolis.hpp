// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Coriolis matrix C(q, v) with Mdot - 2 C skew-symmetric, and Mdot itself.
//
// With world-frame body Jacobians J_i (columns s_k of the joints supporting body i), their time
// derivative Jdot_i (columns v_k x s_k), world inertias I_i and body velocities V_i = J_i v:
//   C = sum_i J_i^T (I_i Jdot_i + B_i J_i),   B_i = 1/2 (V_i x* I_i - I_i V_i x + (I_i V_i) xbar)
// where (f xbar) m = m x* f. B_i V_i = V_i x* I_i V_i gives C v = h - G, and since
// dI_i/dt = V_i x* I_i - I_i V_i x and (f xbar) is skew, C + C^T = Mdot exactly.
// Sums over bodies become composite sums over subtrees, so the cost is O(n d).
// Reference: Echeandia and Wensing, "Numerical methods to compute the Coriolis matrix and
// Christoffel symbols for rigid-body systems", J. Comput. Nonlinear Dyn. 2021; Niemeyer and
// Slotine 1991 for the body factorisation B.
#include "sinew/model/configuration.hpp"
#include "sinew/model/data.hpp"

namespace sinew {

/// C(q, v) in data.C (also fills data.J, data.dJ: world Jacobians and their derivative).
const MatrixX& coriolis_matrix(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v) noexcept;
/// Mdot(q, v) = C + C^T (after coriolis_matrix), written to dM (nv x nv).
void mass_matrix_time_derivative(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v,
                                 Eigen::Ref<MatrixX> dM) noexcept;

}  // namespace sinew
