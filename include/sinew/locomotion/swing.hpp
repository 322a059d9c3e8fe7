// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The swing foot's trajectory between two sole placements on flat ground, over [t0, t1]:
//   horizontal position and yaw: the rest-to-rest quintic s(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5,
//     tau = (t - t0) / (t1 - t0), from the lift-off placement to the touch-down one;
//   height: two quintics through the apex `height` above the higher of the two soles at the
//     middle of the swing, leaving the ground with vertical velocity `lift_velocity` (upwards)
//     and reaching it with `touch_velocity` (downwards), zero acceleration at both ends and zero
//     vertical velocity at the apex.
// Placements are flat (z up); the sole's yaw turns about the world z axis. Velocities and
// accelerations are [linear; angular] in world axes at the sole frame's origin (the wbc's
// LocalWorldAligned frame task). No allocation.
#include "sinew/spatial/se3.hpp"

namespace sinew::locomotion {

struct SwingOptions {
  double height = 0.05;          ///< apex above the higher sole (m)
  double lift_velocity = 0.0;    ///< vertical velocity at lift-off (m/s, >= 0, upwards)
  double touch_velocity = 0.0;   ///< vertical velocity at touch-down (m/s, >= 0, downwards)
};

/// A quintic on [0, T] from (q0, v0, a0) to (q1, v1, a1): position, velocity and acceleration at t.
void quintic(double q0, double v0, double a0, double q1, double v1, double a1, double T, double t, double& q, double& v,
             double& a) noexcept;

class SwingTrajectory {
 public:
  SwingTrajectory() = default;
  /// Throws ArgumentError when t1 <= t0, a number is not finite, or height / velocities < 0.
  SwingTrajectory(const SE3& from, const SE3& to, double t0, double t1, const SwingOptions& options = {});
  /// Pose, velocity and acceleration at t (held at the ends outside [t0, t1]).
  void sample(double t, SE3& pose, Vector6& velocity, Vector6& acceleration) const noexcept;
  double t0() const noexcept { return t0_; }
  double t1() const noexcept { return t1_; }
  const SE3& from() const noexcept { return from_; }
  const SE3& to() const noexcept { return to_; }

 private:
  SE3 from_, to_;
  double t0_ = 0, t1_ = 1, yaw0_ = 0, dyaw_ = 0, apex_ = 0;
  SwingOptions o_;
};

}  // namespace sinew::locomotion
