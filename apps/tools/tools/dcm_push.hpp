// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The push scenarios of `sinew dcm-push` on a point-mass linear inverted pendulum (LIP) at 1 kHz.
//
// Plant: lip_step (locomotion/dcm.hpp) with the push as an acceleration a = F / m along the unit
// direction d, for `duration` from `time`; the ZMP it gets is the DcmTracker's command projected on
// the current support polygon (the stance soles as rectangles of half-sides sole_half_x, _y).
// During the push the DCM obeys xi' = omega (xi - p) + a / omega.
//
// standing  (issue 16, acceptance 2) both feet down, side by side `width` apart: the double-support
//           polygon, its centre the rest point, DCM and ZMP references held there. Default push:
//           along +x for 0.1 s, with the force whose unconstrained response takes the ZMP to
//           target_zmp_fraction of the room the polygon leaves along d (0.112 m forward): the
//           response is linear in F, so one run with F = 1 N and free ZMP gives it.
//           Verdict: no fall, |xi - xi_rest| < settle_tolerance (5 mm) within settle_window (3 s)
//           of the push's end and staying there, at most max_overshoots (1) overshoots.
// walking   a footstep plan from plan_footsteps at `speed` (m/s, forward), `steps` steps, through
//           WalkingPattern (single, double support); adjust_footstep every tick unless
//           step_adjustment is false. Default push: 150 N, 0.05 s, along +y, at `phase` (0.3) of the
//           single support of step `push_step` (4). Verdict: no fall.
//
// Measures (both):
//   overshoot       the DCM error along d, e_d = (xi - xi_ref) . d, changing sign beyond
//                   overshoot_tolerance (1 mm): counted each time e_d goes past -tol after having
//                   been past +tol, or the converse (the push itself sends it to +tol first).
//   settle_time     from the push's end to the last tick with |xi - xi_ref| >= settle_tolerance
//                   (0 when it never leaves the tolerance); infinite after a fall.
//   max_zmp_fraction largest (p - p_rest) . d over the distance from p_rest to the polygon's
//                   boundary along d (standing; 1 when the ZMP reaches the edge).
//   fell            standing: the DCM outside the support polygon after the push's end (the
//                   ZMP, confined to the polygon, can then only push it further away: the
//                   0-step capture region is the polygon itself). walking: |xi - xi_ref| above
//                   fall_error (0.3 m, a full step of reach) at any tick, or the DCM outside the
//                   final stance's polygon at the end. Past either, the saturated ZMP leaves the
//                   error growing as exp(omega t), so the verdict does not hinge on the threshold.
//   steps_adjusted  the footsteps adjust_footstep moved at least once.
// Inputs out of range throw ArgumentError naming the option and its range (check_dcm_push).
#include <optional>
#include <string>
#include <vector>

#include "sinew/locomotion/dcm.hpp"
#include "sinew/locomotion/step_adjustment.hpp"

namespace sinew::tools {

using locomotion::Vector2;

struct DcmPushConfig {
  bool walking = false;
  double height = 0.78, gravity = 9.81, mass = 33.0;  ///< LIP height (m), g (m/s^2), mass (kg)
  std::optional<double> force;     ///< N; default: standing from target_zmp_fraction, walking 150
  std::optional<double> duration;  ///< s; default: standing 0.1, walking 0.05
  std::optional<Vector2> direction;  ///< world x, y (normalised); default standing +x, walking +y
  std::optional<double> time;      ///< push start (s); default standing 0.5, walking from push_step, phase
  int push_step = 4;               ///< walking: the step in whose single support the push starts
  double phase = 0.3;              ///< walking: fraction of that single support elapsed at the push
  double target_zmp_fraction = 0.7;  ///< standing: the default force's ZMP excursion
  locomotion::DcmGains gains;      ///< kp 5, ki 10, kd 0, integrator time constant 10 s
  double sole_half_x = 0.112, sole_half_y = 0.065;  ///< m
  /// m: the tracker's ZMP limits are the soles shrunk by this on each side (a centre of pressure
  /// on the very edge tips the foot); the plant still takes any ZMP on the soles.
  double zmp_margin = 0.015;
  double width = 0.2;              ///< m between the sole centres
  double speed = 0.28;             ///< walking: m/s forward
  int steps = 12;                  ///< walking: footsteps (the last closes the stance)
  double single_support = 0.6, double_support = 0.1;  ///< walking: s
  bool step_adjustment = true;     ///< walking
  /// threshold 0.02 m: the 0.4 mm tracking error of the unpushed walk, times exp(omega T_single)
  /// = 8.4, stays below it (no step moves without a push)
  locomotion::StepAdjustmentOptions adjustment{0.02};
  double settle_tolerance = 0.005, overshoot_tolerance = 0.001;  ///< m
  double settle_window = 3.0;      ///< s after the push's end
  int max_overshoots = 1;
  double fall_error = 0.3;         ///< walking: m of DCM error taken as a fall
  double dt = 1e-3;                ///< s
  bool record = false;             ///< keep the time series
};

struct DcmPushSample {
  double t = 0;
  Vector2 com = Vector2::Zero(), dcm = Vector2::Zero(), dcm_ref = Vector2::Zero(), zmp = Vector2::Zero(),
          zmp_ref = Vector2::Zero();
  bool saturated = false;
};

struct DcmPushResult {
  bool success = false, fell = false;
  std::string message;
  double force = 0, duration = 0, time = 0;  ///< the push used
  Vector2 direction = Vector2::UnitX();
  double dcm_error_final = 0, max_dcm_error = 0, settle_time = 0, max_zmp_fraction = 0;
  double fall_time = -1;           ///< s, when the fall was detected (-1: none)
  int overshoots = 0, steps_adjusted = 0;
  long ticks = 0;
  double end_time = 0;             ///< s simulated
  std::vector<DcmPushSample> samples;  ///< every 10 ms when recording
};

/// Throws ArgumentError (one line naming the option, `prefix` + its name, and the allowed range)
/// for a configuration out of range. The CLI passes "--", Python and C++ "".
void check_dcm_push(const DcmPushConfig& c, const std::string& prefix = "");

/// The standing push's default force (N): target_zmp_fraction of the ZMP's room along d.
double standing_default_force(const DcmPushConfig& c);

/// Runs the scenario (check_dcm_push first).
DcmPushResult run_dcm_push(const DcmPushConfig& c);

}  // namespace sinew::tools
