// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Variable impedance: task-space stiffness and damping that change with what the robot is doing.
//
// ImpedanceSchedule: one Impedance per task phase (free approach, near surface, making contact,
// steady contact, leaving); a change of phase blends from the gains in force at that moment to
// the new phase's gains, linearly over blend_time, so no step in K or D reaches the motors
// (a stiffness step under a pose error is a torque step). During a blend the damping rule of the
// new phase applies (critical, or its explicit D blended from the old explicit D).
// peg_in_hole() is the schedule of the peg-in-hole example: insertion along world z with
// K = 30 N/m, D = 50 Ns/m, lateral K = 1500 N/m, D = 30 Ns/m, rotations K = 5 Nm/rad, D = 1 Nms/rad
// in steady contact (inserting); the same while making contact but with stiff rotations (50 Nm/rad,
// 2 Nms/rad: a peg searching across the hole's rim must not tip into it and wedge); stiff and
// critically damped in free space, softer near the surface and when leaving.
//
// PhaseDetector: the phase from measurements: FreeApproach -> NearSurface when the distance to
// the surface drops below near_distance; -> MakingContact when |F| exceeds contact_force; ->
// SteadyContact when |F| has stayed above contact_force and the speed below steady_speed for
// steady_time; leave() -> Leaving; Leaving -> FreeApproach when |F| < contact_force and the
// distance exceeds near_distance.
//
// HandGuiding: the hand-guiding state machine. Holding (stiffness K_hold) -> Guiding when the
// force norm exceeds enter_force (3 N): zero stiffness, damping D_guide (80 Ns/m), the arm moves
// under the hand; -> Returning when the force stays below exit_force (1 N) for exit_time (0.5 s):
// the set point becomes the current pose (reanchor() is true on that tick) and the stiffness
// ramps linearly from 0 back to K_hold (800 N/m) over ramp_time (1 s); -> Holding at the end of
// the ramp, or back to Guiding if the force exceeds enter_force again. Damping D_guide applies
// throughout (a ramp from zero stiffness with critical damping would start with zero damping).
// Every tick is noexcept and allocation-free.
#include <array>
#include <cstdint>

#include "sinew/control/task_impedance.hpp"

namespace sinew::control {

enum class TaskPhase : std::uint8_t { FreeApproach, NearSurface, MakingContact, SteadyContact, Leaving };
const char* task_phase_name(TaskPhase p);

class ImpedanceSchedule {
 public:
  /// Gains per phase (indexed by TaskPhase); blend_time >= 0 s. Throws ArgumentError when invalid.
  ImpedanceSchedule(const std::array<Impedance, 5>& gains, double blend_time);
  /// The peg-in-hole schedule described above (insertion along world z).
  static ImpedanceSchedule peg_in_hole(double blend_time = 0.2);

  /// Enters a phase (a no-op when already in it): blending starts from the current gains.
  void set_phase(TaskPhase phase) noexcept;
  /// Advances time by dt and returns the gains to use now.
  const Impedance& tick(double dt) noexcept;
  void reset(TaskPhase phase = TaskPhase::FreeApproach) noexcept;

  TaskPhase phase() const { return phase_; }
  double time_in_phase() const { return t_; }
  const Impedance& current() const { return now_; }
  const Impedance& gains(TaskPhase p) const { return gains_[static_cast<int>(p)]; }

 private:
  std::array<Impedance, 5> gains_;
  double blend_;
  TaskPhase phase_ = TaskPhase::FreeApproach;
  double t_ = 0.0;
  Impedance from_, now_;
};

struct PhaseDetectorParams {
  double near_distance = 0.02;  ///< m
  double contact_force = 2.0;   ///< N
  double steady_speed = 0.005;  ///< m/s
  double steady_time = 0.2;     ///< s
};

class PhaseDetector {
 public:
  explicit PhaseDetector(const PhaseDetectorParams& params = {});
  /// Updates the phase from the distance to the surface, the contact force norm and the speed.
  TaskPhase tick(double distance, double force, double speed, double dt) noexcept;
  void leave() noexcept;  ///< the task is done: next phase Leaving
  void reset() noexcept;
  TaskPhase phase() const { return phase_; }

 private:
  PhaseDetectorParams p_;
  TaskPhase phase_ = TaskPhase::FreeApproach;
  double steady_ = 0.0;
};

struct HandGuidingParams {
  double enter_force = 3.0;      ///< N: above it, guiding starts
  double exit_force = 1.0;       ///< N: below it for exit_time, guiding ends
  double exit_time = 0.5;        ///< s
  double stiffness = 800.0;      ///< N/m when holding
  double rot_stiffness = 40.0;   ///< Nm/rad when holding
  double damping = 80.0;         ///< Ns/m in every state
  double rot_damping = 4.0;      ///< Nms/rad in every state
  double ramp_time = 1.0;        ///< s, stiffness 0 -> stiffness
};

class HandGuiding {
 public:
  enum class State : std::uint8_t { Holding, Guiding, Returning };
  explicit HandGuiding(const HandGuidingParams& params = {});
  /// Advances by dt with the measured force norm (N); returns the gains to use now.
  const Impedance& tick(double force_norm, double dt) noexcept;
  /// True on the tick guiding ended: move the set point to the current pose.
  bool reanchor() const { return reanchor_; }
  void reset() noexcept;
  State state() const { return state_; }
  const Impedance& gains() const { return gains_; }

 private:
  void set_stiffness(double fraction) noexcept;
  HandGuidingParams p_;
  State state_ = State::Holding;
  double timer_ = 0.0;
  bool reanchor_ = false;
  Impedance gains_;
};
const char* hand_guiding_state_name(HandGuiding::State s);

}  // namespace sinew::control
