// SPDX-License-Identifier: BSD-3-Clause
// Hot start of the dual active-set solver (Solver::solve with warm_start): consecutive 1 kHz WBC
// problems differ little, so the factor of the previous tick's working set W (J, R for H_old,
// N_old) preconditions iterative refinement (Wilkinson 1963; Higham 2002, ch. 12) of the new
// problem's KKT system on W:
//   K_new [x; u] = [-g; b_W],   K = [H  -N_W; N_W^T  0],   [x; u] += K_old^-1 (residual)
// started from the extrapolation of the last three solutions. Working-set changes on the
// old factor follow the primal-dual active-set rule (Hintermueller, Ito and Kunisch 2002). The
// point is accepted only where the KKT conditions of the new QP hold (residual refine_tol, signs,
// feasibility), so the result is as exact as a fresh solve; anything else falls back to one.
#include <algorithm>
#include <cmath>

#include "sinew/qp/solver.hpp"

namespace sinew::qp {

// Hot start: the working set of the previous solve, refined on the new data with the old factor
//   f = N_W u - H x - g,  e = b_W - N_W^T x,   K_old [dx; du] = [f; e]:
//   dx = J1 R^-T e + J2 J2^T f,   du = R^-1 (R^-T e - J1^T f)
// Returns 0 when the KKT residual of W reaches refine_tol, 1 when it will not within
// max_refinements steps, 2 when W must change anyway (a multiplier or a violation beyond the error).
int Solver::refine(int& steps) noexcept {
  const Problem& p = *p_;
  const int n = n_, q = q_;
  const auto JT = JT_.topLeftCorner(n, n);
  const auto R = R_.topLeftCorner(q, q).triangularView<Eigen::Upper>();
  auto x = x_.head(n);
  auto f = f_.head(n);
  auto e = e_.head(q);
  auto ue = ue_.head(me_), ui = ui_.head(mi_), ub = ub_.head(n);
  double prev_res = kInf;
  for (int step = 0;; ++step) {
    ue.setZero(), ui.setZero(), ub.setZero();
    for (int j = 0; j < q; ++j) {
      const int k = act_[j];
      if (k < me_) ue[k] = u_[j];
      else if (k < me_ + mi_) ui[k - me_] = side_[j] * u_[j];
      else ub[k - me_ - mi_] = side_[j] * u_[j];
    }
    f.noalias() = Hfull_.topLeftCorner(n, n) * x;
    f = ub - f - p.g;
    f.noalias() += p.A.transpose() * ue;
    f.noalias() += p.C.transpose() * ui;
    Cx_.head(mi_).noalias() = p.C * x;
    Ax_.head(me_).noalias() = p.A * x;
    for (int j = 0; j < q; ++j) {
      const int k = act_[j], s = side_[j];
      const double nx = k < me_ ? Ax_[k] : k < me_ + mi_ ? s * Cx_[k - me_] : s * x[k - me_ - mi_];
      e[j] = rhs(k, s) - nx;
    }
    const double res = std::max(f.lpNorm<Eigen::Infinity>(), q ? e.lpNorm<Eigen::Infinity>() : 0.0);
    if (res <= settings.refine_tol) return 0;
    // give up early when the contraction seen so far cannot reach refine_tol in the steps left
    const int left = settings.max_refinements - step;
    if (left <= 0 || !std::isfinite(res)) return 1;
    if (step >= 2 && res > settings.refine_tol * std::pow(prev_res / res, left)) return 1;
    prev_res = res;
    if (res < 1e-6 && working_set_changes(1e3 * res)) return 2;
    auto h = d_.head(n);
    h.noalias() = JT * f;
    auto w = zdir_.head(n);
    w.head(q) = e;
    R.transpose().solveInPlace(w.head(q));
    w.tail(n - q) = h.tail(n - q);
    x.noalias() += JT.transpose() * w;
    r_.head(q) = w.head(q) - h.head(q);
    R.solveInPlace(r_.head(q));
    u_.head(q) += r_.head(q);
    ++steps;
  }
}

// The previous working set, refined; then up to Settings::max_hot_changes changes of it on the
// old factor (drop the most negative multiplier, else add the most violated constraint: the
// primal-dual active-set rule), each refined again. Accepted only when the KKT conditions of the
// new problem hold; otherwise the caller factors H and runs the dual method.
bool Solver::hot_start(Result& r) noexcept {
  const int n = n_;
  // start from the extrapolation of the last solutions that had this working set (up to 3:
  // quadratic), x1 the last one
  const int q = q_;
  for (int i = 0; i < n; ++i) {
    const double x1 = x_[i], x2 = xold_[i], x3 = xold2_[i];
    x_[i] = history_ >= 2 ? 3 * (x1 - x2) + x3 : history_ == 1 ? 2 * x1 - x2 : x1;
    xold2_[i] = x2, xold_[i] = x1;
  }
  for (int j = 0; j < q; ++j) {
    const double u1 = u_[j], u2 = uold_[j], u3 = uold2_[j];
    u_[j] = history_ >= 2 ? 3 * (u1 - u2) + u3 : history_ == 1 ? 2 * u1 - u2 : u1;
    uold2_[j] = u2, uold_[j] = u1;
  }
  const int history = history_;
  history_ = 0;
  // H from its lower triangle, once: a plain product per step is faster than a symmetric one
  Hfull_.topLeftCorner(n, n) = p_->H.selfadjointView<Eigen::Lower>();
  int steps = 0, changes = 0;
  for (;;) {
    const int st = refine(steps);
    if (st == 1) return give_up(changes);
    if (st == 0 && !working_set_changes(0)) break;
    if (changes == settings.max_hot_changes) return give_up(changes);
    int worst = -1;
    for (int j = n_eq_active_; j < q_; ++j)
      if (u_[j] < 0 && (worst < 0 || u_[j] < u_[worst])) worst = j;
    if (worst >= 0) {
      remove_from_factor(worst);
    } else {
      int k = -1, side = 1;
      if (!most_violated(k, side)) return give_up(changes);
      dual_direction(k, side);
      if (!add_to_factor(k, side)) return give_up(changes);
      u_[q_ - 1] = 0;
    }
    ++changes;
  }
  const Problem& p = *p_;
  for (int j = 0; j < n_redundant_; ++j)
    if (std::abs(p.A.row(redundant_[j]).dot(x_.head(n)) - p.b[redundant_[j]]) > 100 * settings.feasibility_tol * (1 + std::abs(p.b[redundant_[j]])))
      return false;
  r.refinements = steps;
  r.iterations = changes;
  if (changes > 0) save_warm_set();
  history_ = changes == 0 ? std::min(history + 1, 2) : 0;
  return true;
}

// A failed hot start hands its working set, changed towards the new optimum, to the dual method.
bool Solver::give_up(int changes) noexcept {
  if (changes > 0) save_warm_set();
  return false;
}

void Solver::save_warm_set() noexcept {
  warm_q_ = 0;
  for (int j = n_eq_active_; j < q_; ++j) warm_act_[warm_q_] = act_[j], warm_side_[warm_q_++] = side_[j];
}

// A multiplier of an active inequality below -margin, or an inactive constraint violated by more
// than max(margin, feasibility_tol) at x_ (Cx_ must hold C x_).
bool Solver::working_set_changes(double margin) noexcept {
  for (int j = n_eq_active_; j < q_; ++j)
    if (u_[j] < -margin) return true;
  const double tol = settings.feasibility_tol;
  settings.feasibility_tol = std::max(tol, margin);
  int k = -1, side = 1;
  const bool violated = most_violated(k, side);
  settings.feasibility_tol = tol;
  return violated;
}

}  // namespace sinew::qp
