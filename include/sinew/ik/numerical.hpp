// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Numerical inverse kinematics of one frame: damped least squares with adaptive damping and
// Levenberg-Marquardt with joint limits, random restarts within a time budget.
//
// Error of the current pose T(q) against the goal D (right-invariant, in the goal frame):
//   Pose:         e = log6(D^-1 T) (6),        de/dq = Jlog6(D^-1 T) J_local     (J_local: LOCAL frame Jacobian)
//   Position:     e = p_T - p_D (3, world axes), de/dq = the linear rows of the LOCAL_WORLD_ALIGNED Jacobian
//   Orientation:  e = log3(R_D^T R_T) (3),      de/dq = Jlog3(R_D^T R_T) J_local,angular
// weighted by W = diag(weights). Step in the dual (task-space) form, so only an m x m system
// (m <= 6) is factorised:   dq = -J^T (J J^T + mu I)^-1 e      (J, e weighted)
//  - DampedLeastSquares: mu = lambda^2 with lambda = 0 when w = sqrt(det(J J^T)) >= w0 and
//    lambda_max (1 - w / w0)^2 below (Nakamura and Hanafusa 1986; Chiaverini 1997), every step taken.
//  - LevenbergMarquardt: mu adapted to the cost (Marquardt 1963): a step that lowers the cost is
//    taken and mu shrinks (/3); one that does not is refused and mu grows (x4).
// LM freezes, for a step, the joints resting on a limit that the descent direction pushes outward.
// Each step is scaled down to at most max_step per joint (a trust region: without it DLS overshoots
// far from the goal). Joint limits by projection: after each step, bounded 1-dof joints are clamped to their limits
// (continuous joints are not), so every iterate and the result respect them.
// Convergence: every component of the unweighted e below the tolerance (m and rad; the TRAC-IK
// benchmark's 1e-5). When an attempt stalls (no 1e-3 relative progress in 10 iterations, or its
// iteration limit), the solver restarts from a random configuration within limits while the time
// budget lasts, and returns the best configuration seen if none converges. set_chain() restricts
// the solve to the joints between two frames (the others keep their seed values).
#include <atomic>
#include <chrono>
#include <cstdint>
#include <vector>

#include "sinew/model/configuration.hpp"
#include "sinew/model/data.hpp"
#include "sinew/ik/attempts.hpp"

namespace sinew {

struct IkTarget {
  enum class Mode : std::uint8_t { Pose, Position, Orientation };
  int frame = 0;
  SE3 pose;                             ///< goal placement of the frame in the world
  Mode mode = Mode::Pose;
  Vector6 weights = Vector6::Ones();    ///< per error component ([linear; angular]; first 3 for Position/Orientation)
};

enum class IkMethod : std::uint8_t { DampedLeastSquares, LevenbergMarquardt };

struct IkOptions {
  IkMethod method = IkMethod::LevenbergMarquardt;
  double tolerance = 1e-5;          ///< per error component
  int max_iterations = 100;         ///< per attempt
  double time_budget = 5e-3;        ///< seconds for all attempts
  bool random_restarts = true;
  int max_restarts = -1;            ///< -1: as many as the time budget allows (set it for reproducible runs)
  std::uint64_t seed = 42;          ///< restarts' random configurations (splitmix64 state)
  double w0 = 0.04;                 ///< DLS: manipulability below which damping starts
  double lambda_max = 0.2;          ///< DLS: damping at w = 0
  double mu0 = 1e-3;                ///< LM: initial damping
  double max_step = 0.5;            ///< largest joint change per iteration (rad or m): a trust region
};


/// One solver and its workspace (sized once; solve() does not allocate or throw).
class IkSolver {
 public:
  explicit IkSolver(const Model& model, const IkOptions& options = {});
  const IkResult& solve(const IkTarget& target, ConstVectorRef q_seed) noexcept;
  /// The same solve one iteration at a time (for the racing solver): start(), then step() until it
  /// returns true (converged, or the attempts / time budget / stop flag ended it); result() then.
  void start(const IkTarget& target, ConstVectorRef q_seed) noexcept;
  bool step() noexcept;
  const IkResult& result() const { return result_; }
  /// A new attempt from a random configuration within limits; after a finished solve it starts a
  /// new search (result() forgets the previous answer). False after an invalid target.
  bool restart() noexcept;
  /// Checked every iteration: when it reads true the solve ends (NotConverged unless it converged).
  void set_stop_flag(const std::atomic<bool>* stop) { attempts_.set_stop_flag(stop); }
  /// Solve with only the joints between the frames `base` and `tip` (the chain of a KDL / TRAC-IK
  /// solver); the other joints keep their seed values. Throws ArgumentError on unknown frames.
  void set_chain(int base_frame, int tip_frame);
  /// All joints move again (the default).
  void clear_chain();
  IkOptions& options() { return options_; }
  const Model& model() const { return model_; }

 private:
  double evaluate(const IkTarget& target, ConstVectorRef q, bool with_jacobian) noexcept;  // returns the weighted cost
  void project(VectorRef q) const noexcept;
  void freeze_blocked_joints() noexcept;
  void begin_attempt() noexcept;
  IkAttemptLimits limits() const noexcept;

  const Model& model_;
  IkOptions options_;
  Data data_;
  MatrixX J_;            // 6 x nv frame Jacobian
  Matrix6X Je_;          // rows of the weighted error Jacobian
  Vector6 e_, ew_;       // error, weighted error
  int m_ = 6;            // error rows
  VectorX dq_, q_, q_try_, q_seed_;
  std::vector<char> active_;  // per dof
  IkResult result_;
  std::uint64_t rng_;
  // state of the solve in progress (start / step)
  IkTarget target_;
  IkAttempts attempts_;
  double mu_ = 0, cost_ = 0;
};

}  // namespace sinew
