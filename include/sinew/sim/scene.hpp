// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Scene: everything the simulator needs besides the state.
//   a sinew Model (bodies, joints, inertias, damping, friction, armature, limits, gravity),
//   collision geoms with their materials (contact/geometry.hpp) and meshes,
//   body pairs that never collide (MJCF <exclude>), joint springs, actuators,
//   options (time step, integrator, contact solver, contact capacity) and the initial state.
// Loaders: load_mjcf (sim/mjcf.hpp, through MuJoCo's own compiler) and scene_from_urdf
// (sim/urdf_scene.hpp, a URDF on a ground plane). A Scene is plain data: edit it freely before
// building a Simulator from it (the Simulator keeps its own copy).
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "sinew/contact/geometry.hpp"
#include "sinew/contact/problem.hpp"
#include "sinew/model/model.hpp"

namespace sinew::sim {

/// Time integration of one step.
enum class Integrator : std::uint8_t {
  /// Semi-implicit (symplectic) Euler, v+ = v + dt M^-1 (...), q+ = q (+) dt v+, with the
  /// diagonal damping terms (joint damping, actuator kd, smoothed joint friction) taken
  /// implicitly as MuJoCo's Euler does: (M + dt D) (v+ - v) = dt (tau - h - D v) + J^T lambda.
  /// The only integrator with contacts.
  Euler,
  /// Classical 4th-order Runge-Kutta on (q, v) with forward dynamics (ABA); contact-free scenes.
  RK4,
  /// Implicit in velocity: (M + dt (dh/dv + D)) (v+ - v) = dt (tau - h - D v), with dh/dv the
  /// Coriolis derivative of RNEA (rnea_derivatives); contact-free scenes.
  Implicit,
};
const char* integrator_name(Integrator i);
/// "euler", "rk4", "implicit"; throws ArgumentError listing them otherwise.
Integrator integrator_from_name(const std::string& name);
/// "convex", "pgs", "lemke" (contact::solver_type_name's names); throws ArgumentError otherwise.
contact::SolverType solver_from_name(const std::string& name);

/// One actuator on one degree of freedom (MuJoCo joint transmission with a gear g).
/// Force law (u: the actuator's control, clamped to [ctrl_min, ctrl_max]):
///   Torque    f = u
///   Position  f = kp (u - g q) - kd g v       (PD servo to the position u)
///   Velocity  f = kd (u - g v)                (velocity servo)
/// then f is clamped to [force_min, force_max] (the effort limit) and tau_dof += g f.
struct Actuator {
  enum class Type : std::uint8_t { Torque, Position, Velocity };
  std::string name;
  Type type = Type::Torque;
  int dof = 0;  ///< index into v
  int idx_q = 0;  ///< the dof's coordinate in q (1-dof joints only)
  double gear = 1.0, kp = 0.0, kd = 0.0;
  double ctrl_min = -std::numeric_limits<double>::infinity(), ctrl_max = std::numeric_limits<double>::infinity();
  double force_min = -std::numeric_limits<double>::infinity(), force_max = std::numeric_limits<double>::infinity();
};
const char* actuator_type_name(Actuator::Type t);

/// A named state (MJCF <key>): q (nq), v (nv), controls (one per actuator).
struct Keyframe {
  std::string name;
  VectorX q, v, ctrl;
};

struct SimOptions {
  double dt = 1e-3;                  ///< time step (s)
  Integrator integrator = Integrator::Euler;
  contact::SolverOptions solver;     ///< contact solver (Convex by default)
  int max_contacts = 64;             ///< contact capacity; more in one step stops the run (MJCF <size nconmax> raises it)
  bool contacts = true;              ///< collision detection on (MJCF <flag contact="disable"/> turns it off)
  /// Joint Coulomb friction (Model::friction, MJCF frictionloss) as tau_c tanh(v / v_s).
  /// Used by the LCP solvers and the contact-free integrators; the convex solver takes the
  /// friction as MuJoCo's frictionloss constraints instead (SolverOptions::joint_friction).
  double friction_smoothing = 1e-2;  ///< v_s (rad/s or m/s)
  /// Soft joint limits (Model position limits of 1-dof joints, MJCF limited joints): past a
  /// limit the joint gets the MuJoCo-style reference acceleration a = -b v - k r (r the
  /// violation, unilateral), k = 1 / (tau zeta)^2, b = 2 / tau, times the joint's diagonal mass.
  bool joint_limits = true;
  double limit_time_constant = 0.02, limit_damping_ratio = 1.0;
  /// Divergence: a passive scene (no actuator) whose total energy rises above its initial value by
  /// more than energy_growth * (|E0| + m |g| * 1 m) stops the run. <= 0 disables the check.
  double energy_growth = 0.5;
  /// Tunnelling: a contact deeper than max_penetration_ratio times the size of the smaller geom
  /// of its pair (Simulator::geom_size) stops the run with DeepPenetration. <= 0 disables it.
  /// 2: deeper than the smaller geom is thick (a diameter, a box's full extent). Soft contacts sink
  /// legitimately to nearly one size (docs/sim.md: the Go2's feet 0.97, the bouncing ball 0.66).
  double max_penetration_ratio = 2.0;
};

struct Scene {
  std::string name;
  std::string source;  ///< file it was loaded from (for messages)
  Model model;
  std::vector<contact::Geom> geoms;
  std::vector<contact::ConvexMesh> meshes;
  std::vector<std::pair<int, int>> excluded_bodies;  ///< sinew joint pairs that never collide
  bool filter_parent = true;                         ///< MuJoCo's parent-child contact filter
  VectorX stiffness;      ///< nv: joint spring stiffness (1-dof joints), tau = -k (q - q_spring)
  VectorX q_spring;       ///< nq: spring rest configuration
  std::vector<Actuator> actuators;
  std::vector<Keyframe> keyframes;
  /// Named bodies of the description (MuJoCo bodies, URDF links with a joint): the frame each
  /// is, for logs and summaries (Model frame index).
  std::vector<std::string> body_names;
  std::vector<int> body_frames;
  SimOptions options;
  VectorX q0, v0;  ///< initial state
  /// Reference configuration of the convex solver's contact weights (SolverWorkspace::
  /// body_weight; MuJoCo's qpos0, where it computes body_invweight0). Empty: the neutral one.
  VectorX q_ref;
  std::vector<std::string> warnings;  ///< ignored features of the description

  int find_geom(const std::string& name) const;  ///< -1 when absent
  int find_body(const std::string& name) const;  ///< index into body_names; -1 when absent
  /// Sets q0, v0 (and returns the controls) of keyframe `name`; throws ArgumentError if absent.
  VectorX apply_keyframe(const std::string& name);
  /// Sets the initial velocity of a body that owns a free-flyer (world-frame linear and angular
  /// velocity of the body frame); throws ArgumentError naming the body otherwise.
  void set_body_velocity(const std::string& body, const Vector3& linear_world, const Vector3& angular_world);
  /// The initial velocity of that body (world frame), the inverse of set_body_velocity.
  void body_velocity(const std::string& body, Vector3& linear_world, Vector3& angular_world) const;
  /// Checks sizes and values (throws ModelError naming the element).
  void validate() const;
};

}  // namespace sinew::sim
