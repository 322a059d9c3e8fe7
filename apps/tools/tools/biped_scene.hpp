// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A biped standing on flat ground in sinew's simulator, for the whole-body control scenarios
// (tools/wbc_scenarios.hpp) and the walk (tools/walk.hpp), and the pieces of their 1 kHz loops
// that do not depend on the scenario.
//
// URDF robot: the URDF with a free-flyer base; its collision geometry replaced by one thin box
// per foot under the sole frame (the rectangle the controller's contact wrench cone assumes), on a
// ground plane with friction 1.0. Start: the SRDF's posture (half_sitting for TALOS), both soles
// on the ground, at rest.
// MJCF robot (a path ending in .xml, sim::load_mjcf): the robot's own collision geometry and
// ground plane, the time step set to the controller's. The feet are bodies; each one's sole is the
// bounding rectangle, in the foot's yaw-aligned frame, of its geoms' lowest points at the start
// posture (the initial state, or a keyframe, lowered until the lower foot touches the ground); a
// frame `<foot>_sole` at its centre on the ground plane is added to the model. The actuators give
// Model::effort_limit (|gear| times the control or force range; unactuated dofs 0) and the
// torques go through them (the simulator clamps the controls to their ranges).
// Either: a foot that does not touch the ground at the start is an ArgumentError naming the
// body and its distance to the ground. Straight legs (a joint between the base and a foot within
// 0.1 rad of a position limit, as straight knees are) are bent first: the base lowered by
// `crouch` of the CoM height (default 5 % then), the feet in place.
#include <string>
#include <utility>
#include <vector>

#include "sinew/report/replay.hpp"
#include "sinew/sim/scene.hpp"
#include "sinew/sim/simulator.hpp"

namespace sinew::tools {

struct BipedSceneConfig {
  std::string robot;                ///< a URDF, or an MJCF scene when the path ends in .xml
  std::string srdf;                 ///< SRDF with the start posture (URDF; empty: neutral configuration)
  std::string posture;              ///< SRDF group_state (empty: half_sitting) or MJCF keyframe (empty: initial state)
  /// Sole frames (URDF) or foot bodies (MJCF). Empty: left_sole_link, right_sole_link (TALOS's
  /// names) for a URDF; for MJCF the one body whose name contains left_foot, right_foot.
  std::string left_foot, right_foot;
  double sole_half_x = 0.1, sole_half_y = 0.065;  ///< m; URDF (MJCF: from the geometry)
  double dt = 1e-3;
  double crouch = -1.0;             ///< fraction of the CoM height; < 0: the default above
  double cop_margin = 0.01;         ///< MJCF: a sole must be wider than twice this
};

struct BipedFoot {
  int frame = -1, body = -1;                          ///< the sole frame, the joint carrying the foot's geoms
  Eigen::Vector2d half = Eigen::Vector2d::Zero();     ///< the simulated sole's half-sides
};

struct BipedScene {
  sim::Scene scene;                 ///< q0, v0 = 0 and dt set; its model has the sole frames
  BipedFoot feet[2];
  std::string foot_names[2];        ///< the sole frames' names
  double ground_z = 0.0;
  bool mjcf = false;
  double crouch = 0.0;              ///< the fraction the start posture was lowered by
};

BipedScene build_biped_scene(const BipedSceneConfig& c);

/// The MJCF body whose name contains `part` (exactly one); ArgumentError naming `option` otherwise.
std::string find_body_containing(const sim::Scene& scene, const std::string& part, const std::string& option);

/// The torque path of a biped's loop: the scene's joint springs and damping (not in the
/// controller's model) are added to the controller's torques as a feed-forward, the controller's
/// torque limits are the actuators' less that share, and the sum is clamped to the limits and
/// applied (through the motors for MJCF). No allocation after construction.
class BipedActuation {
 public:
  explicit BipedActuation(const sim::Simulator& sim);
  /// Before the controller's tick: the passive torques at the simulator's state and the limits
  /// they leave in `controller_model` (a copy of the simulator's model the controller holds).
  void before_tick(const sim::Simulator& sim, Model& controller_model) noexcept;
  /// After it: applies tau (nv - 6 actuated torques) to sim, clamped; tracks the largest
  /// |tau| / limit (torque_ratio_max). Clears the base wrench (joint_torque().head<6>()).
  void apply(sim::Simulator& sim, const VectorX& tau) noexcept;
  double torque_ratio_max = 0.0;

 private:
  std::vector<std::pair<int, double>> motor_;   // (dof, gear) per actuator (MJCF)
  std::vector<std::pair<int, int>> passive_;    // (dof, q index) of the 1-dof joints
  VectorX stiffness_, q_spring_, effort_, damping_, passive_tau_, cmd_;
  bool mjcf_ = false;
};

/// A world force at the base origin (applied through the free flyer's generalized force), added
/// to whatever apply() set.
void push_base(sim::Simulator& sim, const Vector3& force) noexcept;

/// The vertical force the simulated contacts put on the body carrying joint `body` (N): what a
/// foot's force sensor measures.
double body_normal_force(const sim::Simulator& sim, int body) noexcept;

/// The robot's collision geoms (boxes, spheres, capsules, cylinders) as see-through shapes of the
/// replay's robot bodies, whose first body is `first` (report::add_robot's return).
void add_collision_shapes(report::Replay& replay, const std::vector<contact::Geom>& geoms, int first);

/// Signed distance of p to the boundary of the convex hull of pts (positive inside), x-y plane.
double hull_margin(const std::vector<Eigen::Vector2d>& pts, const Eigen::Vector2d& p);
/// The p-quantile (0..1) of x, nearest rank.
double percentile(std::vector<double> x, double p);

}  // namespace sinew::tools
