// SPDX-License-Identifier: BSD-3-Clause
// Cascade of QPs for strict priorities (equations in include/sinew/qp/hierarchy.hpp).
// Variables of level k: [x (n); v (m_in(k))]. Rows of its QP, in order:
//   equalities:    hard A
//   inequalities:  hard C;  per level j < k: A_j within b_j + e_j* +- pin_tolerance (1 + |b_j + e_j*|),
//                  C_j within [l_j, u_j] + v_j*;  then [C_k  -I] within [l_k, u_k]
// The higher levels' equality rows are pinned to a band of relative width pin_tolerance rather than
// exactly: with many pinned rows (a posture level under a CoM and a hand level, with the hard
// dynamics) they are dependent, each off by the round-off of the level that set it, and exact
// pins would make the set inconsistent for the solver.
#include "sinew/qp/hierarchy.hpp"

#include <algorithm>
#include <cmath>

#include "sinew/error.hpp"

namespace sinew::qp {

Hierarchy::Hierarchy(int n, int hard_eq, int hard_in, const std::vector<LevelSize>& sizes)
    : hard(n, hard_eq, hard_in), x(Vector::Zero(n)), n_(n) {
  if (n <= 0 || hard_eq < 0 || hard_in < 0) throw ArgumentError("Hierarchy: sizes must be positive");
  int in = hard_in;  // rows of the higher levels, pinned as inequalities
  for (const LevelSize& s : sizes) {
    if (s.m_eq < 0 || s.m_in < 0) throw ArgumentError("Hierarchy: a level has a negative size");
    levels.push_back({Matrix::Zero(s.m_eq, n), Vector::Zero(s.m_eq), Matrix::Zero(s.m_in, n),
                      Vector::Constant(s.m_in, -kInf), Vector::Constant(s.m_in, kInf)});
    const int nv = n + s.m_in;
    qp_.emplace_back(nv, hard_eq, in + s.m_in);
    solvers_.emplace_back(nv, hard_eq, in + s.m_in);
    results.emplace_back(nv, hard_eq, in + s.m_in);
    residual.push_back(Vector::Zero(s.m_eq));
    slack.push_back(Vector::Zero(s.m_in));
    level_objective.push_back(0);
    in += s.m_eq + s.m_in;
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
    if (level_damping > 0.0) p.H.topLeftCorner(n, n).diagonal().array() += level_damping * std::max(1.0, p.H.diagonal().head(n).maxCoeff());
    p.H.bottomRightCorner(mk, mk).setIdentity();
    p.g.setZero();
    p.g.head(n).noalias() = -L.A.transpose() * L.b;
    p.A.setZero();
    p.C.setZero();
    p.A.leftCols(n) = hard.A;
    p.b.head(me0) = hard.b;
    p.C.topLeftCorner(mi0, n) = hard.C;
    p.l.head(mi0) = hard.l;
    p.u.head(mi0) = hard.u;
    int in = mi0;
    for (std::size_t j = 0; j < k; ++j) {
      const Level& H = levels[j];
      const int me = static_cast<int>(H.b.size()), mi = static_cast<int>(H.l.size());
      p.C.block(in, 0, me, n) = H.A;
      for (int i = 0; i < me; ++i) {  // A_j x = b_j + e_j*, within pin_tolerance
        const double t = H.b[i] + residual[j][i], w = pin_tolerance * (1.0 + std::abs(t));
        p.l[in + i] = t - w, p.u[in + i] = t + w;
      }
      in += me;
      p.C.block(in, 0, mi, n) = H.C;
      p.l.segment(in, mi) = H.l + slack[j];
      p.u.segment(in, mi) = H.u + slack[j];
      in += mi;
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
    // Every level so far gets its residual and slack at this x, so that the reported figures
    // are those of the solution and the next level's pins are centred on a point that meets
    // them all (each level moves the earlier residuals inside their bands, by round-off).
    for (std::size_t j = 0; j <= k; ++j) {
      const Level& P = levels[j];
      residual[j].noalias() = P.A * x;
      residual[j] -= P.b;
      slack[j].noalias() = P.C * x;
      for (Eigen::Index i = 0; i < slack[j].size(); ++i) {
        const double c = slack[j][i];
        slack[j][i] = c - std::clamp(c, P.l[i], P.u[i]);
      }
      level_objective[j] = 0.5 * (residual[j].squaredNorm() + slack[j].squaredNorm());
    }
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
