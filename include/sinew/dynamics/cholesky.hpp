// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Sparse factorisation of the mass matrix, M = L^T D L (Featherstone 2008, section 6.5, "LTDL"):
// L is unit lower-triangular with L(k, i) != 0 only when dof i is an ancestor of dof k (the
// sparsity of the kinematic tree is kept, no fill-in), D diagonal. Cost O(n d^2) for depth d,
// against O(n^3 / 6) for a dense Cholesky. Then
//   M x = b:   L^T y = b,  z = D^-1 y,  L x = z        (each O(n d))
//   M^-1 = L^-1 D^-1 L^-T, column by column.
// M must be symmetric positive definite (it is, for any physical model); a non-positive pivot
// is reported by factorize() returning false, and nothing is divided by it.
#include "sinew/model/configuration.hpp"
#include "sinew/model/data.hpp"

namespace sinew {

/// Factorises data.M (from crba) into data.Ltdl. Returns false if a pivot is not positive.
bool factorize_mass_matrix(const Model& model, Data& data) noexcept;
/// x = M^-1 x in place, with the factor of factorize_mass_matrix.
void solve_mass_matrix(const Model& model, const Data& data, VectorRef x) noexcept;
/// Same for each column of X (nv rows).
void solve_mass_matrix_columns(const Model& model, const Data& data, Eigen::Ref<MatrixX> X) noexcept;
/// M(q)^-1 in data.Minv (full, symmetric): crba, factorisation and the inverse from the factor.
const MatrixX& compute_minverse(const Model& model, Data& data, ConstVectorRef q) noexcept;
/// data.Minv from the factor already in data.Ltdl (and W = L^-T in data.Wt).
const MatrixX& minverse_from_factor(const Model& model, Data& data) noexcept;

}  // namespace sinew
