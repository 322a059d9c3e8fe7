// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// `sinew trot`: a quadruped in sinew's simulator through the whole stack at 1 kHz:
//   velocity command -> gait scheduler -> footholds -> convex MPC -> whole-body control ->
//   joint torques -> contact physics (locomotion/quadruped_controller.hpp).
// Any quadruped URDF: its four foot frames (the centres of spherical feet) and a standing height
// are all it needs. The scene: the URDF with a free-flyer base, its collision geometry replaced
// by one sphere per foot (the radius of the foot's own collision sphere when the URDF has one,
// else foot_radius), on a ground plane (friction mu_ground). Start: the stance the controller's
// IK finds (locomotion::quadruped_stance), at rest. The runner reads the simulator's contacts
// only as a robot reads its foot force sensors (touch-down detection), and for the measures.
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "sinew/contact/geometry.hpp"
#include "sinew/locomotion/quadruped_controller.hpp"
#include "sinew/model/model.hpp"

namespace sinew::tools {

/// A part of the run: a gait and a command held for a duration.
struct TrotSegment {
  std::string gait = "trot";
  Vector3 speed = Vector3(0.5, 0.0, 0.0);  ///< v_x, v_y (m/s, base yaw frame), omega_z (rad/s)
  double duration = 10.0;                   ///< s
};

struct TrotConfig {
  std::string robot;                              ///< URDF path
  std::array<std::string, 4> feet;                ///< FL FR RL RR foot frames; empty: the robot's (see default_feet)
  double height = -1.0;                           ///< base height standing (m); < 0: the robot's default
  double foot_radius = -1.0;                      ///< m; < 0: the URDF's foot sphere, else 0.02
  std::vector<TrotSegment> segments = {TrotSegment{}};
  /// Gait period (s); < 0: each gait's own, scaled by sqrt(height / 0.32 m) (the table's periods
  /// are Go2's; robots of one Froude number move alike, Alexander 1984)
  double period = -1.0;
  double swing_height = -1.0;                     ///< swing apex (m); < 0: 0.25 of the standing height
  double ramp = 1.0;                              ///< s over which a segment's command is reached
  double stand = 0.5;                             ///< s standing before the first segment
  double push_force = 0.0;                        ///< N; 0: none
  double push_time = -1.0;                        ///< s; < 0: the middle of the run
  double push_duration = 0.1;                     ///< s
  Vector3 push_direction = Vector3::UnitY();
  double tolerance = 0.1;                         ///< largest velocity error that counts as tracked
  double mu_ground = 1.0;
  double dt = 1e-3;
  locomotion::QuadrupedOptions controller;        ///< feet, foot radius and dt are set from the above
  bool record = true;
};

struct TrotSample {
  double t = 0;
  Vector3 com = Vector3::Zero(), velocity = Vector3::Zero();   ///< velocity: (v_x, v_y, omega_z), base yaw frame
  Vector3 command = Vector3::Zero();
  std::array<bool, 4> stance{};                              ///< the controller's contacts
  std::array<double, 4> force{};                              ///< sensed normal forces (N)
  std::array<Vector3, 4> foothold{};
  double mpc_us = 0, wbc_us = 0;   ///< the last MPC solve's time, this tick's WBC time
};

struct TrotResult {
  bool success = false, fell = false;
  std::string message, gait;
  Vector3 mean_velocity = Vector3::Zero();   ///< (v_x, v_y, omega_z) over the last half of the last segment
  double velocity_error = 0;                 ///< max(|vx - vx*|, |vy - vy*|, |wz - wz*|)
  Vector3 distance = Vector3::Zero();        ///< base x, y, yaw travelled
  double mpc_us_p50 = 0, mpc_us_p99 = 0, wbc_us_p50 = 0, wbc_us_p99 = 0;
  long horizon_shortened = 0, mpc_fallbacks = 0, wbc_fallbacks = 0, mpc_solves = 0;
  long early_contacts = 0, late_contacts = 0, touchdowns = 0;
  double torque_ratio_max = 0;
  double duration = 0;
  double mass = 0, height = 0, foot_radius = 0, max_speed = 0;
  std::vector<TrotSample> samples;           ///< every 10 ms when recording
  std::vector<VectorX> q;                    ///< every 10 ms when recording
  Model model;
  std::vector<contact::Geom> geoms;
  std::array<int, 4> foot_frames{};
};

/// The foot frames of a bundled quadruped found by their names (go2: FL_foot ...; solo12:
/// FL_FOOT, FR_FOOT, HL_FOOT, HR_FOOT), or ArgumentError asking for --feet.
std::array<std::string, 4> default_feet(const Model& model);
/// The standing height of a quadruped without one given: 0.75 of the hip-to-foot length with
/// the knees straight (the neutral configuration's hip height above its lowest foot).
double default_height(const Model& model, const std::array<std::string, 4>& feet);

/// Throws ArgumentError for bad input (naming the option), feet that do not exist, a height out
/// of reach, a gait that is unknown, a speed beyond the gait's reach, joints too weak to stand.
TrotResult run_trot(const TrotConfig& c, const std::function<void(double)>& progress = {});

/// report.html (velocity and command, the gait diagram, foot forces, the footholds in x-y,
/// MPC and WBC times) and replay.html (the run, the footholds on the floor) in dir.
std::vector<std::string> write_trot_outputs(const TrotConfig& c, const TrotResult& r, const std::string& dir);

}  // namespace sinew::tools
