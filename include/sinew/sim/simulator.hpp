// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Time-stepping simulator with contacts (never calls a controller).
//
// One Euler step (contact/problem.hpp gives the calling sequence), from (q, v) at time t:
//   kinematics, joint Jacobians, M = crba(q) (armature included), h = nle(q, v)
//   f = tau_user + actuators(u, q, v) + springs + soft limits - damping v - friction(v) - h
//   D = diag(-df/dv) of the diagonal terms (damping, actuator kd, smoothed friction, limits)
//   M' = M + dt D, factorised                                        (implicit in damping)
//   v_free = v + dt M'^-1 f
//   contacts = detect(q); assemble(J, A = J M'^-1 J^T, c, c_free); lambda = solve()
//   v+ = v_free + M'^-1 J^T lambda,   q+ = q (+) dt v+                (semi-implicit Euler)
// RK4 and Implicit (sim/scene.hpp) are for contact-free scenes; the constructor refuses them on
// a scene with colliding geoms.
//
// Deterministic: the same scene, state and inputs give bit-identical trajectories (no threads,
// no time-dependent state, fixed summation order). No allocation inside step() or run().
// Divergence stops the run: a non-finite q or v, a mass matrix that does not factorise, a
// contact solver failure, more contacts than the capacity, a contact deeper than
// SimOptions::max_penetration_ratio of the smaller geom of its pair, or the energy of a passive
// scene growing beyond SimOptions::energy_growth. The status then names the step and the reason,
// and further steps do nothing.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <Eigen/LU>

#include "sinew/contact/collision.hpp"
#include "sinew/contact/problem.hpp"
#include "sinew/model/data.hpp"
#include "sinew/sim/integrators.hpp"
#include "sinew/sim/scene.hpp"

namespace sinew::sim {

/// Most steps one run() may take (duration / dt, rounded); a longer run is a sequence of runs.
inline constexpr long kMaxRunSteps = 1'000'000'000;

enum class StepStatus : std::uint8_t {
  Running,          ///< every step so far was fine
  NonFinite,        ///< NaN or infinity in q or v
  MassMatrix,       ///< M + dt D is not positive definite
  EnergyGrowth,     ///< a passive scene gained energy beyond the bound
  SolverFailure,    ///< the contact solver returned Infeasible or NumericalFailure
  TooManyContacts,  ///< more contacts than SimOptions::max_contacts
  /// a contact deeper than SimOptions::max_penetration_ratio times the size of the smaller geom
  /// of its pair (the step is too long or a body too fast: it has tunnelled into the other one)
  DeepPenetration,
};
const char* to_string(StepStatus s);

class Simulator {
 public:
  /// Copies the scene; throws ModelError when it is invalid or asks RK4 / Implicit with contacts.
  explicit Simulator(Scene scene);
  ~Simulator();  // out of line: the library owns the layout of every member
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  const Scene& scene() const { return scene_; }
  const Model& model() const { return scene_.model; }
  const SimOptions& options() const { return scene_.options; }
  /// Back to the scene's initial state, t = 0, status Running, controls and torques zero.
  void reset();
  /// Sets the state; the status is cleared. Throws ArgumentError naming the entry on wrong sizes,
  /// a non-finite entry of q, v or t, or a quaternion of q (free-flyer or spherical joint) whose
  /// norm differs from 1 by more than kQuaternionTolerance (within it, it is normalised).
  void set_state(ConstVectorRef q, ConstVectorRef v, double t = 0.0);
  static constexpr double kQuaternionTolerance = 1e-6;
  /// Contact solver choice (between steps).
  void set_solver(const contact::SolverOptions& options) { scene_.options.solver = options; }

  /// One control per actuator (clamped to its range when applied).
  VectorX& controls() { return ctrl_; }
  /// Extra generalised force on every dof (nv), added to the actuators', held until changed.
  VectorX& joint_torque() { return tau_user_; }

  StepStatus step() noexcept;
  /// Sets the controls, then steps.
  StepStatus step(ConstVectorRef ctrl) noexcept;
  /// Steps round(duration / dt) times or until a failure; returns status(). Throws ArgumentError
  /// (before any step, state untouched) when duration is not a finite number >= 0 or the step
  /// count exceeds kMaxRunSteps. No allocation on the valid path.
  StepStatus run(double duration);

  const VectorX& q() const { return q_; }
  const VectorX& v() const { return v_; }
  double time() const { return t_; }
  long steps() const { return steps_; }
  StepStatus status() const { return status_; }
  /// "running" or e.g. "non-finite state at step 1234 (t = 1.234 s)".
  std::string status_message() const;

  /// Contacts of the last step, and their impulses (normal, t1, t2 in each contact's frame).
  int ncontacts() const { return nc_; }
  std::span<const contact::ContactPoint> contacts() const { return {contacts_.data(), static_cast<std::size_t>(nc_)}; }
  /// World-frame force of contact k over the last step, frame * lambda_k / dt (on geom b).
  Vector3 contact_force(int k) const;
  /// Largest penetration depth seen since reset (0 without contacts).
  double max_penetration() const { return max_penetration_; }
  /// DeepPenetration's bound on a contact between geoms a and b: max_penetration_ratio times the
  /// smaller of geom_size(a), geom_size(b) (infinite when the check is off).
  double penetration_bound(int a, int b) const;
  /// A geom's size for that bound: the radius of a sphere or capsule, the smallest half-extent
  /// of a box, the smaller of a cylinder's radius and half-length, half the smallest extent of a
  /// convex mesh's bounding box; infinite for a plane.
  double geom_size(int g) const { return geom_size_[static_cast<std::size_t>(g)]; }
  /// Sum of contacts over all steps since reset (mean = total / steps).
  long total_contacts() const { return total_contacts_; }

  /// Kinetic + potential (gravity) + joint-spring energy at the current state.
  double energy();
  /// World pose and world-frame velocity (linear of the body origin, angular) of scene body b.
  void body_state(int b, SE3& pose, Vector3& linear, Vector3& angular);

  Data& data() { return data_; }
  const contact::SolverWorkspace& contact_workspace() const { return ws_; }

 private:
  void applied_forces(ConstVectorRef q, ConstVectorRef v) noexcept;  // f_ (without -h), D_
  StepStatus step_euler() noexcept;
  StepStatus step_rk4() noexcept;
  StepStatus step_implicit() noexcept;
  StepStatus fail(StepStatus s) noexcept;
  bool passive() const noexcept;

  Scene scene_;
  Data data_;
  contact::CollisionWorld world_;
  bool solver_friction_ = false;  ///< Model::friction solved as the convex solver's rows (no tanh law)
  contact::SolverWorkspace ws_;
  ContactFreeIntegrator stepper_;
  std::vector<contact::ContactPoint> contacts_;
  bool collide_ = false;
  VectorX q_, v_, ctrl_, tau_user_;
  VectorX f_, D_, v_free_, dv_, q_next_, limit_mass_;
  VectorX v_next_, a0_;  // RK4 result and first-stage acceleration
  MatrixX A_;                        // Implicit: M + dt (dh/dv + D)
  Eigen::PartialPivLU<MatrixX> lu_;
  std::vector<std::pair<int, int>> scalar_dofs_;  // (dof, q index) of 1-dof joints
  std::vector<double> geom_size_;                  // geom_size() of every scene geom
  int deep_a_ = -1, deep_b_ = -1;                  // the pair and depth DeepPenetration names
  double deep_depth_ = 0.0;
  double t_ = 0.0;
  long steps_ = 0, failed_step_ = -1, total_contacts_ = 0;
  int nc_ = 0;
  double max_penetration_ = 0.0, energy0_ = 0.0, energy_bound_ = 0.0;
  StepStatus status_ = StepStatus::Running;
  contact::SolveStatus solve_status_ = contact::SolveStatus::Converged;
};

}  // namespace sinew::sim
