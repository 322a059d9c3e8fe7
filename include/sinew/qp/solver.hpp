// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Dense QP solver: Goldfarb-Idnani dual active set (Goldfarb and Idnani 1983, "A numerically
// stable dual method for solving strictly convex quadratic programs", Math. Prog. 27).
//
// Why a dual active-set method: the result is exact (KKT to rounding), the start needs no
// feasible point (the unconstrained minimiser is dual feasible), every step keeps the working
// set linearly independent, so degenerate and redundant constraints (four friction rows and a
// bound active at one unloaded contact corner, rank-deficient contact equalities) are handled by
// the same drop/add rule, and infeasibility shows up as a dual ray. Warm start: the previous
// working set is factored at once and multipliers of the wrong sign are removed, which leaves a
// dual-feasible point; a 1 kHz WBC tick then needs 0 to 3 changes.
//
// Hot start (warm_start, strictly convex H): consecutive WBC problems differ little, so the
// factor of the previous tick's working set is first used as the preconditioner of iterative
// refinement on the new problem's KKT system for that working set,
//   K_new [x; u] = [-g; b_W],   [x; u] += K_old^-1 (residual),
// up to Settings::max_refinements steps. When the KKT residual reaches Settings::refine_tol, the
// multipliers have the right signs and no other constraint is violated, that point is the exact
// optimum of the new QP (its KKT conditions hold). A few working-set changes are tried on the old
// factor too (primal-dual active-set rule, each EQP refined again). When that does not end at a
// point satisfying the KKT conditions, H is factored and the dual active-set method runs from
// the previous working set. Result::refinements tells which.
//
// Input (Solver::solve, every call): find_input_issue (problem.hpp), one pass over the data, then
// the workspace sizes; a refused problem returns InvalidInput with Result::input naming the block
// and row, without allocating, throwing or touching the workspace and warm start. H is read by its
// lower triangle only (the WBC controller and the hierarchy accumulate into that triangle alone),
// so its symmetry is not a question for solve; Problem::check tests it for full matrices.
//
// Unbounded (semidefinite H only): when the proximal passes take the same step d twice (to
// kSteadyStep, relative) and d is a ray of the problem, to kRecessionTolerance relative to |d|:
//   H d = 0,  A d = 0,  C_i d >= 0 for a finite l_i, <= 0 for a finite u_i, the same for the
//   bounds,  g^T d < 0,
// then from the feasible iterate x the objective along x + t d is f(x) + t g^T d -> -inf.
//
// The factorisation is J = L^-T Q, R with  H = L L^T  and  J^T N_W = [R; 0]  (N_W: normals of
// the working set). The workspace is sized once by the constructor; solve() does not allocate.
#include <chrono>

#include "sinew/qp/problem.hpp"

namespace sinew::qp {

class Solver {
 public:
  /// Workspace for problems with at most n variables, m_eq equalities and m_in rows. Throws
  /// sinew::ArgumentError naming the size and its range: n >= 1, m_eq, m_in >= 0, n + m_eq + m_in
  /// at most INT_MAX.
  Solver(int n, int m_eq, int m_in);
  static constexpr double kSteadyStep = 1e-6;           ///< unbounded test: |d_k - d_k-1| / |d_k|
  static constexpr double kRecessionTolerance = 1e-9;   ///< unbounded test: ray conditions, relative
  Settings settings;

  /// Solves p (its sizes must fit the workspace) into r (sized by Result(n, m_eq, m_in)).
  /// With settings.warm_start, starts from the previous solve's working set when sizes match.
  /// Input the solver refuses: InvalidInput, r.input says why; of r only status, input and the
  /// iteration counts (0) are written.
  SolveStatus solve(const Problem& p, Result& r) noexcept;
  /// Forget the previous working set (the next solve is cold).
  void reset() noexcept { warm_q_ = 0; warm_valid_ = factor_valid_ = false; }

  int max_n() const { return static_cast<int>(JT_.rows()); }
  int max_m_eq() const { return max_me_; }
  int max_m_in() const { return max_mi_; }

 private:
  // Constraint code k: [0, me) equality rows, [me, me+mi) rows of C, [me+mi, me+mi+n) bounds.
  // side +1: the lower side  n^T x >= lo;  side -1: the upper side  -n^T x >= -up.
  bool factor(const Problem& p) noexcept;
  void dual_direction(int k, int side) noexcept;        // d = J^T n_k
  double normal_dot(int k, int side, const Vector& v) const noexcept;
  double slack(int k, int side) const noexcept;         // n^T x - b (negative: violated)
  bool add_to_factor(int k, int side) noexcept;         // append (d = J^T n_k); false if dependent
  double rhs(int k, int side) const noexcept;
  void remove_from_factor(int pos) noexcept;
  void primal_dual_from_factor() noexcept;              // x, u of the EQP on the working set
  bool build_working_set(bool warm) noexcept;           // equalities, then the warm set
  bool drop_negative_multipliers() noexcept;
  SolveStatus iterate() noexcept;                            // the Goldfarb-Idnani loop
  bool hot_start(Result& r) noexcept;                   // refinement with the previous factor
  int refine(int& steps) noexcept;
  void save_warm_set() noexcept;
  bool give_up(int changes) noexcept;
  bool working_set_changes(double margin) noexcept;
  bool most_violated(int& k, int& side) const noexcept;
  bool out_of_time() const noexcept;
  bool recession_step(int passes) noexcept;             // the last proximal step is a ray
  void fill_result(Result& r) const noexcept;

  const Problem* p_ = nullptr;
  int n_ = 0, me_ = 0, mi_ = 0;
  Matrix Lw_;        // Cholesky workspace (n x n)
  Matrix JT_, R_;    // J^T and R, n x n
  int max_me_, max_mi_;
  Vector gk_;        // gradient of the current (proximal) problem
  Vector x_, d_, zdir_, r_, u_, Cx_, xprev_, tmp_;
  double rho_ = 0;
  IndexVector act_, side_;   // working set (q entries)
  IndexVector in_ws_;        // per constraint code: 1 when in the working set
  int q_ = 0, n_eq_active_ = 0;
  IndexVector redundant_;    // equality rows left out as linearly dependent
  int n_redundant_ = 0;
  IndexVector warm_act_, warm_side_;
  int warm_q_ = 0;
  bool warm_valid_ = false;
  bool factor_valid_ = false;  // JT_, R_, act_ hold a factor of a previous problem's working set
  Vector ue_, ui_, ub_, f_, e_;  // hot start: multipliers by constraint, KKT residuals
  Vector xold_, uold_, xold2_, uold2_;  // hot start: the two solutions before the last one
  int history_ = 0;                      // how many of them had the current working set
  Vector Ax_;
  Vector work_;  // kkt_residuals: max(n, m_eq, m_in)
  Matrix Hfull_;  // hot start: H with both triangles
  Vector step_;   // unbounded test: the previous proximal step
  int iterations_ = 0;
  std::chrono::steady_clock::time_point start_;
};

/// Residuals and objective of r.x with multipliers (r.y, r.z, r.w) for p, into r; work needs at
/// least max(n, m_eq, m_in) entries (no allocation).
void kkt_residuals(const Problem& p, Result& r, Vector& work) noexcept;

}  // namespace sinew::qp
