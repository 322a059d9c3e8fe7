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
  const std::vector<int>& lambda = data.dof_parent;
  for (int k = 0; k < n; ++k)
    for (int i = lambda[k]; i >= 0; i = lambda[i]) U(i, k) = data.M(i, k);
  for (int k = 0; k < n; ++k) U(k, k) = data.M(k, k);
  bool ok = true;
  for (int k = n - 1; k >= 0; --k) {
    const double d = U(k, k);
    if (!(d > 0.0)) {
      ok = false;
      U(k, k) = d;  // left as is; the factor is not usable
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

void solve_mass_matrix(const Data& data, VectorRef x) noexcept {
  const MatrixX& U = data.Ltdl;
  const std::vector<int>& lambda = data.dof_parent;
  const int n = static_cast<int>(x.size());
  // L^T y = b: y_k is final once every descendant of k has been subtracted (descendants have larger index).
  for (int k = n - 1; k >= 0; --k)
    for (int i = lambda[k]; i >= 0; i = lambda[i]) x[i] -= U(i, k) * x[k];
  for (int k = 0; k < n; ++k) x[k] /= U(k, k);
  // L x = z: ancestors first.
  for (int k = 0; k < n; ++k)
    for (int i = lambda[k]; i >= 0; i = lambda[i]) x[k] -= U(i, k) * x[i];
}

void solve_mass_matrix_columns(const Data& data, Eigen::Ref<MatrixX> X) noexcept {
  for (Eigen::Index c = 0; c < X.cols(); ++c) {
    VectorRef x = X.col(c);
    solve_mass_matrix(data, x);
  }
}

const MatrixX& minverse_from_factor(Data& data) noexcept {
  // Minv = L^-1 D^-1 L^-T. Column c of L^-T: solve L^T y = e_c, nonzero only on c and its
  // ancestors (walked in decreasing index order); then Minv(:, c) = L^-1 (D^-1 y).
  const MatrixX& U = data.Ltdl;
  const std::vector<int>& lambda = data.dof_parent;
  const int n = static_cast<int>(U.rows());
  MatrixX& Mi = data.Minv;
  for (int c = 0; c < n; ++c) {
    auto x = Mi.col(c);
    x.setZero();
    x[c] = 1.0;
    for (int k = c; k >= 0; k = lambda[k])
      for (int i = lambda[k]; i >= 0; i = lambda[i]) x[i] -= U(i, k) * x[k];
    for (int k = c; k >= 0; k = lambda[k]) x[k] /= U(k, k);
    for (int k = 0; k < n; ++k)
      for (int i = lambda[k]; i >= 0; i = lambda[i]) x[k] -= U(i, k) * x[i];
  }
  return Mi;
}

const MatrixX& compute_minverse(const Model& model, Data& data, ConstVectorRef q) noexcept {
  crba(model, data, q);
  if (!factorize_mass_matrix(model, data)) {
    data.Minv.setConstant(std::numeric_limits<double>::quiet_NaN());
    return data.Minv;
  }
  return minverse_from_factor(data);
}

}  // namespace sinew
