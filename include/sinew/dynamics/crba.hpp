// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Joint-space mass matrix by the composite rigid-body algorithm (Featherstone 2008, table 6.2):
//   Ic_i = I_i + sum_{children c} iXc* Ic_c iXc^-1                      (backward pass)
//   M_ii = S_i^T Ic_i S_i + armature_i,   F = Ic_i S_i,
//   M_ji = M_ij^T = S_j^T (jXi* F) for each ancestor j of i (F carried up the support)
// Local frames throughout, inertias in origin form (OriginInertia). The full symmetric matrix is
// written (not only one triangle): entries coupling dofs on different branches are structurally
// zero and are never written (Data zeroes them once).
#include "sinew/model/configuration.hpp"
#include "sinew/model/data.hpp"

namespace sinew {

/// M(q) in data.M (full, symmetric); data.Ycrb holds the composite inertias. Returns data.M.
const MatrixX& crba(const Model& model, Data& data, ConstVectorRef q) noexcept;

}  // namespace sinew
