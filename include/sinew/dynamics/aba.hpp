// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Forward dynamics qdd = M^-1 (tau - C qd - G + sum J^T f_ext) by the articulated-body algorithm
// (Featherstone 2008, table 7.1), O(n), in local joint frames:
//   pass 1: v_i, c_i = v_i x (S_i qd_i), IA_i = I_i, pA_i = v_i x* I_i v_i - f_ext,i
//   pass 2 (leaves to root): U_i = IA_i S_i, D_i = S_i^T U_i + armature_i, u_i = tau_i - S_i^T pA_i,
//           Ia = IA_i - U_i D_i^-1 U_i^T,  pa = pA_i + Ia c_i + U_i D_i^-1 u_i,
//           IA_p += pXi* Ia iXp,  pA_p += pXi* pa
//   pass 3: a'_i = iXp a_p + c_i (a_0 = -g), qdd_i = D_i^-1 (u_i - U_i^T a'_i), a_i = a'_i + S_i qdd_i
// Also forward dynamics by CRBA and the sparse L^T D L factor (cholesky.hpp), which agrees with ABA.
#include <vector>

#include "sinew/model/configuration.hpp"
#include "sinew/model/data.hpp"

namespace sinew {

/// qdd in data.ddq. Returns data.ddq.
const VectorX& aba(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v, ConstVectorRef tau) noexcept;
/// Same, with external wrenches per body (joint frame; entry 0 ignored).
const VectorX& aba(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v, ConstVectorRef tau,
                   const std::vector<Force>& f_ext) noexcept;
/// qdd = M^-1 (tau - h) by nonlinear_effects, crba, factorize_mass_matrix and solve_mass_matrix.
/// Returns false (data.ddq NaN) when M is not positive definite.
bool forward_dynamics_crba(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v, ConstVectorRef tau) noexcept;

}  // namespace sinew
