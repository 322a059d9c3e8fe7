// SPDX-License-Identifier: BSD-3-Clause
// Sparse L^T D L factorisation of M and its solves; equations in include/sinew/dynamics/cholesky.hpp
// (Featherstone 2008, section 6.5, algorithms "LTDL", "back-substitution" of table 6.3).
// Storage: U = Ltdl holds L^T in its upper triangle (U(i, k) = L(k, i), i < k) and D on the diagonal,
// so that the inner loops run down columns (contiguous in Eigen's column-major storage).
#include "sinew/dynamics/cholesky.hpp"

#include <limits>

#include "sinew/dynamics/crba.hpp"

namespace sinew {

bool factorize_mass_matrix(const Model& model, Data& data) noexcept {
  const int n = model.nv;
  MatrixX& U = data.Ltdl;
  const std::vector<int>& lambda = model.dof_parent;
  for (int k = 0; k < n; ++k)
    for (int i = lambda[k]; i >= 0; i = lambda[i]) U(i, k) = data.M(i, k);
  for (int k = 0; k < n; ++k) U(k, k) = data.M(k, k);
  bool ok = true;
  for (int k = n - 1; k >= 0; --k) {
    const double d = U(k, k);
    if (!(d > 0.0)) {  // not positive definite: report it; the factor is not usable
      ok = false;
      continue;
    }
    for (int i = lambda[k]; i >= 0; i = lambda[i]) {
      const double a = U(i, k) / d;
      for (int j = i; j >= 0; j = lambda[j]) U(j, i) -= a * U(j, k);
      U(i, k) = a;
    }
  }
  return ok;
}

void solve_mass_matrix(const Model& model, const Data& data, VectorRef x) noexcept {
  const MatrixX& U = data.Ltdl;
  const std::vector<int>& lambda = model.dof_parent;
  const int n = static_cast<int>(x.size());
  // L^T y = b: y_k is final once every descendant of k has been subtracted (descendants have larger index).
  for (int k = n - 1; k >= 0; --k)
    for (int i = lambda[k]; i >= 0; i = lambda[i]) x[i] -= U(i, k) * x[k];
  for (int k = 0; k < n; ++k) x[k] /= U(k, k);
  // L x = z: ancestors first.
  for (int k = 0; k < n; ++k)
    for (int i = lambda[k]; i >= 0; i = lambda[i]) x[k] -= U(i, k) * x[i];
}

void solve_mass_matrix_columns(const Model& model, const Data& data, Eigen::Ref<MatrixX> X) noexcept {
  for (Eigen::Index c = 0; c < X.cols(); ++c) {
    VectorRef x = X.col(c);
    solve_mass_matrix(model, data, x);
  }
}

const MatrixX& minverse_from_factor(const Model& model, Data& data) noexcept {
  // Minv = L^-1 D^-1 L^-T = W^T D^-1 W with W = L^-T, upper triangular and as sparse as L^T:
  // W(i, k) != 0 only for i = k or i an ancestor of k. So column b of Minv is
  //   Minv(:, b) = sum over i in {b} and the ancestors of b of (W(i, b) / D_i) W(i, :)^T,
  // and row i of W is nonzero only on the subtree of i, a contiguous range of dofs (depth-first
  // order). Row i of W is kept as column i of the strictly lower part of Wt (Wt(a, i) = W(i, a)).
  const MatrixX& U = data.Ltdl;
  MatrixX& Wt = data.Wt;
  const std::vector<int>& lambda = model.dof_parent;
  const int n = static_cast<int>(U.rows());
  VectorX& x = data.tmp;
  x.setZero();
  for (int k = 0; k < n; ++k) {
    // column k of W: solve L^T w = e_k by back substitution along k's ancestors (decreasing index)
    x[k] = 1.0;
    for (int c = k; c >= 0; c = lambda[c])
      for (int i = lambda[c]; i >= 0; i = lambda[i]) x[i] -= U(i, c) * x[c];
    for (int i = lambda[k]; i >= 0; i = lambda[i]) {
      Wt(k, i) = x[i];
      x[i] = 0.0;
    }
    x[k] = 0.0;
  }
  MatrixX& Mi = data.Minv;
  for (int b = 0; b < n; ++b) {
    auto col = Mi.col(b);
    col.setZero();
    for (int i = b; i >= 0; i = lambda[i]) {
      const double w = (i == b ? 1.0 : Wt(b, i)) / U(i, i);
      const int end = model.dof_subtree_end[i];
      col[i] += w;
      col.segment(i + 1, end - i - 1) += w * Wt.col(i).segment(i + 1, end - i - 1);
    }
  }
  return Mi;
}

const MatrixX& compute_minverse(const Model& model, Data& data, ConstVectorRef q) noexcept {
  crba(model, data, q);
  if (!factorize_mass_matrix(model, data)) {
    data.Minv.setConstant(std::numeric_limits<double>::quiet_NaN());
    return data.Minv;
  }
  return minverse_from_factor(model, data);
}

}  // namespace sinew
