// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Footholds of a running legged robot: Raibert's heuristic with a capture-point term.
//
//   p_f = p_h + v T_st / 2 + k (v - v_cmd) + (h / g) (v x omega_cmd)
//
// p_h is the hip's (shoulder's) projection on the ground at touch-down, predicted along the
// commanded motion; v T_st / 2 puts the foot under the hip at mid-stance (Raibert 1986, the neutral
// point); k (v - v_cmd) with k = sqrt(h / g) is the capture-point correction (Pratt et al. 2006):
// it places the foot where the linear inverted pendulum of height h would come to the commanded
// speed; (h / g) (v x omega_cmd) leans the stance into a turn against the centrifugal force
// (Di Carlo et al. 2018, eq. 33; Kim et al. 2019). The offset from the hip is clipped to a disc of
// radius `max_offset` (the leg's reach at this height). Only x and y are computed; z is the ground.
#include "sinew/spatial/se3.hpp"

namespace sinew::locomotion {

struct FootholdOptions {
  double height = 0.3;      ///< h: the CoM's height above the ground (m)
  double gravity = 9.81;    ///< g (m/s^2)
  double gain = -1.0;       ///< k; < 0: sqrt(h / g)
  double max_offset = 0.2;  ///< largest horizontal distance from the hip (m)
};

/// The foothold (x, y) for a hip at `hip` (world, x and y read) at touch-down, the base's
/// horizontal velocity v and the commanded one (world), the commanded yaw rate and the stance
/// time. No allocation, no throw.
Eigen::Vector2d raibert_foothold(const Vector3& hip, const Vector3& v, const Vector3& v_cmd, double yaw_rate_cmd,
                                 double stance_time, const FootholdOptions& o) noexcept;

}  // namespace sinew::locomotion
