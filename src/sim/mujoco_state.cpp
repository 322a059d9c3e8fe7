// SPDX-License-Identifier: BSD-3-Clause
// qpos / qvel <-> q / v for MJCF-converted models (include/sinew/sim/mujoco_state.hpp).
#include "sinew/sim/mujoco_state.hpp"

namespace sinew::sim {

namespace {
Matrix3 rotation_xyzw(ConstVectorRef q, int i) {
  return Quaternion(q[i + 3], q[i], q[i + 1], q[i + 2]).normalized().toRotationMatrix();
}
}  // namespace

void q_from_mujoco(const Model& model, const double* qpos, VectorRef q) noexcept {
  for (int i = 1; i < model.njoints(); ++i) {
    const JointModel& j = model.joints[static_cast<std::size_t>(i)];
    const double* x = qpos + j.idx_q;
    double* y = q.data() + j.idx_q;
    int k = 0;
    if (j.type == JointType::FreeFlyer) y[0] = x[0], y[1] = x[1], y[2] = x[2], k = 3;
    if (j.type == JointType::FreeFlyer || j.type == JointType::Spherical) {
      y[k] = x[k + 1], y[k + 1] = x[k + 2], y[k + 2] = x[k + 3], y[k + 3] = x[k];
    } else {
      for (int c = 0; c < j.nq; ++c) y[c] = x[c];
    }
  }
}

void q_to_mujoco(const Model& model, ConstVectorRef q, double* qpos) noexcept {
  for (int i = 1; i < model.njoints(); ++i) {
    const JointModel& j = model.joints[static_cast<std::size_t>(i)];
    const double* x = q.data() + j.idx_q;
    double* y = qpos + j.idx_q;
    int k = 0;
    if (j.type == JointType::FreeFlyer) y[0] = x[0], y[1] = x[1], y[2] = x[2], k = 3;
    if (j.type == JointType::FreeFlyer || j.type == JointType::Spherical) {
      y[k] = x[k + 3], y[k + 1] = x[k], y[k + 2] = x[k + 1], y[k + 3] = x[k + 2];
    } else {
      for (int c = 0; c < j.nq; ++c) y[c] = x[c];
    }
  }
}

void v_from_mujoco(const Model& model, ConstVectorRef q, const double* qvel, VectorRef v) noexcept {
  for (int i = 0; i < model.nv; ++i) v[i] = qvel[i];
  for (int i = 1; i < model.njoints(); ++i) {
    const JointModel& j = model.joints[static_cast<std::size_t>(i)];
    if (j.type != JointType::FreeFlyer) continue;
    v.segment<3>(j.idx_v) = rotation_xyzw(q, j.idx_q + 3).transpose() * Vector3(qvel[j.idx_v], qvel[j.idx_v + 1], qvel[j.idx_v + 2]);
  }
}

void v_to_mujoco(const Model& model, ConstVectorRef q, ConstVectorRef v, double* qvel) noexcept {
  for (int i = 0; i < model.nv; ++i) qvel[i] = v[i];
  for (int i = 1; i < model.njoints(); ++i) {
    const JointModel& j = model.joints[static_cast<std::size_t>(i)];
    if (j.type != JointType::FreeFlyer) continue;
    const Vector3 w = rotation_xyzw(q, j.idx_q + 3) * v.segment<3>(j.idx_v);
    for (int c = 0; c < 3; ++c) qvel[j.idx_v + c] = w[c];
  }
}

}  // namespace sinew::sim
