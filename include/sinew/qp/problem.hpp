// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A dense convex QP, its settings and its result (the qp layer: Eigen only, no robot types).
//   minimise 1/2 x^T H x + g^T x
//   subject to  A x = b,   l <= C x <= u,   x_min <= x <= x_max
// Any part may be absent (zero rows, or empty bound vectors); one-sided rows and bounds use
// -inf / +inf: a lower side (l, x_min) is finite or -inf, an upper side (u, x_max) finite or +inf.
// H is symmetric positive semidefinite and stored by its lower triangle: the solver reads the
// lower triangle only and the matrix it minimises with is that triangle mirrored (docs/qp.md).
// Multipliers follow  H x + g + A^T y + C^T z + w = 0,  with z_i, w_i >= 0 on an active upper
// side and <= 0 on an active lower side.
#include <Eigen/Dense>
#include <limits>

namespace sinew::qp {

using Matrix = Eigen::MatrixXd;
using Vector = Eigen::VectorXd;
using IndexVector = Eigen::VectorXi;
inline constexpr double kInf = std::numeric_limits<double>::infinity();

struct Problem {
  Matrix H;             ///< n x n, symmetric PSD (lower triangle read)
  Vector g;             ///< n
  Matrix A;             ///< m_eq x n
  Vector b;             ///< m_eq
  Matrix C;             ///< m_in x n
  Vector l, u;          ///< m_in each (entries may be infinite)
  Vector x_min, x_max;  ///< n each, or empty for no bounds

  Problem() = default;
  /// All blocks sized (H = 0, everything unbounded); fill the values afterwards.
  Problem(int n, int m_eq, int m_in);
  int n() const { return static_cast<int>(g.size()); }
  int m_eq() const { return static_cast<int>(b.size()); }
  int m_in() const { return static_cast<int>(l.size()); }
  bool has_bounds() const { return x_min.size() > 0; }
  /// Throws sinew::ArgumentError naming the first block whose size or values are wrong (the
  /// checks of find_input_issue), or when H is a full matrix that is not symmetric: its strict
  /// upper triangle is not all zero and differs from the lower one by more than
  /// kSymmetryTolerance * max |H_ij|. Allocates (the message): for loaders and bindings.
  void check() const;
};

/// Relative tolerance of Problem::check's symmetry test (see there).
inline constexpr double kSymmetryTolerance = 1e-9;

/// The first defect of a problem that Solver::solve refuses (SolveStatus::InvalidInput).
struct InputIssue {
  const char* what = nullptr;  ///< static text naming the block and the defect; nullptr: none
  int index = -1;              ///< row (matrices, l, u, b) or entry (g, bounds) concerned; -1: the whole block
  explicit operator bool() const noexcept { return what != nullptr; }
};

/// Sizes consistent (H n x n, A m_eq x n, C and u with m_in rows, bounds n or none), every entry
/// of H, g, A, b, C finite, l finite or -inf, u finite or +inf, l <= u, the same for x_min,
/// x_max. One pass over the data, O(n^2 + (m_eq + m_in) n), no allocation, no throw.
InputIssue find_input_issue(const Problem& p) noexcept;

enum class SolveStatus {
  Solved,            ///< KKT conditions hold to the tolerances
  Infeasible,        ///< the constraints have no common point (dual ray found)
  MaxIterations,     ///< active-set or proximal iteration limit reached; x is the last iterate
  TimeLimit,         ///< time limit reached; x is the last iterate
  NotConvex,         ///< H is not positive semidefinite
  InvalidInput,      ///< wrong sizes, NaN / inf data, l > u, or too big for the workspace (Result::input)
  Unbounded,         ///< the objective decreases without bound on the feasible set (primal ray found)
};
const char* to_string(SolveStatus s) noexcept;

struct Settings {
  int max_iterations = 1000;        ///< active-set changes per solve (all proximal passes together)
  double time_limit = kInf;         ///< seconds per solve
  double feasibility_tol = 1e-10;   ///< a constraint counts as violated beyond this
  double dependency_tol = 1e-10;    ///< |new direction| / |normal| below this: linearly dependent
  double dual_tol = 1e-9;           ///< proximal passes stop when rho |x_k+1 - x_k| is below this
  /// Proximal-point regularisation for a semidefinite H: each pass solves the strictly convex QP
  /// with H + rho I and g - rho x_k. rho = prox_rho * max(1, max_i H_ii). Used only when the
  /// Cholesky factor of H fails or is singular to 1e-13 (relative), or when force_prox is set.
  double prox_rho = 1e-6;
  int max_prox_iterations = 200;
  bool force_prox = false;
  bool warm_start = true;           ///< start from the active set of the previous solve
  int max_refinements = 12;         ///< hot start: refinement steps with the previous factor (0: off)
  double refine_tol = 1e-10;        ///< hot start: KKT residual at which refinement has converged
  int max_hot_changes = 6;          ///< hot start: working-set changes tried on the old factor
};

struct Result {
  Vector x;              ///< n
  Vector y;              ///< m_eq: equality multipliers (0 for a redundant row)
  Vector z;              ///< m_in: row multipliers
  Vector w;              ///< n: bound multipliers (0 without bounds)
  IndexVector active_in;     ///< m_in: -1 lower side active, +1 upper side, 0 inactive
  IndexVector active_bound;  ///< n: the same for the bounds
  int iterations = 0;        ///< active-set changes (additions and removals)
  int prox_iterations = 0;   ///< proximal passes (0 when H was strictly convex)
  int refinements = 0;       ///< hot start: refinement steps with the previous factor; -1 if refactored
  SolveStatus status = SolveStatus::InvalidInput;
  double objective = 0;          ///< 1/2 x^T H x + g^T x
  double primal_residual = 0;    ///< max |A x - b|, violation of l <= C x <= u and of the bounds
  double dual_residual = 0;      ///< max |H x + g + A^T y + C^T z + w|
  InputIssue input;              ///< with InvalidInput: what the solver refused (else what == nullptr)

  Result() = default;
  Result(int n, int m_eq, int m_in);
};

}  // namespace sinew::qp
