// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// IK by sequential quadratic programming on the project's QP solver (sinew::qp, Goldfarb-Idnani):
//   minimise 1/2 |q - q_seed|^2   subject to   e(q) = log6(D^-1 T(q)) = 0,   q_min <= q <= q_max
// Each iteration linearises the pose error, e(q + p) ~ e + J p with J = Jlog6 J_local over the
// chain's joints, and solves one QP in the step p with the bounds as box constraints,
// max(q_min - q, -Delta) <= p <= min(q_max - q, Delta)  (Delta: a trust region):
//  - near the goal (max |e_i| < near): the SQP step  min 1/2 |q + p - q_seed|^2  s.t.  J p = -e;
//  - far from it, or when that QP is infeasible in the box: the elastic (l2-penalty) step
//    min 1/2 |J p + e|^2 + mu/2 |p|^2, a box-constrained Levenberg-Marquardt step solved exactly.
// Merit: |e|^2. A step that lowers it is taken (mu / 3, Delta x 2 up to max_step); one that does not
// is refused (mu x 4, Delta / 2). Unlike the projected LM of numerical.hpp, the bounds enter the
// step itself (an active set), so the solver slides along a joint limit instead of stopping at it:
// the two fail on different targets, which is what the racing solver (race.hpp) relies on.
// Convergence, stalls, random restarts, the time budget and the stop flag as IkSolver's. The
// workspace (both QP solvers and problems) is sized in the constructor; solve() does not allocate.
#include <atomic>
#include <chrono>
#include <memory>
#include <vector>

#include "sinew/ik/numerical.hpp"

namespace sinew {

struct SqpIkOptions {
  double tolerance = 1e-5;      ///< per error component (m, rad)
  int max_iterations = 100;     ///< per attempt
  double time_budget = 5e-3;    ///< seconds for all attempts
  bool random_restarts = true;
  int max_restarts = -1;        ///< -1: as many as the budget allows
  std::uint64_t seed = 7;       ///< restarts' random configurations
  double near = 1e-2;           ///< max |e_i| below which the SQP (equality) step is tried
  double mu0 = 1e-3;            ///< damping of the elastic step
  double max_step = 0.5;        ///< largest trust region (rad or m per joint)
};

/// SQP IK of one frame (Pose targets), same interface as IkSolver.
class SqpIkSolver {
 public:
  explicit SqpIkSolver(const Model& model, const SqpIkOptions& options = {});
  ~SqpIkSolver();
  SqpIkSolver(const SqpIkSolver&) = delete;
  SqpIkSolver& operator=(const SqpIkSolver&) = delete;

  const IkResult& solve(const IkTarget& target, ConstVectorRef q_seed) noexcept;
  void start(const IkTarget& target, ConstVectorRef q_seed) noexcept;
  bool step() noexcept;  ///< one iteration; true when finished
  bool restart() noexcept;
  const IkResult& result() const { return result_; }
  void set_stop_flag(const std::atomic<bool>* stop) { attempts_.set_stop_flag(stop); }
  /// Only the 1-dof joints between the two frames move (the others keep the seed). Throws ArgumentError.
  void set_chain(int base_frame, int tip_frame);
  SqpIkOptions& options() { return options_; }
  const Model& model() const { return model_; }

 private:
  struct Qp;  // the two QP solvers and problems (sinew_qp stays out of this header)
  double evaluate(ConstVectorRef q, bool with_jacobian) noexcept;  // |e|^2
  void begin_attempt() noexcept;
  IkAttemptLimits limits() const noexcept;
  bool qp_step(bool equality) noexcept;  // fills p_; false when the QP failed
  void set_dofs(const std::vector<int>& joints);

  const Model& model_;
  SqpIkOptions options_;
  Data data_;
  std::vector<int> idx_q_, idx_v_;  // chain dofs (1-dof joints)
  int n_ = 0;
  MatrixX J_;          // 6 x nv
  Matrix6X Jc_;        // 6 x n: Jlog6 J_local on the chain
  Vector6 e_;
  VectorX q_, q_try_, q_seed_, p_;
  std::unique_ptr<Qp> qp_;
  IkResult result_;
  IkTarget target_;
  std::uint64_t rng_;
  IkAttempts attempts_;
  double mu_ = 0, cost_ = 0, radius_ = 0;
};

}  // namespace sinew
