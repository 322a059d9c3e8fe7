// SPDX-License-Identifier: BSD-3-Clause
// Raibert's foothold heuristic with the capture-point term (locomotion/foothold.hpp).
#include "sinew/locomotion/foothold.hpp"

#include <cmath>

namespace sinew::locomotion {

Eigen::Vector2d raibert_foothold(const Vector3& hip, const Vector3& v, const Vector3& v_cmd, double yaw_rate_cmd,
                                 double stance_time, const FootholdOptions& o) noexcept {
  const double k = o.gain >= 0 ? o.gain : std::sqrt(o.height / o.gravity);
  const Eigen::Vector2d vh = v.head<2>(), vc = v_cmd.head<2>();
  Eigen::Vector2d off = 0.5 * stance_time * vh + k * (vh - vc);
  // v x omega with omega = (0, 0, w): (v_y w, -v_x w)
  off += (o.height / o.gravity) * Eigen::Vector2d(v.y() * yaw_rate_cmd, -v.x() * yaw_rate_cmd);
  const double n = off.norm();
  if (n > o.max_offset) off *= o.max_offset / n;
  return hip.head<2>() + off;
}

}  // namespace sinew::locomotion
