// SPDX-License-Identifier: BSD-3-Clause
// Step adjustment from the DCM predicted at touch-down (locomotion/step_adjustment.hpp).
#include "sinew/locomotion/step_adjustment.hpp"

#include <algorithm>
#include <cmath>

namespace sinew::locomotion {

StepAdjustment adjust_footstep(WalkingPattern& pattern, double t, const Vector2& dcm, const Vector2& zmp,
                               const StepAdjustmentOptions& o) noexcept {
  SupportPolygon point;
  point.add_point(zmp);
  point.hull();
  return adjust_footstep(pattern, t, dcm, point, o);
}

StepAdjustment adjust_footstep(WalkingPattern& pattern, double t, const Vector2& dcm, const SupportPolygon& limits,
                               const StepAdjustmentOptions& o) noexcept {
  StepAdjustment r;
  const WalkSample s = pattern.sample(t);
  if (!s.swinging || limits.size() == 0) return r;
  const int k = s.step;
  const double t_td = pattern.touch_time(k), left = t_td - t;
  if (left < o.freeze) return r;
  // the ZMP that would bring the DCM to its reference at touch-down, and the closest one allowed
  const double E = std::exp(pattern.dcm().omega() * left);
  const Vector2 ref = pattern.dcm().sample(t_td).dcm;
  const Vector2 p = limits.project((ref - E * dcm) / (1.0 - E));
  r.step = k;
  r.touch_time = t_td;
  r.predicted_error = p + E * (dcm - p) - ref;
  if (r.predicted_error.norm() < o.threshold) return r;
  const Vector3 planned = pattern.step(k).pose;
  if (o.move_later_steps) {
    // the wanted place's offset from the stance foot, clamped to the reach box, back to the world
    const Side side = pattern.step(k).side;
    const Vector3 stance = planar_pose(pattern.foot_after(other(side), k));
    const FootstepLimits& lim = pattern.limits();
    const Vector3 off = step_offset(side, stance, Vector3(planned.x() + r.predicted_error.x(), planned.y() + r.predicted_error.y(), planned.z()));
    const double fwd = std::clamp(off.x(), -lim.max_backward, lim.max_forward);
    const double out = std::clamp(off.y(), lim.min_width, lim.max_width) * (side == Side::Left ? 1.0 : -1.0);
    const double c = std::cos(stance.z()), sn = std::sin(stance.z());
    const Vector2 place(stance.x() + c * fwd - sn * out, stance.y() + sn * fwd + c * out);
    const Vector2 wanted = planned.head<2>() + r.predicted_error, shift = place - planned.head<2>();
    if (shift.norm() > 1e-9 && pattern.shift_steps(k, shift, t)) r.moved = true, r.shift = shift;
    if (o.adapt_timing && (wanted - place).norm() > o.threshold) {
      const double early = std::max(t + 2.0 * o.freeze, pattern.lift_time(k) + o.min_swing);
      if (early < t_td - 1e-3 && pattern.retime_step(k, early, t)) r.retimed = true;
    }
    r.touch_time = pattern.touch_time(k);
    return r;
  }
  // the largest fraction of the shift the legs reach (bisection; the full shift first)
  double lo = 0.0, hi = 1.0;
  auto shifted = [&](double f) { return Vector3(planned.x() + f * r.predicted_error.x(), planned.y() + f * r.predicted_error.y(), planned.z()); };
  if (pattern.adjust_step(k, shifted(1.0), t)) {
    lo = 1.0;
  } else {
    for (int i = 0; i < 12; ++i) {
      const double mid = 0.5 * (lo + hi);
      (pattern.adjust_step(k, shifted(mid), t) ? lo : hi) = mid;
    }
    if (lo > 0.0) pattern.adjust_step(k, shifted(lo), t);
  }
  if (lo > 0.0) {
    r.moved = true;
    r.shift = lo * r.predicted_error;
  }
  return r;
}

}  // namespace sinew::locomotion
