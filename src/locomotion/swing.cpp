// SPDX-License-Identifier: BSD-3-Clause
// The swing foot's trajectory (locomotion/swing.hpp).
#include "sinew/locomotion/swing.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "sinew/error.hpp"
#include "sinew/locomotion/footsteps.hpp"

namespace sinew::locomotion {

void quintic(double q0, double v0, double a0, double q1, double v1, double a1, double T, double t, double& q, double& v,
             double& a) noexcept {
  // q(t) = c0 + c1 t + ... + c5 t^5 with the six boundary conditions (closed form)
  t = std::clamp(t, 0.0, T);
  const double T2 = T * T, T3 = T2 * T, T4 = T3 * T, T5 = T4 * T, h = q1 - q0;
  const double c0 = q0, c1 = v0, c2 = 0.5 * a0;
  const double c3 = (20 * h - (8 * v1 + 12 * v0) * T - (3 * a0 - a1) * T2) / (2 * T3);
  const double c4 = (-30 * h + (14 * v1 + 16 * v0) * T + (3 * a0 - 2 * a1) * T2) / (2 * T4);
  const double c5 = (12 * h - 6 * (v1 + v0) * T + (a1 - a0) * T2) / (2 * T5);
  q = c0 + t * (c1 + t * (c2 + t * (c3 + t * (c4 + t * c5))));
  v = c1 + t * (2 * c2 + t * (3 * c3 + t * (4 * c4 + t * 5 * c5)));
  a = 2 * c2 + t * (6 * c3 + t * (12 * c4 + t * 20 * c5));
}

SwingTrajectory::SwingTrajectory(const SE3& from, const SE3& to, double t0, double t1, const SwingOptions& o)
    : from_(from), to_(to), t0_(t0), t1_(t1), o_(o) {
  if (!std::isfinite(t0) || !std::isfinite(t1) || !(t1 > t0))
    throw ArgumentError("swing: the touch-down time must be after the lift-off time (" + std::to_string(t0) + ", " +
                        std::to_string(t1) + ")");
  if (!(o.height >= 0) || !std::isfinite(o.height)) throw ArgumentError("swing height must be a finite number >= 0 m");
  if (!(o.lift_velocity >= 0) || !(o.touch_velocity >= 0) || !std::isfinite(o.lift_velocity) || !std::isfinite(o.touch_velocity))
    throw ArgumentError("swing lift-off and touch-down velocities must be finite numbers >= 0 m/s");
  if (!from.translation.allFinite() || !to.translation.allFinite()) throw ArgumentError("swing: the placements must be finite");
  yaw0_ = planar_pose(from).z();
  dyaw_ = wrap_angle(planar_pose(to).z() - yaw0_);
  apex_ = std::max(from.translation.z(), to.translation.z()) + o.height;
}

void SwingTrajectory::sample(double t, SE3& pose, Vector6& vel, Vector6& acc) const noexcept {
  const double T = t1_ - t0_, tl = std::clamp(t - t0_, 0.0, T);
  double s, ds, dds;
  quintic(0, 0, 0, 1, 0, 0, T, tl, s, ds, dds);
  const Vector3 d = to_.translation - from_.translation;
  Vector3 p = from_.translation + s * d, v = ds * d, a = dds * d;
  const double half = 0.5 * T;
  if (tl <= half)
    quintic(from_.translation.z(), o_.lift_velocity, 0, apex_, 0, 0, half, tl, p.z(), v.z(), a.z());
  else
    quintic(apex_, 0, 0, to_.translation.z(), -o_.touch_velocity, 0, half, tl - half, p.z(), v.z(), a.z());
  if (t <= t0_ || t >= t1_) v.setZero(), a.setZero();
  const double yaw = yaw0_ + s * dyaw_;
  pose = SE3(Eigen::AngleAxisd(yaw, Vector3::UnitZ()).toRotationMatrix(), p);
  vel << v, 0, 0, (t > t0_ && t < t1_) ? ds * dyaw_ : 0.0;
  acc << a, 0, 0, (t > t0_ && t < t1_) ? dds * dyaw_ : 0.0;
}

}  // namespace sinew::locomotion
