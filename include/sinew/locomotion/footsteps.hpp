// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Footsteps: a plan from a velocity command, and the check of a plan against the legs' reach.
//
// A footstep is a sole placement on flat ground, (x, y, yaw). The planner walks a reference
// frame c (between the feet, its x axis the walking direction) along the command (v_x, v_y,
// omega_z), given in c's axes, one step period T = single + double support per step:
//   c_{k+1} = c_k (+) (v_x T, d_y, omega_z T)   (the displacement in the frame of the mid-step yaw)
// and puts the stepping foot at c_{k+1} (+) (0, +-width / 2, 0). Sideways, d_y = 2 v_y T on the
// steps of the foot on the side of the motion and 0 on the others: the leading foot opens the
// stance and the trailing foot closes it back to `width`, so the feet never come closer than the
// nominal width. The first step is taken by the foot on the side of the motion (left for a turn
// to the left, or for a straight walk); the last step closes the stance: the stepping foot is put
// beside the other at the nominal width, the frame c not moving.
//
// Reach: each step, in the frame of the stance foot (the other foot where it last landed), must
// have its forward offset in [-max_backward, max_forward], its outward offset (y for a left
// step, -y for a right one) in [min_width, max_width] and its yaw relative to the stance foot in
// [-max_yaw, max_yaw]. A command that needs a longer step is refused, naming the command.
#include <cstdint>
#include <vector>

#include "sinew/spatial/se3.hpp"

namespace sinew::locomotion {

enum class Side : std::uint8_t { Left = 0, Right = 1 };
const char* to_string(Side s) noexcept;
inline Side other(Side s) noexcept { return s == Side::Left ? Side::Right : Side::Left; }

/// A sole placement on the ground plane: x, y (m) and yaw (rad).
struct Footstep {
  Side side = Side::Left;
  Vector3 pose = Vector3::Zero();  ///< (x, y, yaw)
};

struct FootstepLimits {
  double max_forward = 0.30, max_backward = 0.15;  ///< m, along the stance foot's x axis
  double min_width = 0.14, max_width = 0.40;       ///< m, outward from the stance foot's centre
  double max_yaw = 0.40;                           ///< rad, relative to the stance foot
};

struct FootstepPlannerOptions {
  double width = 0.20;           ///< nominal distance between the sole centres (m)
  double step_period = 0.7;      ///< T = single + double support (s)
  FootstepLimits limits;
};

/// The plan of `steps` steps (the last one closing the stance) from the feet at `left`, `right`
/// (x, y, yaw) for the command (v_x, v_y, omega_z) in m/s and rad/s. Throws ArgumentError when
/// steps < 1, a number is not finite, or a step would leave the limits (naming the command and
/// the limit it exceeds).
std::vector<Footstep> plan_footsteps(const Vector3& left, const Vector3& right, const Vector3& command, int steps,
                                     const FootstepPlannerOptions& options = {});

/// Throws ArgumentError naming the step (its index and side) and the offset outside the limits.
void check_footsteps(const Vector3& left, const Vector3& right, const std::vector<Footstep>& steps,
                     const FootstepLimits& limits);

/// The offset of a step at `pose` from the stance foot at `stance`, in the stance foot's frame:
/// (forward, outward, relative yaw), outward being +y for a left step and -y for a right one.
Vector3 step_offset(Side side, const Vector3& stance, const Vector3& pose) noexcept;

/// The sole placement of (x, y, yaw) on the plane z.
SE3 sole_placement(const Vector3& pose, double z) noexcept;
/// (x, y, yaw) of a placement (yaw of its x axis projected on the ground).
Vector3 planar_pose(const SE3& M) noexcept;
/// Angle wrapped to (-pi, pi].
double wrap_angle(double a) noexcept;

}  // namespace sinew::locomotion
