// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The main job of `sinew demo`: a Franka Panda finds a hole by touch and inserts a peg.
//
// Scene (make_scene): models/panda_peg.urdf (the Panda holding a 20 x 20 x 100 mm peg) with a
// fixed base on a table (the ground plane z = 0) and a block 120 x 120 x 40 mm with a square
// through-hole `clearance` wider than the peg on each side (0.3 mm), made of four boxes. Only the
// peg collides (the arm's links stay far above the block), with a 0.5 mm contact margin: contacts
// stay active through micro-separations, so the sliding peg does not chatter on and off its face
// contact (search force std 3.5 N -> 0.9 N with the convex solver); Coulomb friction 0.3.
//
// The robot is told where the hole is (`hole`, a vision estimate); the true hole is there plus a
// random offset within +-max_offset on x and y (`seed`), so it has to search by touch. The task
// (PegInHoleTask) runs these phases, each mapped onto the variable-impedance schedule of the
// control layer (ImpedanceSchedule::peg_in_hole, gains in world axes):
//   approach   free space, stiff:   a quintic (rest-to-rest) move of the peg tip to 15 mm above
//              the hole estimate, peg vertical and square to the block            (FreeApproach)
//   descend    near the surface, softer: down at 10 mm/s until the contact force exceeds 2 N
//                                                                                 (NearSurface)
//   search     in contact, the insertion gains of the peg-in-hole example (insertion axis
//              K = 30 N/m, D = 50 Ns/m; lateral K = 1500 N/m, D = 30 Ns/m; rotations K = 5 Nm/rad,
//              D = 1 Nms/rad), pressed down by a 4 N feed-forward force, the reference sweeping an
//              Archimedean spiral (pitch 0.35 mm, 8 mm/s) around the estimate, with a feed-forward
//              of 0.9 of the expected friction (friction_estimate times the measured normal force)
//              along the sweep so the peg does not lag the spiral             (MakingContact)
//   insert     the tip dropped 1.5 mm below the top face: the lateral reference stays where the
//              peg is, and it is pushed down until insertion_depth >= required_depth (SteadyContact)
//   hold       0.5 s at depth, then done                                          (SteadyContact)
// and fails with a message when the approach does not reach its goal within 5 mm (a hole out of
// reach), no surface is met, the spiral passes max_search_radius, or the insertion stalls.
// Torques: the operational-space impedance of the peg tip (natural inertia, gravity and Coriolis
// compensated, the dynamically consistent null space holding the start posture), clamped to the
// URDF effort limits. The force a wrist sensor would read is the sum of the contact forces on the
// peg. The controller never sees the simulator: the runner passes (q, v, F) in and tau out.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sinew/contact/problem.hpp"
#include "sinew/control/trajectory.hpp"
#include "sinew/control/variable_impedance.hpp"
#include "sinew/sim/scene.hpp"

namespace sinew::demo {

struct PegInHoleConfig {
  std::string model_path;          ///< panda_peg.urdf (empty: the bundled one)
  double duration = 20.0;          ///< s, at most (the run ends when the task ends)
  double dt = 1e-3;                ///< s
  std::uint64_t seed = 0;          ///< 0: the hole exactly at the estimate; else a random offset
  double max_offset = 0.002;       ///< m, bound of the random offset on x and y
  Vector3 hole = Vector3(0.5, 0.0, 0.0);  ///< estimate of the hole's centre on the table (m)
  Vector3 hole_shift = Vector3::Zero();   ///< extra displacement of the true block (tests)
  double clearance = 3e-4;         ///< m per side
  double block_height = 0.04;      ///< m
  double required_depth = 0.025;   ///< m below the top face
  double max_search_radius = 0.0035;  ///< m (the offsets reach 2.83 mm; the spiral to here takes 14 s)
  double friction_estimate = 0.3;  ///< the robot's estimate of the peg-block friction (search feed-forward)
  contact::SolverType solver = contact::SolverType::Convex;
  int record_every = 1;            ///< ticks between recorded samples
};

/// A phase as it happened: name and times (s).
struct PhaseRecord {
  std::string name;
  double t_start = 0.0, t_end = 0.0;
};

/// What one run produced: the verdict, the figures, and the time series (one row per sample).
struct PegInHoleResult {
  bool success = false;
  std::string message;             ///< why it ended ("inserted 25.0 mm", "hole not found ...")
  double insertion_depth = 0.0;    ///< m below the top face, at the end (max(0, ...))
  double peak_force = 0.0;         ///< N, largest contact force norm on the peg
  double final_force = 0.0;        ///< N, at the end
  double tick_us_p50 = 0.0, tick_us_p99 = 0.0;  ///< controller tick time on this machine
  double real_time_factor = 0.0;   ///< simulated time / wall time of the loop
  double sim_time = 0.0, wall_s = 0.0;
  std::string sim_status;          ///< "running" unless the simulator stopped
  Vector3 true_hole = Vector3::Zero();
  std::vector<PhaseRecord> phases;
  // time series
  std::vector<double> t;
  MatrixX q, tau;                  ///< samples x nv
  MatrixX tip, tip_ref, force;     ///< samples x 3 (world)
  MatrixX stiffness;               ///< samples x 2: lateral and insertion-axis K
  std::vector<int> phase;          ///< index into phases of each sample
};

/// The scene: robot, table, block; true_hole receives the hole's true centre on the table.
sim::Scene make_scene(const PegInHoleConfig& config, Vector3* true_hole = nullptr);

/// The peg-in-hole task: from the measured tip pose, speed and force to the reference and gains.
class PegInHoleTask {
 public:
  enum class Phase : std::uint8_t { Approach, Descend, Search, Insert, Hold, Done, Failed };
  PegInHoleTask(const PegInHoleConfig& config, const SE3& start);
  /// One control period: returns the reference for the tip; gains() are the ones to use now.
  const control::TaskReference& tick(double t, const SE3& tip, double speed, const Vector3& force) noexcept;
  Phase phase() const { return phase_; }
  const control::Impedance& gains() const { return schedule_.current(); }
  const char* message() const { return message_; }
  double depth(const SE3& tip) const { return top_ - tip.translation.z(); }
  static const char* phase_name(Phase p);

 private:
  void enter(Phase p, double t) noexcept;
  void fail(const char* why, double t) noexcept;
  PegInHoleConfig c_;
  SE3 start_, above_;
  double top_;
  Phase phase_ = Phase::Approach;
  double t_phase_ = 0.0, t_last_ = 0.0;
  Vector3 search_center_ = Vector3::Zero(), hold_xy_ = Vector3::Zero();
  control::ImpedanceSchedule schedule_;
  control::Polynomial approach_;  // rest-to-rest time scaling s(t) of the approach
  control::TaskReference ref_;
  const char* message_ = "";
};

/// Runs the task in the simulator at 1 / dt; progress(fraction of the duration) now and then.
PegInHoleResult run_peg_in_hole(const PegInHoleConfig& config, const std::function<void(double)>& progress = {});

/// Writes trajectory.csv, report.html and replay.html into dir (created); returns their paths.
std::vector<std::string> write_peg_in_hole_outputs(const PegInHoleConfig& config, const PegInHoleResult& result,
                                                   const std::string& dir);

}  // namespace sinew::demo
