// SPDX-License-Identifier: BSD-3-Clause
// Step adjustment from the DCM predicted at touch-down (locomotion/step_adjustment.hpp).
#include "sinew/locomotion/step_adjustment.hpp"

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
  if (!s.swinging) return r;
  const int k = s.step;
  const double t_td = pattern.touch_time(k), left = t_td - t;
  if (left < o.freeze) return r;
  if (limits.size() == 0) return r;
  const double E = std::exp(pattern.dcm().omega() * left);
  const Vector2 ref = pattern.dcm().sample(t_td).dcm;
  const Vector2 needed = (ref - E * dcm) / (1.0 - E);
  const Vector2 p = limits.project(needed);
  const Vector2 xi_td = p + E * (dcm - p);
  r.step = k;
  r.predicted_error = xi_td - ref;
  if (r.predicted_error.norm() < o.threshold) return r;
  const Vector3 planned = pattern.step(k).pose;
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
