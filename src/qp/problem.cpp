// SPDX-License-Identifier: BSD-3-Clause
// Problem and Result construction, input checks, and the KKT residuals of a solution:
//   primal: max |A x - b|,  max(l - C x, C x - u, 0),  max(x_min - x, x - x_max, 0)
//   dual:   max |H x + g + A^T y + C^T z + w|
// Uses the caller's work vector (max(n, m_eq, m_in) entries), so nothing here allocates.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "sinew/error.hpp"
#include "sinew/qp/solver.hpp"

namespace sinew::qp {

Problem::Problem(int n, int m_eq, int m_in)
    : H(Matrix::Zero(n, n)), g(Vector::Zero(n)), A(Matrix::Zero(m_eq, n)), b(Vector::Zero(m_eq)),
      C(Matrix::Zero(m_in, n)), l(Vector::Constant(m_in, -kInf)), u(Vector::Constant(m_in, kInf)),
      x_min(Vector::Constant(n, -kInf)), x_max(Vector::Constant(n, kInf)) {}

Result::Result(int n, int m_eq, int m_in)
    : x(Vector::Zero(n)), y(Vector::Zero(m_eq)), z(Vector::Zero(m_in)), w(Vector::Zero(n)),
      active_in(IndexVector::Zero(m_in)), active_bound(IndexVector::Zero(n)) {}

namespace {
void expect(bool ok, const std::string& what) {
  if (!ok) throw ArgumentError("qp problem: " + what);
}
std::string short_number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}
std::string dims(Eigen::Index r, Eigen::Index c) { return std::to_string(r) + " x " + std::to_string(c); }
}  // namespace

namespace {
// x * 0 is 0 for a finite x and NaN for NaN or +-inf, so the sum is 0 exactly when every entry is
// finite: a vectorised reduction (Eigen's allFinite() is an element-by-element loop, 4x slower
// on a 72 x 72 H).
template <class M>
bool all_finite(const M& m) noexcept {
  return (m.array() * 0.0).sum() == 0.0;
}
// First row of M holding a non-finite entry (M is known not to be all finite).
int non_finite_row(const Matrix& M) noexcept {
  for (Eigen::Index i = 0; i < M.rows(); ++i)
    if (!M.row(i).allFinite()) return static_cast<int>(i);
  return -1;
}
int non_finite_entry(const Vector& v) noexcept {
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i])) return static_cast<int>(i);
  return -1;
}
// lo is finite or -inf, hi finite or +inf (NaN fails both), lo <= hi.
InputIssue check_sides(const Vector& lo, const Vector& hi, const char* bad_lo, const char* bad_hi,
                       const char* crossed) noexcept {
  for (Eigen::Index i = 0; i < lo.size(); ++i) {
    const double a = lo[i], b = hi[i];
    if (!(a < kInf)) return {bad_lo, static_cast<int>(i)};
    if (!(b > -kInf)) return {bad_hi, static_cast<int>(i)};
    if (a > b) return {crossed, static_cast<int>(i)};
  }
  return {};
}
}  // namespace

InputIssue find_input_issue(const Problem& p) noexcept {
  const Eigen::Index n = p.g.size();
  if (p.H.rows() != n || p.H.cols() != n) return {"H is not n x n (n: the entries of g)", -1};
  if (p.A.rows() != p.b.size() || p.A.cols() != n) return {"A is not m_eq x n (m_eq: the entries of b)", -1};
  if (p.C.rows() != p.l.size() || p.C.cols() != n) return {"C is not m_in x n (m_in: the entries of l)", -1};
  if (p.u.size() != p.l.size()) return {"u and l differ in size", -1};
  if (p.x_min.size() != p.x_max.size() || (p.x_min.size() != 0 && p.x_min.size() != n))
    return {"x_min and x_max need n entries each, or none", -1};
  // the entry-by-entry search for the index runs only on the way out
  if (!all_finite(p.H)) return {"H has a NaN or infinite entry", non_finite_row(p.H)};
  if (!all_finite(p.g)) return {"g has a NaN or infinite entry", non_finite_entry(p.g)};
  if (!all_finite(p.A)) return {"A has a NaN or infinite entry", non_finite_row(p.A)};
  if (!all_finite(p.b)) return {"b has a NaN or infinite entry", non_finite_entry(p.b)};
  if (!all_finite(p.C)) return {"C has a NaN or infinite entry", non_finite_row(p.C)};
  if (InputIssue e = check_sides(p.l, p.u, "l is not finite (NaN or +inf; -inf: no lower side)",
                                 "u is not finite (NaN or -inf; +inf: no upper side)", "l > u"))
    return e;
  return check_sides(p.x_min, p.x_max, "x_min is not finite (NaN or +inf; -inf: no lower bound)",
                     "x_max is not finite (NaN or -inf; +inf: no upper bound)", "x_min > x_max");
}

void Problem::check() const {
  const Eigen::Index nn = g.size();
  expect(H.rows() == nn && H.cols() == nn, "H is " + dims(H.rows(), H.cols()) + ", g has " + std::to_string(nn) + " entries");
  expect(A.cols() == nn && A.rows() == b.size(), "A is " + dims(A.rows(), A.cols()) + ", expected " + dims(b.size(), nn));
  expect(C.cols() == nn && C.rows() == l.size() && u.size() == l.size(),
         "C is " + dims(C.rows(), C.cols()) + " with " + std::to_string(l.size()) + " lower and " +
             std::to_string(u.size()) + " upper bounds, expected " + std::to_string(nn) + " columns");
  expect(x_min.size() == x_max.size() && (x_min.size() == 0 || x_min.size() == nn),
         "x_min and x_max need " + std::to_string(nn) + " entries each (or none)");
  if (const InputIssue e = find_input_issue(*this)) {
    const bool rows = e.what[0] != 'g' && e.what[0] != 'x';  // g, x_min, x_max: entries
    expect(false, std::string(e.what) + (e.index >= 0 ? (rows ? " (row " : " (entry ") + std::to_string(e.index) + ")" : ""));
  }
  // A strict upper triangle of zeros is the lower-triangle storage; anything else is a full
  // matrix, which must be the mirror of the lower triangle the solver reads.
  double scale = 0, asym = 0;
  Eigen::Index worst_i = 0, worst_j = 0;
  bool upper_zero = true;
  for (Eigen::Index j = 0; j < nn; ++j)
    for (Eigen::Index i = 0; i < nn; ++i) {
      scale = std::max(scale, std::abs(H(i, j)));
      if (i < j) {
        upper_zero = upper_zero && H(i, j) == 0.0;
        if (const double d = std::abs(H(i, j) - H(j, i)); d > asym) asym = d, worst_i = i, worst_j = j;
      }
    }
  expect(upper_zero || asym <= kSymmetryTolerance * scale,
         "H is not symmetric: H(" + std::to_string(worst_i) + ", " + std::to_string(worst_j) + ") - H(" +
             std::to_string(worst_j) + ", " + std::to_string(worst_i) + ") = " + short_number(asym) +
             ", beyond 1e-9 x max |H_ij| (give the full symmetric matrix or only its lower triangle)");
}

const char* to_string(SolveStatus s) noexcept {
  switch (s) {
    case SolveStatus::Solved: return "solved";
    case SolveStatus::Infeasible: return "infeasible";
    case SolveStatus::MaxIterations: return "max_iterations";
    case SolveStatus::TimeLimit: return "time_limit";
    case SolveStatus::NotConvex: return "not_convex";
    case SolveStatus::InvalidInput: return "invalid_input";
    case SolveStatus::Unbounded: return "unbounded";
  }
  return "unknown";
}

void kkt_residuals(const Problem& p, Result& r, Vector& work) noexcept {
  const int n = p.n(), me = p.m_eq(), mi = p.m_in();
  auto s = work.head(n);  // H x + g + A^T y + C^T z + w
  s.noalias() = p.H.selfadjointView<Eigen::Lower>() * r.x;
  r.objective = r.x.dot(0.5 * s + p.g);
  s += p.g + r.w;
  s.noalias() += p.A.transpose() * r.y;
  s.noalias() += p.C.transpose() * r.z;
  r.dual_residual = n ? s.cwiseAbs().maxCoeff() : 0.0;
  double primal = 0;
  auto Ax = work.head(me);
  Ax.noalias() = p.A * r.x;
  for (int i = 0; i < me; ++i) primal = std::max(primal, std::abs(Ax[i] - p.b[i]));
  auto Cx = work.head(mi);
  Cx.noalias() = p.C * r.x;
  for (int i = 0; i < mi; ++i) primal = std::max({primal, p.l[i] - Cx[i], Cx[i] - p.u[i]});
  for (int i = 0; i < (p.has_bounds() ? n : 0); ++i) primal = std::max({primal, p.x_min[i] - r.x[i], r.x[i] - p.x_max[i]});
  r.primal_residual = primal;
}

}  // namespace sinew::qp
