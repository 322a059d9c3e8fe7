// SPDX-License-Identifier: BSD-3-Clause
// Cascade of QPs for strict priorities (equations in include/sinew/qp/hierarchy.hpp).
// Variables of level k: [x (n); v (m_in(k))]. Rows of its QP, in order:
//   equalities:    hard A;  A_j (j < k) at b_j + e_j*
//   inequalities:  hard C;  C_j (j < k) within [l_j, u_j] + v_j*;  [C_k  -I] within [l_k, u_k]
#include "sinew/qp/hierarchy.hpp"

#include <algorithm>

#include "sinew/error.hpp"

namespace sinew::qp {

Hierarchy::Hierarchy(int n, int hard_eq, int hard_in, const std::vector<LevelSize>& sizes)
    : hard(n, hard_eq, hard_in), x(Vector::Zero(n)), n_(n) {
  if (n <= 0 || hard_eq < 0 || hard_in < 0) throw ArgumentError("Hierarchy: sizes must be positive");
  int eq = hard_eq, in = hard_in;
  for (const LevelSize& s : sizes) {
    if (s.m_eq < 0 || s.m_in < 0) throw ArgumentError("Hierarchy: a level has a negative size");
    levels.push_back({Matrix::Zero(s.m_eq, n), Vector::Zero(s.m_eq), Matrix::Zero(s.m_in, n),
                      Vector::Constant(s.m_in, -kInf), Vector::Constant(s.m_in, kInf)});
    const int nv = n + s.m_in;
    qp_.emplace_back(nv, eq, in + s.m_in);
    solvers_.emplace_back(nv, eq, in + s.m_in);
    results.emplace_back(nv, eq, in + s.m_in);
    residual.push_back(Vector::Zero(s.m_eq));
    slack.push_back(Vector::Zero(s.m_in));
    level_objective.push_back(0);
    eq += s.m_eq;
    in += s.m_in;
  }
}

void Hierarchy::reset() noexcept {
  for (Solver& s : solvers_) s.reset();
}

SolveStatus Hierarchy::solve() noexcept {
  const int n = n_, me0 = hard.m_eq(), mi0 = hard.m_in();
  for (std::size_t k = 0; k < levels.size(); ++k) {
    const Level& L = levels[k];
    Problem& p = qp_[k];
    const int mk = static_cast<int>(L.l.size());
    p.H.setZero();
    p.H.topLeftCorner(n, n).noalias() = L.A.transpose() * L.A;
    p.H.bottomRightCorner(mk, mk).setIdentity();
    p.g.setZero();
    p.g.head(n).noalias() = -L.A.transpose() * L.b;
    p.A.setZero();
    p.C.setZero();
    p.A.topLeftCorner(me0, n) = hard.A;
    p.b.head(me0) = hard.b;
    p.C.topLeftCorner(mi0, n) = hard.C;
    p.l.head(mi0) = hard.l;
    p.u.head(mi0) = hard.u;
    int eq = me0, in = mi0;
    for (std::size_t j = 0; j < k; ++j) {
      const Level& H = levels[j];
      const int me = static_cast<int>(H.b.size()), mi = static_cast<int>(H.l.size());
      p.A.block(eq, 0, me, n) = H.A;
      p.b.segment(eq, me) = H.b + residual[j];
      p.C.block(in, 0, mi, n) = H.C;
      p.l.segment(in, mi) = H.l + slack[j];
      p.u.segment(in, mi) = H.u + slack[j];
      eq += me, in += mi;
    }
    p.C.block(in, 0, mk, n) = L.C;
    p.C.block(in, n, mk, mk).diagonal().setConstant(-1);
    p.l.segment(in, mk) = L.l;
    p.u.segment(in, mk) = L.u;
    if (hard.has_bounds()) {
      p.x_min.head(n) = hard.x_min;
      p.x_max.head(n) = hard.x_max;
    }
    solvers_[k].settings = settings;
    Result& r = results[k];
    const SolveStatus s = solvers_[k].solve(p, r);
    if (s != SolveStatus::Solved) return s;
    x = r.x.head(n);
    residual[k].noalias() = L.A * x;
    residual[k] -= L.b;
    slack[k] = r.x.tail(mk);
    level_objective[k] = 0.5 * (residual[k].squaredNorm() + slack[k].squaredNorm());
  }
  return SolveStatus::Solved;
}

Vector nullspace_hierarchy(int n, const std::vector<Level>& levels, double rank_tol) {
  Vector x = Vector::Zero(n);
  Matrix N = Matrix::Identity(n, n);
  for (const Level& L : levels) {
    if (L.A.cols() != n) throw ArgumentError("nullspace_hierarchy: a level has " + std::to_string(L.A.cols()) + " columns, expected " + std::to_string(n));
    if (L.A.rows() == 0) continue;
    const Matrix M = L.A * N;
    Eigen::JacobiSVD<Matrix> svd(M, Eigen::ComputeThinU | Eigen::ComputeThinV);
    const double cut = rank_tol * std::max(1.0, L.A.norm());  // relative to A_k, not to A_k N (which may be all noise)
    Vector sinv = svd.singularValues();
    for (Eigen::Index i = 0; i < sinv.size(); ++i) sinv[i] = sinv[i] > cut ? 1 / sinv[i] : 0;
    const Matrix Mp = svd.matrixV() * sinv.asDiagonal() * svd.matrixU().transpose();
    x += Mp * (L.b - L.A * x);
    N -= Mp * M;
  }
  return x;
}

}  // namespace sinew::qp
