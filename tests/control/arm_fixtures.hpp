// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Shared pieces of the arm-control tests: bundled models, a well-conditioned UR5 posture, frame
// poses and the displacement of a frame from a reference pose.
#include <string>

#include "sinew/kinematics/forward.hpp"
#include "sinew/model/urdf.hpp"
#include "sinew/spatial/so3.hpp"

namespace sinew::test {

inline Model load_model(const char* name) { return load_urdf(std::string(SINEW_MODELS_DIR) + "/" + name); }

/// A UR5 posture away from its singularities (elbow bent, wrist not aligned).
inline VectorX ur5_q0() {
  VectorX q(6);
  q << 0.1, -1.0, 1.2, -0.4, 1.0, 0.3;
  return q;
}

inline SE3 pose_of(const Model& m, const VectorX& q, int frame) {
  Data d(m);
  forward_kinematics(m, d, q);
  return update_frame_placement(m, d, frame);
}

/// [p - p_d; log3(R R_d^T)]: the displacement of pose T from ref, world axes.
inline Vector6 displacement(const SE3& T, const SE3& ref) {
  Vector6 x;
  x.head<3>() = T.translation - ref.translation;
  x.tail<3>() = log3(T.rotation * ref.rotation.transpose());
  return x;
}

}  // namespace sinew::test
