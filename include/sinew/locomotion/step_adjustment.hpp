// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Step adjustment: where to put the swing foot when the DCM has left its plan.
//
// In single support with the ZMP held at p, the DCM at touch-down, dt_td from now, is
// predicted by the pendulum:
//   xi_td = p + E (xi - p),   E = exp(omega dt_td)
// The plan expects xi_ref(t_td) there; the ZMP that would bring the DCM there is
//   p* = (xi_ref(t_td) - E xi) / (1 - E)
// While p* is inside the ZMP limits (the stance sole) the ankle can do it and no step moves.
// Otherwise the best the ankle can do is p, the point of the limits closest to p*, and the DCM
// lands at xi_td(p). When the predicted error e = xi_td(p) - xi_ref(t_td) exceeds `threshold`,
// the footstep is moved by e, and the DCM reference re-planned through it. The reference at
// touch-down moves with the footstep by a fraction alpha < 1 of the shift (it also depends on the
// steps after it), so re-evaluated every tick the shift converges to e_0 / alpha: the placement
// whose re-planned reference meets the predicted DCM, after which the next steps bring the DCM
// back (the DCM of Englsberger 2015 and the step adjustment of Khadiv et al. 2016 in their
// simplest, linear form). Nothing moves later than `freeze` before touch-down.
// move_later_steps (default): the footstep and all the later ones move by the shift (the walk
// goes on from where the robot was pushed to; WalkingPattern::shift_steps), so only the step's
// offset from its stance foot is limited, and the shift is the point of the legs' reach (the
// footsteps.hpp box in the stance foot's frame) closest to the wanted place: each offset clamped
// to its range. A push the swing foot cannot catch (a crossing step) is then caught by the next
// one, which can open the stance as wide as the legs reach.
// Otherwise only the footstep moves (the next ones unchanged), and a move the legs cannot reach
// is shortened along e until it fits (the next step must stay reachable from it too).
#include "sinew/locomotion/walking_pattern.hpp"

namespace sinew::locomotion {

struct StepAdjustmentOptions {
  double threshold = 0.01;  ///< m of predicted DCM error at touch-down before a step moves
  double freeze = 0.1;      ///< s before touch-down after which the step stays
  bool move_later_steps = true;  ///< the later footsteps move with the adjusted one
  /// Step timing: when the legs' reach clips the move by more than `threshold` (a crossing step,
  /// a step longer than the legs), the swing lands early, at 2 freeze from now but no sooner than
  /// min_swing after its lift-off: the DCM runs away for less time and the next step, which can
  /// reach, comes sooner (WalkingPattern::retime_step). With move_later_steps only.
  bool adapt_timing = true;
  double min_swing = 0.3;   ///< s, the shortest swing
};

struct StepAdjustment {
  bool moved = false;
  int step = -1;
  Vector2 predicted_error = Vector2::Zero();  ///< xi_td - xi_ref(t_td)
  Vector2 shift = Vector2::Zero();            ///< what the footstep moved by (after the limits)
  bool retimed = false;                       ///< the step lands earlier than planned
  double touch_time = 0;                      ///< its touch-down time after this call
};

/// Applies the step adjustment at time t to `pattern` for the measured DCM and the ZMP limits of
/// the stance (no allocation). An empty polygon leaves the ZMP free: nothing moves.
StepAdjustment adjust_footstep(WalkingPattern& pattern, double t, const Vector2& dcm, const SupportPolygon& zmp_limits,
                               const StepAdjustmentOptions& options = {}) noexcept;
/// The same with the ZMP held at one point (a polygon of one vertex).
StepAdjustment adjust_footstep(WalkingPattern& pattern, double t, const Vector2& dcm, const Vector2& zmp,
                               const StepAdjustmentOptions& options = {}) noexcept;

}  // namespace sinew::locomotion
