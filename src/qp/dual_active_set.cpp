// SPDX-License-Identifier: BSD-3-Clause
// Goldfarb-Idnani dual active-set method (Goldfarb and Idnani 1983, Math. Prog. 27, 1-33;
// the same factorisation as Powell's ZQPCVX and quadprog).
//
//   H = L L^T,  J = L^-T Q = [J1 J2],  J^T N_W = [R; 0]       (N_W: normals of the working set W)
//   (J is stored transposed, so that J^T n for a sparse normal n is a few column operations)
//   EQP on W:   x = J1 R^-T b_W - J2 J2^T g,    u = R^-1 (R^-T b_W + J1^T g)
//   step for a violated constraint p (n_p^T x >= b_p), d = J^T n_p:
//     primal direction z = J2 d2,  dual direction r = R^-1 d1
//     full step t2 = -(n_p^T x - b_p) / z^T n_p,  partial step t1 = min_{j in W, r_j > 0} u_j / r_j
//     x += t z,  u -= t r,  u_p += t;  t = t2: add p to W;  t = t1: drop the blocking j
//   z = 0 and no r_j > 0 (j an inequality): the constraints are infeasible.
// Adding to W is one Householder reflection of J2, removing a column of Givens rotations on R
// and J (n^2 work each, no refactorisation).
//
// Semidefinite H: proximal point (Rockafellar 1976). Pass k solves the strictly convex QP with
// H + rho I and g - rho x_k, warm-started from pass k-1's working set with the same factor. The
// passes converge to a solution of the unregularised QP; the dual residual of the original QP
// after pass k is exactly rho |x_k+1 - x_k|, which is the stopping test. When H is singular and
// the solution is not unique, the method returns the solution closest (in the proximal sense) to
// the starting point, not the minimum-norm one.
//
// Redundant equalities (linearly dependent on the previous rows, as 4 contact points of one rigid
// foot) are left out of W; they must hold at the solution to Settings::feasibility_tol x 100
// (1e-8 by default), otherwise the problem is reported infeasible.
#include <algorithm>
#include <climits>
#include <cmath>
#include <string>

#include "sinew/error.hpp"
#include "sinew/qp/solver.hpp"

namespace sinew::qp {

namespace {
// Constraint codes (m_eq + m_in + n) are ints: the sizes are checked before anything is sized.
int checked_size(int n, int m_eq, int m_in) {
  auto range = [](const char* what, int v, int lo) {
    return std::string("qp::Solver: ") + what + " = " + std::to_string(v) + " is out of range [" + std::to_string(lo) +
           ", " + std::to_string(INT_MAX) + "]";
  };
  if (n < 1) throw ArgumentError(range("n", n, 1));
  if (m_eq < 0) throw ArgumentError(range("m_eq", m_eq, 0));
  if (m_in < 0) throw ArgumentError(range("m_in", m_in, 0));
  if (static_cast<long long>(n) + m_eq + m_in > INT_MAX)
    throw ArgumentError("qp::Solver: n + m_eq + m_in = " + std::to_string(static_cast<long long>(n) + m_eq + m_in) +
                        " is out of range [1, " + std::to_string(INT_MAX) + "]");
  return n;
}
}  // namespace

Solver::Solver(int n, int m_eq, int m_in)
    : Lw_(Matrix::Zero(checked_size(n, m_eq, m_in), n)), JT_(Matrix::Zero(n, n)), R_(Matrix::Zero(n, n)), max_me_(m_eq), max_mi_(m_in), gk_(Vector::Zero(n)), x_(Vector::Zero(n)), d_(Vector::Zero(n)),
      zdir_(Vector::Zero(n)), r_(Vector::Zero(n)), u_(Vector::Zero(n)), Cx_(Vector::Zero(m_in)),
      xprev_(Vector::Zero(n)), tmp_(Vector::Zero(n)), act_(IndexVector::Zero(n)), side_(IndexVector::Zero(n)),
      in_ws_(IndexVector::Zero(m_eq + m_in + n)), redundant_(IndexVector::Zero(m_eq)),
      warm_act_(IndexVector::Zero(n)), warm_side_(IndexVector::Zero(n)), ue_(Vector::Zero(m_eq)),
      ui_(Vector::Zero(m_in)), ub_(Vector::Zero(n)), f_(Vector::Zero(n)), e_(Vector::Zero(n)),
      xold_(Vector::Zero(n)), uold_(Vector::Zero(n)), xold2_(Vector::Zero(n)), uold2_(Vector::Zero(n)),
      Ax_(Vector::Zero(m_eq)), work_(Vector::Zero(std::max({n, m_eq, m_in}))),
      Hfull_(Matrix::Zero(n, n)), step_(Vector::Zero(n)) {}

// ---- constraint access: code k, side +1 (n^T x >= lo) or -1 (-n^T x >= -up) ----

void Solver::dual_direction(int k, int side) noexcept {
  const int n = n_;
  auto d = d_.head(n);
  if (k >= me_ + mi_) {  // a bound: n_k = +-e_i
    d = side * JT_.col(k - me_ - mi_).head(n);
    return;
  }
  const Matrix& M = k < me_ ? p_->A : p_->C;
  const int row = k < me_ ? k : k - me_;
  d.setZero();
  for (int j = 0; j < n; ++j)  // rows of C are sparse (friction pyramid: 2 entries)
    if (const double a = M(row, j); a != 0) d += a * JT_.col(j).head(n);
  if (side < 0) d = -d;
}

double Solver::normal_dot(int k, int side, const Vector& v) const noexcept {
  if (k < me_) return p_->A.row(k).dot(v.head(n_));
  if (k < me_ + mi_) return side * p_->C.row(k - me_).dot(v.head(n_));
  return side * v[k - me_ - mi_];
}

double Solver::rhs(int k, int side) const noexcept {
  if (k < me_) return p_->b[k];
  if (k < me_ + mi_) return side > 0 ? p_->l[k - me_] : -p_->u[k - me_];
  const int i = k - me_ - mi_;
  return side > 0 ? p_->x_min[i] : -p_->x_max[i];
}

double Solver::slack(int k, int side) const noexcept { return normal_dot(k, side, x_) - rhs(k, side); }

// ---- factorisation updates ----

bool Solver::factor(const Problem& p) noexcept {
  auto Lb = Lw_.topLeftCorner(n_, n_);
  const double hmax = std::max(1.0, p.H.diagonal().cwiseAbs().maxCoeff());
  rho_ = 0;
  bool ok = false;
  if (!settings.force_prox) {
    Lb.triangularView<Eigen::Lower>() = p.H.triangularView<Eigen::Lower>();
    Eigen::LLT<Eigen::Ref<Matrix>> llt(Lb);
    ok = llt.info() == Eigen::Success && Lb.diagonal().cwiseAbs2().minCoeff() > 1e-13 * hmax;
  }
  if (!ok) {
    rho_ = settings.prox_rho * hmax;
    Lb.triangularView<Eigen::Lower>() = p.H.triangularView<Eigen::Lower>();
    Lb.diagonal().array() += rho_;
    Eigen::LLT<Eigen::Ref<Matrix>> llt(Lb);
    if (llt.info() != Eigen::Success) return false;
  }
  auto JT = JT_.topLeftCorner(n_, n_);  // J^T = L^-1, lower triangular: column i from the trailing block
  JT.setZero();
  for (int i = 0; i < n_; ++i) {
    JT(i, i) = 1;
    Lb.bottomRightCorner(n_ - i, n_ - i).triangularView<Eigen::Lower>().solveInPlace(JT.col(i).tail(n_ - i));
  }
  q_ = 0;
  return true;
}

bool Solver::add_to_factor(int k, int side) noexcept {
  const int n = n_, q = q_;
  if (q >= n) return false;
  auto tail = d_.segment(q, n - q);
  if (!(tail.norm() > settings.dependency_tol * d_.head(n).norm())) return false;
  // one Householder reflection P of the columns of J2 maps d2 to (beta, 0, ..., 0)
  double tau = 0, beta = 0;
  tail.makeHouseholderInPlace(tau, beta);
  JT_.block(q, 0, n - q, n).applyHouseholderOnTheLeft(tail.tail(n - q - 1), tau, tmp_.data());
  R_.col(q).head(q) = d_.head(q);
  R_(q, q) = beta;
  act_[q] = k;
  side_[q] = side;
  in_ws_[k] = 1;
  ++q_;
  return true;
}

void Solver::remove_from_factor(int pos) noexcept {
  const int q = q_;
  auto JT = JT_.topLeftCorner(n_, n_);
  in_ws_[act_[pos]] = 0;
  for (int j = pos; j < q - 1; ++j) {
    R_.col(j).head(j + 2) = R_.col(j + 1).head(j + 2);
    act_[j] = act_[j + 1];
    side_[j] = side_[j + 1];
    u_[j] = u_[j + 1];
  }
  for (int j = pos; j < q - 1; ++j) {  // R is Hessenberg from column pos: zero R(j+1, j)
    Eigen::JacobiRotation<double> G;
    G.makeGivens(R_(j, j), R_(j + 1, j), &R_(j, j));
    R_(j + 1, j) = 0;
    if (j + 1 < q - 1) R_.middleCols(j + 1, q - 2 - j).applyOnTheLeft(j, j + 1, G.adjoint());
    JT.applyOnTheLeft(j, j + 1, G.adjoint());
  }
  --q_;
}

void Solver::primal_dual_from_factor() noexcept {
  const int n = n_, q = q_;
  const auto JT = JT_.topLeftCorner(n, n);
  const auto R = R_.topLeftCorner(q, q).triangularView<Eigen::Upper>();
  auto h = d_.head(n);
  h.noalias() = JT * gk_.head(n);  // J^T g
  auto w = zdir_.head(n);          // [R^-T b_W; -J2^T g]
  for (int j = 0; j < q; ++j) w[j] = rhs(act_[j], side_[j]);
  R.transpose().solveInPlace(w.head(q));
  w.tail(n - q) = -h.tail(n - q);
  x_.head(n).noalias() = JT.transpose() * w;
  u_.head(q) = w.head(q) + h.head(q);
  R.solveInPlace(u_.head(q));
}

bool Solver::build_working_set(bool warm) noexcept {
  n_redundant_ = 0;
  in_ws_.head(me_ + mi_ + n_).setZero();
  for (int i = 0; i < me_; ++i) {
    dual_direction(i, 1);
    if (!add_to_factor(i, 1)) redundant_[n_redundant_++] = i;
  }
  n_eq_active_ = q_;
  for (int j = 0; warm && j < warm_q_; ++j) {
    const int k = warm_act_[j], s = warm_side_[j];
    if (k >= me_ + mi_ && !p_->has_bounds()) continue;
    if (!std::isfinite(rhs(k, s))) continue;
    dual_direction(k, s);
    add_to_factor(k, s);  // a constraint now dependent on the others is simply left out
  }
  primal_dual_from_factor();
  drop_negative_multipliers();
  for (int j = 0; j < n_redundant_; ++j)
    if (std::abs(slack(redundant_[j], 1)) > 100 * settings.feasibility_tol * (1 + std::abs(p_->b[redundant_[j]])))
      return false;
  return true;
}

bool Solver::drop_negative_multipliers() noexcept {
  bool dropped = false;
  for (;;) {
    int worst = -1;
    for (int j = n_eq_active_; j < q_; ++j)
      if (u_[j] < 0 && (worst < 0 || u_[j] < u_[worst])) worst = j;
    if (worst < 0) return dropped;
    remove_from_factor(worst);
    ++iterations_;
    dropped = true;
    primal_dual_from_factor();
  }
}

bool Solver::most_violated(int& k, int& side) const noexcept {
  double worst = settings.feasibility_tol;
  k = -1;
  for (int i = 0; i < mi_; ++i) {
    if (in_ws_[me_ + i]) continue;
    const double c = Cx_[i];
    if (p_->l[i] - c > worst) worst = p_->l[i] - c, k = me_ + i, side = 1;
    if (c - p_->u[i] > worst) worst = c - p_->u[i], k = me_ + i, side = -1;
  }
  for (int i = 0; p_->has_bounds() && i < n_; ++i) {
    if (in_ws_[me_ + mi_ + i]) continue;
    if (p_->x_min[i] - x_[i] > worst) worst = p_->x_min[i] - x_[i], k = me_ + mi_ + i, side = 1;
    if (x_[i] - p_->x_max[i] > worst) worst = x_[i] - p_->x_max[i], k = me_ + mi_ + i, side = -1;
  }
  return k >= 0;
}

bool Solver::out_of_time() const noexcept {
  if (!std::isfinite(settings.time_limit)) return false;
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count() > settings.time_limit;
}

SolveStatus Solver::iterate() noexcept {
  const int n = n_;
  for (;;) {
    if (iterations_ >= settings.max_iterations) return SolveStatus::MaxIterations;
    if (out_of_time()) return SolveStatus::TimeLimit;
    Cx_.head(mi_).noalias() = p_->C * x_.head(n);
    int k = -1, side = 1;
    if (!most_violated(k, side)) return SolveStatus::Solved;
    double up = 0;  // multiplier of the candidate
    for (;;) {
      const int q = q_;
      dual_direction(k, side);
      zdir_.head(n).noalias() = JT_.block(q, 0, n - q, n).transpose() * d_.segment(q, n - q);
      r_.head(q) = d_.head(q);
      R_.topLeftCorner(q, q).triangularView<Eigen::Upper>().solveInPlace(r_.head(q));
      double t1 = kInf;
      int block = -1;
      for (int j = n_eq_active_; j < q; ++j)
        if (r_[j] > 0 && u_[j] / r_[j] < t1) t1 = u_[j] / r_[j], block = j;
      const bool dependent = q >= n || !(d_.segment(q, n - q).norm() > settings.dependency_tol * d_.head(n).norm());
      const double t2 = dependent ? kInf : -slack(k, side) / normal_dot(k, side, zdir_);
      if (block < 0 && dependent) return SolveStatus::Infeasible;
      const double t = std::min(t1, t2);
      if (!dependent) x_.head(n) += t * zdir_.head(n);
      u_.head(q) -= t * r_.head(q);
      up += t;
      ++iterations_;
      if (t2 <= t1) {  // full step: the candidate joins the working set
        add_to_factor(k, side);
        u_[q_ - 1] = up;
        break;
      }
      remove_from_factor(block);  // partial step: the blocking constraint leaves
      if (iterations_ >= settings.max_iterations) return SolveStatus::MaxIterations;
    }
  }
}

void Solver::fill_result(Result& r) const noexcept {
  r.x = x_.head(n_);
  r.y.setZero();
  r.z.setZero();
  r.w.setZero();
  r.active_in.setZero();
  r.active_bound.setZero();
  for (int j = 0; j < q_; ++j) {
    const int k = act_[j], s = side_[j];
    if (k < me_) r.y[k] = -u_[j];
    else if (k < me_ + mi_) r.z[k - me_] = -s * u_[j], r.active_in[k - me_] = -s;
    else r.w[k - me_ - mi_] = -s * u_[j], r.active_bound[k - me_ - mi_] = -s;
  }
}

bool Solver::recession_step(int passes) noexcept {
  const Problem& p = *p_;
  const int n = n_;
  auto d = d_.head(n);
  d = x_.head(n) - xprev_.head(n);
  auto prev = step_.head(n);
  const double dn = d.lpNorm<Eigen::Infinity>();
  const bool steady = passes >= 2 && (d - prev).lpNorm<Eigen::Infinity>() <= kSteadyStep * dn;
  prev = d;
  if (!steady || !(dn > 0)) return false;
  const double tol = kRecessionTolerance * dn;
  if (!(p.g.dot(d) < -tol * p.g.lpNorm<1>())) return false;  // the cost decreases along d
  auto Hd = zdir_.head(n);
  Hd.noalias() = p.H.selfadjointView<Eigen::Lower>() * d;
  if (Hd.lpNorm<Eigen::Infinity>() > tol * std::max(1.0, p.H.diagonal().cwiseAbs().maxCoeff())) return false;
  for (int i = 0; i < me_; ++i)
    if (std::abs(p.A.row(i).dot(d)) > tol * p.A.row(i).lpNorm<1>()) return false;
  for (int i = 0; i < mi_; ++i) {
    const double c = p.C.row(i).dot(d), s = tol * p.C.row(i).lpNorm<1>();
    if ((p.l[i] > -kInf && c < -s) || (p.u[i] < kInf && c > s)) return false;
  }
  for (int i = 0; p.has_bounds() && i < n; ++i)
    if ((p.x_min[i] > -kInf && d[i] < -tol) || (p.x_max[i] < kInf && d[i] > tol)) return false;
  return true;
}

SolveStatus Solver::solve(const Problem& p, Result& r) noexcept {
  r.iterations = r.prox_iterations = 0;
  // Refused input leaves the workspace and the warm start of the previous solve as they were.
  r.input = find_input_issue(p);
  if (!r.input && p.n() == 0) r.input = {"n is 0 (g is empty)", -1};
  if (!r.input && (p.n() > max_n() || p.m_eq() > max_m_eq() || p.m_in() > max_m_in()))
    r.input = {"the problem does not fit the solver's workspace (n, m_eq, m_in of the constructor)", -1};
  if (r.input) return r.status = SolveStatus::InvalidInput;
  start_ = std::chrono::steady_clock::now();
  iterations_ = 0;
  const bool warm = settings.warm_start && warm_valid_ && p.n() == n_ && p.m_eq() == me_ && p.m_in() == mi_;
  p_ = &p;
  n_ = p.n(), me_ = p.m_eq(), mi_ = p.m_in();
  if (r.x.size() != n_ || r.y.size() != me_ || r.z.size() != mi_) r = Result(n_, me_, mi_);
  r.refinements = -1;
  if (warm && factor_valid_ && settings.max_refinements > 0 && hot_start(r)) {
    fill_result(r);
    r.status = SolveStatus::Solved;
    kkt_residuals(p, r, work_);
    return r.status;
  }
  r.refinements = -1;  // refactored
  if (!factor(p)) {
    warm_valid_ = factor_valid_ = false;
    return r.status = SolveStatus::NotConvex;
  }
  if (!warm) xprev_.head(n_).setZero();
  else xprev_.head(n_) = x_.head(n_);
  gk_.head(n_) = p.g;
  if (rho_ > 0) gk_.head(n_) -= rho_ * xprev_.head(n_);
  SolveStatus s = build_working_set(warm) ? SolveStatus::Solved : SolveStatus::Infeasible;
  while (s == SolveStatus::Solved) {
    s = iterate();
    if (rho_ == 0 || s != SolveStatus::Solved) break;
    ++r.prox_iterations;
    if (rho_ * (x_.head(n_) - xprev_.head(n_)).lpNorm<Eigen::Infinity>() <= settings.dual_tol) break;
    if (recession_step(r.prox_iterations)) {
      s = SolveStatus::Unbounded;
      break;
    }
    if (r.prox_iterations >= settings.max_prox_iterations) {
      s = SolveStatus::MaxIterations;
      break;
    }
    xprev_.head(n_) = x_.head(n_);
    gk_.head(n_) = p.g - rho_ * xprev_.head(n_);
    primal_dual_from_factor();
    drop_negative_multipliers();
  }
  save_warm_set();  // the inequalities of the working set start the next solve
  warm_valid_ = s != SolveStatus::NotConvex && s != SolveStatus::Unbounded;
  factor_valid_ = s == SolveStatus::Solved && rho_ == 0;
  history_ = 0;
  fill_result(r);
  r.iterations = iterations_;
  r.status = s;
  kkt_residuals(p, r, work_);
  return s;
}

}  // namespace sinew::qp
