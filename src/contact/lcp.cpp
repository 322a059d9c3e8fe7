// SPDX-License-Identifier: BSD-3-Clause
// Lemke's complementary pivoting; equations in include/sinew/contact/lcp.hpp (Cottle, Pang and
// Stone 1992, section 4.4). Tableau rows: w - M z - e z0 = q, i.e. columns [w | z | z0 | rhs].
// Ratio test: the smallest ratio, the first row among ties unless z0 can leave (then it does).
#include "sinew/contact/lcp.hpp"

#include <cmath>

namespace sinew::contact {

LemkeWorkspace::LemkeWorkspace(int n)
    : max_n(n), T(MatrixX::Zero(n, 2 * n + 2)), basis(n, 0), cover(VectorX::Ones(n)), B(MatrixX::Zero(n, n)),
      x(VectorX::Zero(n)) {}

namespace {

void pivot(LemkeWorkspace::RowMajorMatrix& T, int n, int row, int col) {
  const int cols = 2 * n + 2;
  auto pr = T.row(row).head(cols);
  pr /= T(row, col);
  for (int i = 0; i < n; ++i) {
    if (i == row) continue;
    const double f = T(i, col);
    if (f != 0.0) T.row(i).head(cols) -= f * pr;
  }
}

// The solution of the final basis recomputed from M + diag(shift) and q (B x = q, B's columns
// e_j for a basic w_j, -(M + shift) e_j for a basic z_j; Gaussian elimination with partial
// pivoting), if B is regular and the solution has w >= 0 to round-off.
bool basic_solution(const Eigen::Ref<const MatrixX>& M, const Eigen::Ref<const VectorX>& shift,
                    const Eigen::Ref<const VectorX>& q, Eigen::Ref<VectorX> z, LemkeWorkspace& ws) {
  const int n = static_cast<int>(q.size());
  const auto Mij = [&](int i, int j) { return M(i, j) + (i == j && shift.size() ? shift[i] : 0.0); };
  LemkeWorkspace::RowMajorMatrix& B = ws.B;
  double scale = 0.0;
  for (int i = 0; i < n; ++i) {
    const int b = ws.basis[i];
    for (int r = 0; r < n; ++r) B(r, i) = b < n ? (r == b ? 1.0 : 0.0) : -Mij(r, b - n);
    ws.x[i] = q[i];
    scale = std::max(scale, B.col(i).head(n).cwiseAbs().maxCoeff());
  }
  for (int c = 0; c < n; ++c) {
    int p = c;
    for (int r = c + 1; r < n; ++r)
      if (std::abs(B(r, c)) > std::abs(B(p, c))) p = r;
    if (!(std::abs(B(p, c)) > 1e-13 * scale)) return false;  // singular basis
    if (p != c) B.row(p).head(n).swap(B.row(c).head(n)), std::swap(ws.x[p], ws.x[c]);
    for (int r = c + 1; r < n; ++r) {
      const double f = B(r, c) / B(c, c);
      if (f == 0.0) continue;
      B.row(r).segment(c, n - c) -= f * B.row(c).segment(c, n - c);
      ws.x[r] -= f * ws.x[c];
    }
  }
  for (int c = n - 1; c >= 0; --c) {
    double v = ws.x[c];
    for (int j = c + 1; j < n; ++j) v -= B(c, j) * ws.x[j];
    ws.x[c] = v / B(c, c);
  }
  const double qs = 1.0 + q.lpNorm<Eigen::Infinity>();
  z.setZero();
  for (int i = 0; i < n; ++i) {
    if (ws.basis[i] < n) continue;
    if (ws.x[i] < -1e-9 * qs) return false;
    z[ws.basis[i] - n] = std::max(0.0, ws.x[i]);
  }
  if (!z.allFinite()) return false;
  for (int i = 0; i < n; ++i) {
    double w = q[i];
    for (int j = 0; j < n; ++j) w += Mij(i, j) * z[j];
    if (w < -1e-9 * qs) return false;
  }
  return true;
}

// The final tableau's own solution (z of the basic rows, the right-hand side), accepted when it
// solves the LCP of M itself to 1e-11 of |q| (w >= 0, z >= 0, w_i z_i = 0): the O(n^2) check
// that spares the O(n^3) recomputation of basic_solution on well-conditioned paths.
bool tableau_solution(const Eigen::Ref<const MatrixX>& M, const Eigen::Ref<const VectorX>& q, Eigen::Ref<VectorX> z,
                      const LemkeWorkspace& ws) {
  const int n = static_cast<int>(q.size()), rhs = 2 * n + 1;
  const double tol = 1e-11 * (1.0 + q.lpNorm<Eigen::Infinity>());
  z.setZero();
  for (int i = 0; i < n; ++i) {
    const int b = ws.basis[i];
    if (b < n || b >= 2 * n) continue;
    const double v = ws.T(i, rhs);
    if (!(v >= -tol)) return false;
    z[b - n] = std::max(0.0, v);
  }
  for (int i = 0; i < n; ++i) {
    const double w = M.row(i).dot(z) + q[i];
    if (w < -tol || std::abs(w) * z[i] > tol * (1.0 + z[i])) return false;
  }
  return true;
}

}  // namespace

SolveStatus lemke(const Eigen::Ref<const MatrixX>& M, const Eigen::Ref<const VectorX>& q, Eigen::Ref<VectorX> z,
                  LemkeWorkspace& ws, int max_pivots) noexcept {
  return lemke(M, q, z, ws, max_pivots, ws.cover.head(0), ws.cover.head(0));
}

SolveStatus lemke(const Eigen::Ref<const MatrixX>& M, const Eigen::Ref<const VectorX>& q, Eigen::Ref<VectorX> z,
                  LemkeWorkspace& ws, int max_pivots, const Eigen::Ref<const VectorX>& d,
                  const Eigen::Ref<const VectorX>& shift) noexcept {
  const int n = static_cast<int>(q.size());
  ws.pivots = 0;
  if (n > ws.max_n || M.rows() != n || M.cols() != n || z.size() != n) return SolveStatus::NumericalFailure;
  if (d.size() != 0 && (d.size() != n || !(d.minCoeff() > 0.0))) return SolveStatus::NumericalFailure;
  if (shift.size() != 0 && shift.size() != n) return SolveStatus::NumericalFailure;
  const auto cover = [&](int i) { return d.size() == 0 ? 1.0 : d[i]; };
  z.setZero();
  if (n == 0) return SolveStatus::Converged;
  if (!M.allFinite() || !q.allFinite()) return SolveStatus::NumericalFailure;
  int r = 0;
  for (int i = 1; i < n; ++i)
    if (q[i] / cover(i) < q[r] / cover(r)) r = i;
  if (q[r] >= 0.0) return SolveStatus::Converged;  // z = 0 solves it
  // T = [I  -(M + shift)  -d  q]; only the first n rows and 2 n + 2 columns are used
  const int z0 = 2 * n, rhs = 2 * n + 1;
  LemkeWorkspace::RowMajorMatrix& T = ws.T;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) T(i, j) = i == j ? 1.0 : 0.0;
    for (int j = 0; j < n; ++j) T(i, n + j) = -M(i, j);
    if (shift.size()) T(i, n + i) -= shift[i];
    T(i, z0) = -cover(i);
    T(i, rhs) = q[i];
    ws.basis[i] = i;
  }
  double scale = 0.0;
  for (int i = 0; i < n; ++i) scale = std::max(scale, M.row(i).cwiseAbs().maxCoeff());
  const double tol = 1e-12 * std::max(1.0, scale);
  pivot(T, n, r, z0);
  int leaving = ws.basis[r];
  ws.basis[r] = z0;
  ws.pivots = 1;
  while (true) {
    const int entering = leaving < n ? n + leaving : leaving - n;  // complement of the leaver
    int row = -1;
    double best = INFINITY;
    for (int i = 0; i < n; ++i) {
      const double a = T(i, entering);
      if (a <= tol) continue;
      const double ratio = T(i, rhs) / a;
      const bool tie = row >= 0 && std::abs(ratio - best) <= 1e-12 * (1.0 + std::abs(best));
      if (row < 0 || (!tie && ratio < best) || (tie && ws.basis[i] == z0)) {
        row = i;
        best = ratio;
      }
    }
    if (row < 0) return SolveStatus::Infeasible;  // secondary ray
    if (++ws.pivots > max_pivots) return SolveStatus::MaxIterations;
    pivot(T, n, row, entering);
    leaving = ws.basis[row];
    ws.basis[row] = entering;
    if (leaving == z0) break;
  }
  // The tableau has accumulated the round-off of every pivot: keep its solution if it checks,
  // else recompute the final basis's solution, from M itself first (the shift only steered the
  // path), and check it.
  if (tableau_solution(M, q, z, ws)) return SolveStatus::Converged;
  if (shift.size() && basic_solution(M, ws.cover.head(0), q, z, ws)) return SolveStatus::Converged;
  if (basic_solution(M, shift, q, z, ws)) return SolveStatus::Converged;
  z.setZero();
  return SolveStatus::NumericalFailure;  // a wrong pivot on a degenerate path
}

}  // namespace sinew::contact
