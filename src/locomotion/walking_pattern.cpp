// SPDX-License-Identifier: BSD-3-Clause
// The walking pattern: schedule, swing and DCM reference of a footstep plan
// (locomotion/walking_pattern.hpp).
#include "sinew/locomotion/walking_pattern.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "sinew/error.hpp"

namespace sinew::locomotion {

WalkingPattern::WalkingPattern(const SE3& left, const SE3& right, const Vector2& p_start, std::vector<Footstep> steps,
                               const WalkTiming& timing, double omega, const SwingOptions& swing,
                               const FootstepLimits& limits)
    : start_{left, right}, z_(0.5 * (left.translation.z() + right.translation.z())), p_start_(p_start),
      steps_(std::move(steps)), timing_(timing), swing_(swing), limits_(limits),
      dcm_(omega, 2 * static_cast<int>(steps_.size()) + 8) {
  const WalkTiming& w = timing;
  if (!(w.single_support >= 0.1) || !std::isfinite(w.single_support))
    throw ArgumentError("single support must last at least 0.1 s (the swing cannot be shorter), not " + std::to_string(w.single_support) + " s");
  for (const auto& [name, x] : {std::pair{"double support", w.double_support}, {"hold", w.hold},
                                {"initial transfer", w.initial_transfer}, {"final transfer", w.final_transfer}})
    if (!(x >= 0.0) || !std::isfinite(x)) throw ArgumentError(std::string(name) + " must be a finite number >= 0 s, not " + std::to_string(x));
  if (!p_start.allFinite()) throw ArgumentError("the start ZMP must be finite");
  if (steps_.empty()) throw ArgumentError("a walking pattern needs at least one footstep");
  check_footsteps(planar_pose(left), planar_pose(right), steps_, limits_);
  SwingTrajectory(left, right, 0.0, w.single_support, swing_);  // checks the swing options
  t0_ = w.hold + w.initial_transfer;
  lift_.resize(steps_.size()), touch_.resize(steps_.size()), swing_start_.resize(steps_.size());
  for (std::size_t k = 0; k < steps_.size(); ++k)
    lift_[k] = t0_ + static_cast<double>(k) * w.period(), touch_[k] = lift_[k] + w.single_support;
  replan();
}

SE3 WalkingPattern::foot_after(Side side, int k) const noexcept {
  for (int j = k - 1; j >= 0; --j)
    if (steps_[static_cast<std::size_t>(j)].side == side) return sole_placement(steps_[static_cast<std::size_t>(j)].pose, z_);
  return start_[static_cast<int>(side)];
}

double WalkingPattern::end_time() const noexcept { return touch_time(steps() - 1) + timing_.final_transfer; }

void WalkingPattern::replan() noexcept {
  auto centre = [](const SE3& M) { return Vector2(M.translation.head<2>()); };
  dcm_.reset(0.0, p_start_);
  dcm_.append(timing_.hold, p_start_);
  const int n = steps();
  const Side first_stance = other(steps_[0].side);
  dcm_.append(timing_.initial_transfer, centre(foot_after(first_stance, 0)));
  for (int k = 0; k < n; ++k) {
    const Side stance = other(steps_[static_cast<std::size_t>(k)].side);
    dcm_.append(touch_time(k) - lift_time(k), centre(foot_after(stance, k)));
    if (k + 1 < n)
      dcm_.append(lift_time(k + 1) - touch_time(k), centre(foot_after(other(stance), k + 1)));
    else
      dcm_.append(timing_.final_transfer, 0.5 * (centre(foot_after(Side::Left, n)) + centre(foot_after(Side::Right, n))));
  }
  dcm_.plan();
}

bool WalkingPattern::adjust_step(int k, const Vector3& pose, double now) noexcept {
  if (k < 0 || k >= steps() || now >= touch_time(k) || !pose.allFinite()) return false;
  const Footstep& s = steps_[static_cast<std::size_t>(k)];
  const Vector3 stance = planar_pose(foot_after(other(s.side), k));
  const Vector3 o = step_offset(s.side, stance, pose);
  if (o.x() > limits_.max_forward || o.x() < -limits_.max_backward || o.y() > limits_.max_width || o.y() < limits_.min_width ||
      std::abs(o.z()) > limits_.max_yaw)
    return false;
  if (k + 1 < steps()) {  // the next step must stay reachable from the moved one
    const Footstep& nx = steps_[static_cast<std::size_t>(k + 1)];
    const Vector3 o2 = step_offset(nx.side, pose, nx.pose);
    if (o2.x() > limits_.max_forward || o2.x() < -limits_.max_backward || o2.y() > limits_.max_width ||
        o2.y() < limits_.min_width || std::abs(o2.z()) > limits_.max_yaw)
      return false;
  }
  capture_swing(k, now);
  steps_[static_cast<std::size_t>(k)].pose = pose;
  replan();
  return true;
}

bool WalkingPattern::shift_steps(int k, const Vector2& shift, double now) noexcept {
  if (k < 0 || k >= steps() || now >= touch_time(k) || !shift.allFinite()) return false;
  const Footstep& s = steps_[static_cast<std::size_t>(k)];
  const Vector3 stance = planar_pose(foot_after(other(s.side), k));  // an earlier step: not moved
  const Vector3 o = step_offset(s.side, stance, Vector3(s.pose.x() + shift.x(), s.pose.y() + shift.y(), s.pose.z()));
  if (o.x() > limits_.max_forward || o.x() < -limits_.max_backward || o.y() > limits_.max_width || o.y() < limits_.min_width ||
      std::abs(o.z()) > limits_.max_yaw)
    return false;
  capture_swing(k, now);
  for (std::size_t j = static_cast<std::size_t>(k); j < steps_.size(); ++j) steps_[j].pose.head<2>() += shift;
  replan();
  return true;
}

bool WalkingPattern::retime_step(int k, double touch, double now) noexcept {
  if (k < 0 || k >= steps() || !std::isfinite(touch) || now < lift_time(k) || now >= touch_time(k)) return false;
  if (touch < now + 0.02 || touch < lift_time(k) + 0.1) return false;
  capture_swing(k, now);
  const double delta = touch - touch_time(k);
  touch_[static_cast<std::size_t>(k)] = touch;
  for (std::size_t j = static_cast<std::size_t>(k) + 1; j < steps_.size(); ++j) lift_[j] += delta, touch_[j] += delta;
  replan();
  return true;
}

void WalkingPattern::capture_swing(int k, double now) noexcept {
  if (now <= lift_time(k) || now >= touch_time(k)) return;  // not in flight: the plain swing
  SE3 M;
  Vector6 v, a;
  swing_reference(k, now, M, v, a);
  SwingStart& st = swing_start_[static_cast<std::size_t>(k)];
  st.active = true, st.t = now;
  st.p = M.translation, st.v = v.head<3>(), st.a = a.head<3>();
  st.yaw = planar_pose(M).z(), st.wyaw = v[5], st.ayaw = a[5];
}

void WalkingPattern::swing_reference(int k, double t, SE3& pose, Vector6& vel, Vector6& acc) const noexcept {
  const Footstep& f = steps_[static_cast<std::size_t>(k)];
  const SE3 from = foot_after(f.side, k), to = sole_placement(f.pose, z_);
  const double lift = lift_time(k), touch = touch_time(k);
  const SwingStart& st = swing_start_[static_cast<std::size_t>(k)];
  if (!st.active || t < st.t) {
    const SwingTrajectory traj(from, to, lift, touch, swing_);
    traj.sample(t, pose, vel, acc);
    return;
  }
  // from the captured state: quintics to the target
  const double T = touch - st.t, tl = std::clamp(t - st.t, 0.0, T);
  Vector3 p, v, a;
  for (int i = 0; i < 2; ++i) quintic(st.p[i], st.v[i], st.a[i], to.translation[i], 0, 0, T, tl, p[i], v[i], a[i]);
  const double apex_t = 0.5 * (lift + touch), apex = std::max(from.translation.z(), to.translation.z()) + swing_.height;
  if (apex_t - st.t > 0.1 * T) {  // the apex still ahead: up to it, then down
    const double T1 = apex_t - st.t;
    if (tl <= T1)
      quintic(st.p.z(), st.v.z(), st.a.z(), apex, 0, 0, T1, tl, p.z(), v.z(), a.z());
    else
      quintic(apex, 0, 0, to.translation.z(), -swing_.touch_velocity, 0, T - T1, tl - T1, p.z(), v.z(), a.z());
  } else {
    quintic(st.p.z(), st.v.z(), st.a.z(), to.translation.z(), -swing_.touch_velocity, 0, T, tl, p.z(), v.z(), a.z());
  }
  double yaw, wy, ay;
  quintic(st.yaw, st.wyaw, st.ayaw, st.yaw + wrap_angle(planar_pose(to).z() - st.yaw), 0, 0, T, tl, yaw, wy, ay);
  if (t >= touch) v.setZero(), a.setZero(), wy = ay = 0;
  pose = SE3(Eigen::AngleAxisd(yaw, Vector3::UnitZ()).toRotationMatrix(), p);
  vel << v, 0, 0, wy;
  acc << a, 0, 0, ay;
}

WalkSample WalkingPattern::sample(double t) const noexcept {
  WalkSample s;
  s.t = t;
  s.ref = dcm_.sample(t);
  const int n = steps();
  if (t < t0_) {  // standing, then the first transfer
    s.step = 0;
    s.phase_start = t < timing_.hold ? 0.0 : timing_.hold;
    s.phase_end = t < timing_.hold ? timing_.hold : t0_;
    if (t >= timing_.hold) s.unloading[static_cast<int>(steps_[0].side)] = true;
    s.foot[0] = start_[0], s.foot[1] = start_[1];
    return s;
  }
  // the step whose phase holds t: the last one lifted by t
  int k = static_cast<int>(std::upper_bound(lift_.begin(), lift_.end(), t) - lift_.begin()) - 1;
  k = std::clamp(k, 0, n - 1);
  const double lift = lift_time(k), touch = touch_time(k);
  const Side sw = steps_[static_cast<std::size_t>(k)].side;
  const int isw = static_cast<int>(sw);
  s.foot[0] = foot_after(Side::Left, k + 1), s.foot[1] = foot_after(Side::Right, k + 1);
  if (t < touch) {
    s.step = k;
    s.swinging = true, s.swing_side = sw;
    s.contact[isw] = false;
    s.phase_start = lift, s.phase_end = touch;
    swing_reference(k, t, s.swing_pose, s.swing_velocity, s.swing_acceleration);
  } else {
    s.step = k + 1;
    s.phase_start = touch;
    s.phase_end = k + 1 < n ? lift_time(k + 1) : end_time();
    if (t < s.phase_end) {
      s.loading[isw] = true;
      if (k + 1 < n) s.unloading[1 - isw] = true;
    }
  }
  return s;
}

}  // namespace sinew::locomotion
