// SPDX-License-Identifier: BSD-3-Clause
// Problem and Result construction, input checks, and the KKT residuals of a solution:
//   primal: max |A x - b|,  max(l - C x, C x - u, 0),  max(x_min - x, x - x_max, 0)
//   dual:   max |H x + g + A^T y + C^T z + w|
// Uses the caller's work vector (max(n, m_eq, m_in) entries), so nothing here allocates.
#include <algorithm>
#include <cmath>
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
std::string dims(Eigen::Index r, Eigen::Index c) { return std::to_string(r) + " x " + std::to_string(c); }
}  // namespace

void Problem::check() const {
  const Eigen::Index nn = g.size();
  expect(H.rows() == nn && H.cols() == nn, "H is " + dims(H.rows(), H.cols()) + ", g has " + std::to_string(nn) + " entries");
  expect(A.cols() == nn && A.rows() == b.size(), "A is " + dims(A.rows(), A.cols()) + ", expected " + dims(b.size(), nn));
  expect(C.cols() == nn && C.rows() == l.size() && u.size() == l.size(),
         "C is " + dims(C.rows(), C.cols()) + " with " + std::to_string(l.size()) + " lower and " +
             std::to_string(u.size()) + " upper bounds, expected " + std::to_string(nn) + " columns");
  expect(x_min.size() == x_max.size() && (x_min.size() == 0 || x_min.size() == nn),
         "x_min and x_max need " + std::to_string(nn) + " entries each (or none)");
  expect(H.allFinite() && g.allFinite() && A.allFinite() && b.allFinite() && C.allFinite(),
         "H, g, A, b and C must be finite");
  for (Eigen::Index i = 0; i < l.size(); ++i)
    expect(!std::isnan(l[i]) && !std::isnan(u[i]) && l[i] <= u[i], "row " + std::to_string(i) + " of C has l > u");
  for (Eigen::Index i = 0; i < x_min.size(); ++i)
    expect(!std::isnan(x_min[i]) && !std::isnan(x_max[i]) && x_min[i] <= x_max[i],
           "bound " + std::to_string(i) + " has x_min > x_max");
}

const char* to_string(SolveStatus s) noexcept {
  switch (s) {
    case SolveStatus::Solved: return "solved";
    case SolveStatus::Infeasible: return "infeasible";
    case SolveStatus::MaxIterations: return "max_iterations";
    case SolveStatus::TimeLimit: return "time_limit";
    case SolveStatus::NotConvex: return "not_convex";
    case SolveStatus::InvalidInput: return "invalid_input";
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
