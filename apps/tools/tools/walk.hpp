// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// `sinew walk`: a biped walking in sinew's simulator through the whole stack, at 1 kHz:
//   velocity command -> footsteps (locomotion/footsteps.hpp) -> walking pattern: schedule, swing
//   and DCM reference (locomotion/walking_pattern.hpp) -> DCM tracking with ZMP limits and step
//   adjustment (locomotion/dcm.hpp, step_adjustment.hpp) -> CoM acceleration of the LIP ->
//   whole-body controller (wbc/controller.hpp) -> joint torques -> contact physics.
// The controller never sees the simulator: (q, v) in, torques out; the runner reads the
// simulator's contacts only as a robot reads its sole force sensors (touch-down detection) and
// for the measures.
//
// Controller: two Surface soles (the simulated ones less cop_margin; mu), loaded and unloaded
// over the double supports (wbc::Controller::activate_contact / release_contact ramps); the CoM
// task with the horizontal acceleration omega^2 (c - p_cmd) (no horizontal PD: the DCM loop is
// the feedback) and a PD on the height; a 6-D task per swing sole (weight swing_weight) tracking
// the swing trajectory; the base's orientation (roll, pitch 0, yaw the mean of the feet's planned
// yaws); the posture of the start (weight posture_weight).
// Touch-down: at the planned time, or earlier when the simulated sole already carries
// touch_force, or up to late_contact later while the sole keeps descending at the swing's
// touch-down velocity (a late contact); the contact then holds the sole where it landed.
#include <functional>
#include <string>
#include <vector>

#include "sinew/contact/geometry.hpp"
#include "sinew/locomotion/footsteps.hpp"
#include "sinew/locomotion/step_adjustment.hpp"
#include "sinew/model/model.hpp"

namespace sinew::tools {

/// One leg of the walk: a command held for a number of steps.
struct WalkSegment {
  Vector3 speed = Vector3(0.3, 0.0, 0.0);  ///< v_x, v_y (m/s), omega_z (rad/s), in the walking frame
  int steps = 20;
};

struct WalkConfig {
  std::string robot;                   ///< URDF (or MJCF .xml) path
  std::string srdf, posture;           ///< start posture (tools/biped_scene.hpp)
  std::string left_foot, right_foot;   ///< sole frames (URDF) or foot bodies (MJCF); empty: the defaults
  double sole_half_x = 0.1, sole_half_y = 0.065;
  std::vector<WalkSegment> segments = {WalkSegment{}};
  locomotion::WalkTiming timing{0.6, 0.1, 0.5, 0.8, 0.8};
  double step_height = 0.05;           ///< swing apex (m)
  double touch_velocity = 0.05;        ///< m/s downwards at touch-down
  double width = -1.0;                 ///< nominal distance between the soles (m); < 0: the start's
  locomotion::FootstepLimits limits;
  locomotion::DcmGains dcm;
  locomotion::StepAdjustmentOptions adjustment;
  bool step_adjustment = true;
  double settle = 1.0;                 ///< s simulated after the pattern's end
  // push on the base (world force at the base origin)
  double push_force = 0.0;             ///< N; 0: none
  double push_time = -1.0;             ///< s; < 0: the middle of the single support of step 4
  double push_duration = 0.1;          ///< s
  Vector3 push_direction = Vector3::UnitY();
  // controller
  double mu = 0.3, f_min = 5.0, cop_margin = 0.01;
  double com_weight = 10.0, com_height_kp = 30.0;
  double swing_weight = 100.0, swing_kp = 300.0;
  double base_weight = 1.0, base_kp = 100.0;
  double posture_weight = 1e-2, posture_kp = 30.0;
  double touch_force = 0.1;            ///< fraction of the weight on a sole that counts as its contact
  double late_contact = 0.05;          ///< s a touch-down may come late
  double dt = 1e-3;
  double crouch = -1.0;
  bool record = true;
};

struct WalkSample {
  double t = 0;
  Vector3 com = Vector3::Zero();
  Eigen::Vector2d dcm = Eigen::Vector2d::Zero(), dcm_ref = Eigen::Vector2d::Zero();
  Eigen::Vector2d zmp = Eigen::Vector2d::Zero(), zmp_ref = Eigen::Vector2d::Zero(), zmp_cmd = Eigen::Vector2d::Zero();
  bool zmp_valid = false;
  double zmp_margin = 0;
  bool contact[2] = {false, false};     ///< the controller's contacts
  double tick_us = 0;
};

struct WalkResult {
  bool success = false, fell = false;
  std::string message;
  int steps_planned = 0, steps_taken = 0, steps_adjusted = 0;
  int steps_retimed = 0;                       ///< of the adjusted steps, those that landed early
  int early_contacts = 0, late_contacts = 0;
  Vector3 distance = Vector3::Zero();          ///< final (x, y, yaw) of the feet's middle minus the start's
  Vector3 commanded = Vector3::Zero();         ///< the same for the plan
  double mean_speed = 0;                       ///< |distance x-y| from the first lift-off to the last touch-down
  double max_foot_slip = 0, zmp_margin_min = 0, max_dcm_error = 0;
  double tick_us_p50 = 0, tick_us_p99 = 0, tick_us_max = 0;
  long ticks = 0, qp_failures = 0;
  double torque_ratio_max = 0;
  double duration = 0;
  std::vector<WalkSample> samples;             ///< every 10 ms when recording
  std::vector<VectorX> q;                      ///< every 10 ms when recording
  std::vector<locomotion::Footstep> footsteps; ///< as walked (after any adjustment)
  Vector3 start_feet[2];
  // for the report and replay
  Model model;
  std::vector<contact::Geom> geoms;
  int sole_frames[2] = {-1, -1};
  Eigen::Vector2d sole_half[2];
  double ground_z = 0;
};

/// Throws ArgumentError for bad input (naming the option), a plan out of reach, missing feet.
WalkResult run_walk(const WalkConfig& c, const std::function<void(double)>& progress = {});

/// report.html (the x-y plot: footprints, support polygons, CoM, DCM and ZMP; time series) and
/// replay.html (the walk with the footprints on the floor) in dir.
std::vector<std::string> write_walk_outputs(const WalkConfig& c, const WalkResult& r, const std::string& dir);

}  // namespace sinew::tools
