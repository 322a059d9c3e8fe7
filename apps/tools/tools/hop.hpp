// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// `sinew hop`: Raibert's planar one-legged hopper (models/scenes/hopper.xml) in sinew's simulator
// with contact physics at 1 kHz, under the three-part controller (locomotion/raibert_hopper.hpp).
// The controller never sees the simulator: the runner measures the state from q and v (as the
// machine's encoders would) and the foot's contact switch from the simulator's contact on the foot
// (a normal force above contact_force), and applies the hip torque and the thrust as the scene's two
// motors. Definitions (docs/hopper.md):
//   hop k        touch-down k to touch-down k + 1 (a stance then a flight); the drop is no hop
//   hop speed    the body's x travel over the hop divided by its duration (the per-hop mean speed)
//   hop height   the body's apex in the hop's flight above its height at the touch-down ending it
//   segment      a speed command held for `segment` seconds; a hop belongs to the segment its
//                touch-down falls in
//   hops_to_track  the first hop (1-based, within its segment) from which every hop speed of the
//                segment is within `tolerance` of the command; -1 when none is
//   height_error the largest |height - h| / h over the hops after the first `settle_hops`
//   fall         the body below fall_height, |pitch| above fall_pitch, the body touching the floor,
//                or the simulator stopping
//   lowest trackable speed  a sweep of v = sweep_step, 2 sweep_step, ... sweep_max, each a fresh
//                run hopping in place for one segment then at v for one: v is tracked when no fall
//                and, from a hop within the first `track_within` of v's segment on, every hop speed
//                is within max(sweep_abs, sweep_rel v) of v; the answer is the smallest v from which
//                every swept speed up to sweep_max is tracked (NaN: none)
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "sinew/contact/geometry.hpp"
#include "sinew/locomotion/raibert_hopper.hpp"
#include "sinew/model/model.hpp"

namespace sinew::tools {

struct HopConfig {
  std::string scene;                       ///< MJCF path; empty: the bundled scenes/hopper.xml
  std::vector<double> speeds = {0.0, 0.5, 1.0};  ///< m/s, one per segment
  double segment = 10.0;                   ///< s per speed
  double height = 0.15;                    ///< hop height command (m)
  double tolerance = 0.2;                  ///< m/s of a tracked hop speed
  int track_within = 10;                   ///< hops a segment may take to track
  int settle_hops = 5;                     ///< hops before the height counts
  double max_pitch = 0.1;                  ///< rad, the acceptance bound (reported against)
  double max_height_error = 0.1;           ///< the acceptance bound on height_error
  double contact_force = 1.0;              ///< N of normal force that closes the foot's contact switch
  double fall_height = 0.45, fall_pitch = 0.6;  ///< m (below the leg's travel), rad
  locomotion::HopperOptions controller;    ///< its height and speed are set from the commands
  // the lowest trackable speed
  bool sweep = true;
  double sweep_step = 0.05, sweep_max = 0.5;  ///< m/s
  double sweep_abs = 0.05, sweep_rel = 0.2;   ///< tolerance of the sweep: max(abs, rel v)
  bool record = true;                      ///< keep the time series (every 10 ms) and the frames
};

/// One hop (touch-down to touch-down).
struct Hop {
  int segment = 0;
  double speed_command = 0;
  double t_touchdown = 0, t_liftoff = 0, t_next = 0;  ///< s
  double foothold = 0;                    ///< x of the foot at touch-down (m)
  double speed = 0;                       ///< per-hop mean speed (m/s)
  double height = 0;                      ///< apex above the next touch-down height (m)
  double stance_time = 0, flight_time = 0;
  double peak_force = 0;                  ///< largest normal force of the stance (N)
  double thrust = 0;                      ///< F of the stance (N)
};

struct HopSegmentResult {
  double speed_command = 0;
  double speed_mean = 0;                  ///< mean hop speed over the segment's second half of hops
  int hops = 0;
  int hops_to_track = -1;                 ///< 1-based; -1: not tracked
  bool tracked = false;                   ///< hops_to_track in [1, track_within]
  double speed_error_max = 0;             ///< largest |speed - command| from hops_to_track on
};

struct HopSample {
  double t = 0, x = 0, z = 0, pitch = 0, leg_length = 0, leg_angle = 0;
  double xdot = 0;
  double foot_force_x = 0, foot_force_z = 0;  ///< world force of the ground on the foot (N)
  double hip_torque = 0, thrust = 0;
  double speed_command = 0;
  locomotion::HopperPhase phase = locomotion::HopperPhase::Flight;
  bool contact = false;
};

struct SweepPoint {
  double speed = 0, speed_mean = 0;
  bool tracked = false, stable = false;
  int hops_to_track = -1;
};

struct HopResult {
  bool stable = false;                    ///< no fall over the whole run
  bool success = false;                   ///< stable and every segment tracked
  bool acceptance = false;                ///< success, pitch_max <= max_pitch, height_error <= max_height_error
  std::string message;
  int hops = 0;
  std::vector<HopSegmentResult> segments;
  double pitch_max = 0;                   ///< largest |pitch| (rad)
  double height_error = 0;                ///< largest relative error after settle_hops (NaN: no such hop)
  double height_mean = 0;                 ///< mean hop height after settle_hops (m)
  double lowest_trackable_speed = std::numeric_limits<double>::quiet_NaN();
  std::vector<SweepPoint> sweep;
  double duration = 0;                    ///< s simulated (the main run)
  double max_slip = 0;                    ///< largest foot travel in one stance (m)
  std::vector<Hop> hop_list;
  std::vector<HopSample> samples;         ///< every 10 ms when recording
  std::vector<VectorX> q;                 ///< every 10 ms when recording (for the replay)
  // for the report and replay
  Model model;
  std::vector<contact::Geom> geoms;
};

/// The bundled scene: scenes/hopper.xml in $SINEW_MODELS or the installed models directory.
std::string hopper_scene_path();

/// Throws ArgumentError naming the option (--speeds, --segment, --height) for bad input.
HopResult run_hop(const HopConfig& c, const std::function<void(double)>& progress = {});

/// report.html (foot forces, footholds, the gait diagram, hop speeds and heights against their
/// commands, pitch, leg length, hip torque and thrust) and replay.html in dir.
std::vector<std::string> write_hop_outputs(const HopConfig& c, const HopResult& r, const std::string& dir);

}  // namespace sinew::tools
