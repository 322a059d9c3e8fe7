// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Convex model-predictive control of a quadruped's ground reaction forces (Di Carlo, Wensing,
// Katz, Bledt and Kim, "Dynamic Locomotion in the MIT Cheetah 3 Through Convex Model-Predictive
// Control", IROS 2018).
//
// Single-rigid-body model, state x = [Theta, p, omega, v] (12): Z-Y-X Euler angles Theta = (roll,
// pitch, yaw), CoM position p, angular velocity omega and CoM velocity v, both in world axes. With
// the roll and pitch small and the yaw psi_k of step k taken from the reference (eqs. 12-17):
//   Theta' = Rz(psi_k)^T omega
//   p'     = v
//   omega' = I_w^-1 sum_i r_i x f_i,        I_w = Rz(psi_k) I Rz(psi_k)^T
//   v'     = sum_i f_i / m + g
// r_i: the foot minus the CoM (world), f_i: the ground reaction force on the robot (world). This
// is x' = A_k x + B_k u + c with A_k^2 = 0 (A_k maps omega to Theta' and v to p' only), so the
// zero-order-hold discretisation over dt is exact in closed form:
//   A_d = I + dt A_k,   B_d = (dt I + dt^2/2 A_k) B_k,   d = (dt I + dt^2/2 A_k) c.
//
// Over the horizon (N steps of dt) the cost is
//   sum_{k=1..N} |x_k - x_ref,k|_Q^2 + alpha |u_{k-1}|^2,
// per foot in contact during step k: |fx|, |fy| <= mu fz (the pyramid inscribed in the cone),
// f_min <= fz <= f_max; a foot in the air has no force. Two formulations of the same QP, both on
// qp::Solver (dense Goldfarb-Idnani):
//   Condensed: the states eliminated, X = A_qp x0 + B_qp U + d_qp; H = B_qp^T L B_qp + alpha I,
//     g = B_qp^T L (A_qp x0 + d_qp - X_ref). Only the forces of feet in contact are variables, so
//     the QP has 3 c variables and 4 c rows for c (step, foot) contacts; one problem per c is
//     allocated by the constructor. H is built by the backward (adjoint) recursion over the
//     block lower triangular B_qp in O(N^2) small blocks, using the structure of A_k.
//   Sparse: states and forces (every foot, every step) as variables, the dynamics as equalities.
//     Its Hessian blockdiag(Q, alpha I) is only semidefinite (zero weights), so the QP carries
//     rho/2 |A_eq z - b|^2, which is zero on the feasible set: the optimum is the same and the
//     Hessian becomes positive definite (the cost is positive definite on the null space of
//     A_eq, whose points are fixed by their forces). A foot in the air keeps its variables, with
//     no row, no bound and no effect on the dynamics: its optimum is 0.
//
// Deadline monitor: every solve is timed (steady clock). A solve slower than budget_us shortens
// the next horizon by one step (never below min_horizon; horizon_shortened counts it); after
// kGrowAfter consecutive solves faster than budget_us / 2 the horizon grows back by one step.
//
// Fallback (the QP did not return Solved, or its solution is not finite): per step k of the
// horizon, the previous plan's step k + 1 when it planned the same feet in contact there, else
// the weight m |g| shared among the feet in contact (fz clamped to [f_min, f_max], fx = fy = 0).
// The previous plan is the last solve's forces, Optimal or Fallback (an InvalidInput solve clears
// it). Status Fallback, counted in Diagnostics::fallbacks.
#include <array>
#include <chrono>
#include <cstdint>
#include <limits>
#include <vector>

#include "sinew/qp/solver.hpp"
#include "sinew/spatial/fwd.hpp"

namespace sinew::locomotion {

using Vector12 = Eigen::Matrix<double, 12, 1>;
using Matrix12 = Eigen::Matrix<double, 12, 12>;
using Matrix12X = Eigen::Matrix<double, 12, Eigen::Dynamic>;

enum class MpcFormulation : std::uint8_t { Condensed, Sparse };
const char* to_string(MpcFormulation f) noexcept;

/// The QP settings the MPC starts from: qp::Settings with the working-set warm start on and the
/// hot start (iterative refinement with the previous factor) off. Consecutive MPC Hessians differ
/// too much for the old factor to converge, so the hot start only delays the refactorisation:
/// bench_mpc measured 36.0 -> 31.6 us (median, condensed N = 10) without it (docs/mpc.md).
inline qp::Settings default_mpc_qp_settings() noexcept {
  qp::Settings s;
  s.warm_start = true;
  s.max_refinements = 0;
  return s;
}

struct ConvexMpcOptions {
  int horizon = 10;                 ///< N steps (1..64)
  double dt = 0.03;                 ///< step of the horizon (s, > 0)
  double mu = 0.6;                  ///< friction pyramid (4 facets inscribed: |fx|, |fy| <= mu fz), > 0
  double f_min = 0.0, f_max = 500;  ///< normal force bounds per foot in contact (N), 0 <= f_min <= f_max
  /// Q diagonal: roll, pitch, yaw, x, y, z, omega (3), v (3); each >= 0.
  std::array<double, 12> weights = {0.25, 0.25, 10, 2, 2, 50, 0, 0, 0.3, 0.2, 0.2, 0.1};
  double alpha = 4e-5;              ///< force regularisation R = alpha I (> 0)
  double gravity = 9.81;            ///< m/s^2, along -z (>= 0)
  MpcFormulation formulation = MpcFormulation::Condensed;
  double budget_us = std::numeric_limits<double>::infinity();  ///< a slower solve shortens the next horizon
  int min_horizon = 4;              ///< the monitor never goes below (1..horizon)
  qp::Settings qp = default_mpc_qp_settings();  ///< warm start on, hot start off (see above)
};

/// The single rigid body's state (the MPC's x0). Z-Y-X Euler angles (yaw about world z).
struct SrbState {
  Vector3 rpy = Vector3::Zero(), position = Vector3::Zero();
  Vector3 angular_velocity = Vector3::Zero();  ///< world axes
  Vector3 linear_velocity = Vector3::Zero();   ///< world axes
  Vector12 vector() const noexcept;            ///< [rpy, position, angular_velocity, linear_velocity]
  static SrbState from_vector(const Vector12& x) noexcept;
};

enum class MpcStatus : std::uint8_t {
  Optimal,       ///< the QP solved
  Fallback,      ///< the QP failed: the fallback forces (see the top of this file)
  InvalidInput,  ///< a non-finite state, reference or foot of a foot in contact: forces zero
};
const char* to_string(MpcStatus s) noexcept;

/// The continuous linear model of one step, x' = A x + B u + c (u: 3 nfeet forces, world), with
/// the yaw psi and the feet r (3 x nfeet, foot minus CoM, world). Allocates B: for tests and tools.
void srb_continuous_model(double mass, const Matrix3& inertia, double yaw, const Matrix3X& r, double gravity, Matrix12& A,
                          Matrix12X& B, Vector12& c);
/// Its exact zero-order-hold discretisation over dt: x+ = Ad x + Bd u + d (A is nilpotent).
void srb_discrete_model(double mass, const Matrix3& inertia, double yaw, const Matrix3X& r, double gravity, double dt,
                        Matrix12& Ad, Matrix12X& Bd, Vector12& d);

class ConvexMpc {
 public:
  static constexpr int kMaxHorizon = 64;
  static constexpr int kMaxFeet = 8;
  static constexpr int kGrowAfter = 10;  ///< fast solves in a row before the horizon grows back

  /// mass (kg, > 0), inertia about the CoM in the base frame (symmetric positive definite), nfeet
  /// (1..kMaxFeet). Throws ArgumentError naming the bad argument or option and its range.
  /// Allocates every workspace for the full horizon (the condensed one: one QP per number of
  /// contacts, about 170 c^2 bytes each; the sparse one: one QP per horizon length).
  ConvexMpc(double mass, const Matrix3& inertia, int nfeet, ConvexMpcOptions o = {});

  // Inputs, set before solve; every step k = 0..N-1 of the full horizon is stored (the deadline
  // monitor may use fewer). No allocation; false (nothing stored) for an index out of range.
  // Defaults: references zero, every foot in contact, every foot at r = 0.
  bool set_reference(int k, const Vector12& x_ref) noexcept;    ///< desired state at step k+1 (rpy, p, omega, v)
  bool set_contact(int k, int foot, bool in_contact) noexcept;  ///< during step k
  bool set_foot(int k, int foot, const Vector3& r) noexcept;    ///< world foot position minus the CoM during step k

  /// No allocation, no throw. Non-finite x0, reference (steps used) or foot (feet in contact,
  /// steps used): InvalidInput, every force zero.
  MpcStatus solve(const SrbState& x0) noexcept;

  Vector3 force(int foot) const noexcept { return force(0, foot); }  ///< on the robot, step 0, world axes
  Vector3 force(int k, int foot) const noexcept;  ///< step k < the last solve's horizon (else zero)
  Vector12 predicted(int k) const noexcept;       ///< the predicted state at step k+1 (k < the last solve's horizon)
  int horizon() const noexcept { return h_; }     ///< the horizon the next solve uses

  struct Diagnostics {
    MpcStatus status = MpcStatus::InvalidInput;
    qp::SolveStatus qp_status = qp::SolveStatus::InvalidInput;
    double solve_us = 0;   ///< the whole solve() call
    double build_us = 0;   ///< of which: the model and the QP's matrices
    double qp_us = 0;      ///< of which: qp::Solver::solve
    int iterations = 0;    ///< active-set changes of the QP
    int horizon = 0;       ///< the horizon this solve used
    int variables = 0, equalities = 0, rows = 0;  ///< the QP's size
    long horizon_shortened = 0;  ///< solves over budget that shortened the horizon (total)
    long overruns = 0;           ///< solves over budget (total, including those at min_horizon)
    long fallbacks = 0;          ///< solves that returned Fallback (total)
    long invalid_inputs = 0;     ///< solves that returned InvalidInput (total)
  };
  const Diagnostics& diagnostics() const noexcept { return diag_; }

  const ConvexMpcOptions& options() const noexcept { return o_; }
  int feet() const noexcept { return nf_; }
  double mass() const noexcept { return mass_; }
  /// The QP of the last solve that reached the solver, and its result (tests: KKT residuals).
  const qp::Problem& last_problem() const noexcept { return problems_[last_]; }
  const qp::Result& last_result() const noexcept { return results_[last_]; }
  /// The deadline monitor's budget from the next solve on (> 0, inf: none); false (unchanged) otherwise.
  bool set_budget_us(double budget_us) noexcept;
  /// Forget the QP's warm start and the previous solution (the next solve is cold).
  void reset() noexcept;

 private:
  int contact_count(int h) const noexcept;
  bool inputs_finite(const SrbState& x0, int h) const noexcept;
  void build_model(const Vector12& x0, int h) noexcept;  // per step: Rz^T, I_w^-1 [r]x, free response
  void build_condensed(int h, qp::Problem& p) noexcept;
  void build_sparse(const Vector12& x0, int h, qp::Problem& p) noexcept;
  void extract(int h, const qp::Result& r) noexcept;
  void fallback(int h) noexcept;
  void predict(const Vector12& x0, int h) noexcept;
  // B_i^T W into the rows of step i's forces: H's columns from col, or g (W: one column)
  void bt_times(int i, const Eigen::Ref<const Matrix12X>& W, qp::Problem& p, int col, bool gradient) noexcept;
  void apply_a(int j, Eigen::Ref<Matrix12X> G) const noexcept;   // G := A_j G
  void apply_at(int j, Eigen::Ref<Matrix12X> W) const noexcept;  // W := A_j^T W
  void monitor(double elapsed_us) noexcept;
  // one step of the discrete model with the forces of step k (F_ columns k nf ..)
  Vector12 step(int k, const Vector12& x) const noexcept;

  double mass_;
  Matrix3 inertia_, inertia_inv_;
  int nf_, N_;
  ConvexMpcOptions o_;
  int h_;
  int fast_ = 0;
  double rho_ = 1;  // sparse: weight of the equalities' penalty

  std::vector<Vector12> ref_;            // N
  std::vector<unsigned char> contact_;   // N nf
  std::vector<Vector3> foot_;            // N nf
  std::vector<Matrix3> RzT_;             // N: Rz(psi_k)^T
  std::vector<Matrix3> S_;               // N nf: I_w,k^-1 [r]x (feet in contact)
  std::vector<Vector12> xfree_;          // N + 1: the free response (no force)
  std::vector<int> col_, nc_;            // N: first variable and number of feet in contact per step
  Matrix3X F_;                           // 3 x N nf: the forces
  Matrix3X Fprev_;                       // the previous plan (the last solve's forces)
  std::vector<unsigned char> cprev_;     // and its contacts
  int hprev_ = 0;
  Matrix12X X_;                          // 12 x N: predicted states x_1..x_N
  Matrix12X G_, W_;                      // condensed: 12 x 3 nf N and 12 x 3 nf
  Matrix12X lam_;                        // condensed: the gradient's adjoint (12 x 1)
  Matrix3X T1_, T2_;                     // condensed: 3 x 3 nf products in B^T W
  Eigen::MatrixXd E_, EtE_;              // sparse: one row block of the equalities and its Gram matrix
  Eigen::VectorXd Eb_;                   // sparse: E^T b of the row block
  Eigen::VectorXi Ecol_;                 // sparse: the row block's columns in z

  std::vector<qp::Problem> problems_;    // condensed: by contact count c; sparse: by horizon
  std::vector<qp::Result> results_;
  qp::Solver solver_;
  std::size_t last_ = 0;               // the QP of the last solve that reached the solver
  Diagnostics diag_;
};

}  // namespace sinew::locomotion
