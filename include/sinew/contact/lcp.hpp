// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Lemke's complementary pivoting method for the linear complementarity problem LCP(M, q):
//   find z >= 0 with w = M z + q >= 0 and z^T w = 0
// (Lemke 1965; Cottle, Pang and Stone 1992, "The Linear Complementarity Problem", section 4.4).
// With the covering vector e = 1 and the artificial variable z0, the almost-complementary path
// from (z = 0, z0 = -min q) either drives z0 out of the basis (a solution) or ends on a
// secondary ray, which for a copositive-plus M (contact LCPs are) proves the LCP infeasible.
// The tableau is preallocated: no allocation in lemke().
#include <vector>

#include "sinew/contact/types.hpp"

namespace sinew::contact {

struct LemkeWorkspace {
  using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  explicit LemkeWorkspace(int max_n = 0);
  int max_n = 0;
  RowMajorMatrix T;        ///< max_n x (2 max_n + 2): [I  -M  -e  q] after pivoting (row operations)
  std::vector<int> basis;  ///< basic variable of each row: w_i = i, z_i = n + i, z0 = 2 n
  VectorX cover;           ///< max_n: scratch for a covering vector
  RowMajorMatrix B;        ///< max_n square: the final basis, to recompute the solution
  VectorX x;               ///< max_n
  int pivots = 0;          ///< of the last solve
};

/// Solves LCP(M, q) (n = q.size() <= ws.max_n) into z. Returns Converged, Infeasible (ray
/// termination), MaxIterations (more than max_pivots pivots) or NumericalFailure (sizes,
/// non-finite data, or a final basis whose solution, recomputed from M and q, violates
/// w >= 0 by more than 1e-9 (1 + |q|): a wrong pivot on a degenerate path).
SolveStatus lemke(const Eigen::Ref<const MatrixX>& M, const Eigen::Ref<const VectorX>& q, Eigen::Ref<VectorX> z,
                  LemkeWorkspace& ws, int max_pivots) noexcept;
/// Same with the covering vector d > 0 instead of e = 1 (a different almost-complementary path:
/// the way out of a degenerate path that ends on a false ray in floating point), and pivoting
/// on M + diag(shift) (a regularisation that steers the path of a degenerate LCP); the final
/// basis's solution is then computed from M itself when that basis is regular and feasible,
/// from M + diag(shift) otherwise. Empty d or shift: e = 1, no shift.
SolveStatus lemke(const Eigen::Ref<const MatrixX>& M, const Eigen::Ref<const VectorX>& q, Eigen::Ref<VectorX> z,
                  LemkeWorkspace& ws, int max_pivots, const Eigen::Ref<const VectorX>& d,
                  const Eigen::Ref<const VectorX>& shift) noexcept;

}  // namespace sinew::contact
