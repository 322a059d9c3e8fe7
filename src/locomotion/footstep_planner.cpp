// SPDX-License-Identifier: BSD-3-Clause
// Footsteps from a velocity command, and their reach check (locomotion/footsteps.hpp).
#include <cmath>
#include <string>

#include "sinew/error.hpp"
#include "sinew/locomotion/footsteps.hpp"

namespace sinew::locomotion {

namespace {
constexpr double kPi = 3.14159265358979323846;

std::string num(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", x);
  return b;
}

Vector3 compose(const Vector3& c, double dx, double dy, double dyaw, double yaw_axes) noexcept {
  const double cs = std::cos(yaw_axes), sn = std::sin(yaw_axes);
  return Vector3(c.x() + cs * dx - sn * dy, c.y() + sn * dx + cs * dy, wrap_angle(c.z() + dyaw));
}
}  // namespace

const char* to_string(Side s) noexcept { return s == Side::Left ? "left" : "right"; }

double wrap_angle(double a) noexcept {
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a <= 0) a += 2.0 * kPi;
  return a - kPi;
}

SE3 sole_placement(const Vector3& pose, double z) noexcept {
  return SE3(Eigen::AngleAxisd(pose.z(), Vector3::UnitZ()).toRotationMatrix(), Vector3(pose.x(), pose.y(), z));
}

Vector3 planar_pose(const SE3& M) noexcept {
  return Vector3(M.translation.x(), M.translation.y(), std::atan2(M.rotation(1, 0), M.rotation(0, 0)));
}

Vector3 step_offset(Side side, const Vector3& stance, const Vector3& pose) noexcept {
  const double cs = std::cos(stance.z()), sn = std::sin(stance.z());
  const double dx = pose.x() - stance.x(), dy = pose.y() - stance.y();
  const double fwd = cs * dx + sn * dy, lat = -sn * dx + cs * dy;
  return Vector3(fwd, side == Side::Left ? lat : -lat, wrap_angle(pose.z() - stance.z()));
}

void check_footsteps(const Vector3& left, const Vector3& right, const std::vector<Footstep>& steps,
                     const FootstepLimits& l) {
  Vector3 at[2] = {left, right};
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const Footstep& s = steps[k];
    if (!s.pose.allFinite()) throw ArgumentError("footstep " + std::to_string(k) + ": its pose is not finite");
    const Vector3 o = step_offset(s.side, at[1 - static_cast<int>(s.side)], s.pose);
    const std::string who = "footstep " + std::to_string(k) + " (" + to_string(s.side) + ")";
    if (o.x() > l.max_forward + 1e-9 || o.x() < -l.max_backward - 1e-9)
      throw ArgumentError(who + ": forward offset " + num(o.x()) + " m from the stance foot, allowed [" + num(-l.max_backward) +
                          ", " + num(l.max_forward) + "]");
    if (o.y() > l.max_width + 1e-9 || o.y() < l.min_width - 1e-9)
      throw ArgumentError(who + ": outward offset " + num(o.y()) + " m from the stance foot, allowed [" + num(l.min_width) +
                          ", " + num(l.max_width) + "]");
    if (std::abs(o.z()) > l.max_yaw + 1e-9)
      throw ArgumentError(who + ": yaw " + num(o.z()) + " rad relative to the stance foot, allowed [" + num(-l.max_yaw) + ", " +
                          num(l.max_yaw) + "]");
    at[static_cast<int>(s.side)] = s.pose;
  }
}

std::vector<Footstep> plan_footsteps(const Vector3& left, const Vector3& right, const Vector3& cmd, int steps,
                                     const FootstepPlannerOptions& o) {
  if (steps < 1 || steps > 100000) throw ArgumentError("steps must be in [1, 100000], not " + std::to_string(steps));
  if (!left.allFinite() || !right.allFinite()) throw ArgumentError("the start feet poses must be finite");
  if (!cmd.allFinite()) throw ArgumentError("--speed: the command (v_x, v_y, omega_z) must be finite");
  if (!(o.width > 0) || !std::isfinite(o.width)) throw ArgumentError("footstep width must be a finite number > 0 m, not " + num(o.width));
  if (!(o.step_period > 0) || !std::isfinite(o.step_period))
    throw ArgumentError("step period must be a finite number > 0 s, not " + num(o.step_period));
  const double T = o.step_period;
  // the per-step motion the limits allow, for the error message: the foot moves 2 v_x T in
  // one step, its offset from the stance foot being v_x T
  const double vmax = o.limits.max_forward / T, vmin = -o.limits.max_backward / T;
  if (cmd.x() > vmax + 1e-12 || cmd.x() < vmin - 1e-12)
    throw ArgumentError("--speed: v_x " + num(cmd.x()) + " m/s needs steps of " + num(cmd.x() * T) + " m at a " + num(T) +
                        " s step period; the legs allow v_x in [" + num(vmin) + ", " + num(vmax) + "]");
  const double vy_max = (o.limits.max_width - o.width) / (2.0 * T);
  if (std::abs(cmd.y()) > vy_max + 1e-12)
    throw ArgumentError("--speed: v_y " + num(cmd.y()) + " m/s opens the stance by " + num(2 * std::abs(cmd.y()) * T) +
                        " m per step; the legs allow |v_y| <= " + num(vy_max));
  if (std::abs(cmd.z()) * T > o.limits.max_yaw + 1e-12)
    throw ArgumentError("--speed: omega_z " + num(cmd.z()) + " rad/s turns " + num(std::abs(cmd.z()) * T) +
                        " rad per step; the legs allow |omega_z| <= " + num(o.limits.max_yaw / T));
  // the frame between the feet
  const double yaw0 = std::atan2(std::sin(left.z()) + std::sin(right.z()), std::cos(left.z()) + std::cos(right.z()));
  Vector3 c(0.5 * (left.x() + right.x()), 0.5 * (left.y() + right.y()), yaw0);
  Side side = cmd.y() > 0 ? Side::Left : cmd.y() < 0 ? Side::Right : cmd.z() < 0 ? Side::Right : Side::Left;
  std::vector<Footstep> plan;
  plan.reserve(static_cast<std::size_t>(steps));
  for (int k = 0; k < steps; ++k) {
    const bool last = k == steps - 1;
    if (!last) {
      const double dy = (cmd.y() > 0 && side == Side::Left) || (cmd.y() < 0 && side == Side::Right) ? 2.0 * cmd.y() * T : 0.0;
      const double dyaw = cmd.z() * T;
      c = compose(c, cmd.x() * T, dy, dyaw, c.z() + 0.5 * dyaw);
    }
    Footstep f;
    f.side = side;
    f.pose = compose(c, 0.0, side == Side::Left ? 0.5 * o.width : -0.5 * o.width, 0.0, c.z());
    plan.push_back(f);
    side = other(side);
  }
  check_footsteps(left, right, plan, o.limits);
  return plan;
}

}  // namespace sinew::locomotion
