// SPDX-License-Identifier: BSD-3-Clause
// Forward kinematics: placements, velocities, accelerations; equations in
// include/sinew/kinematics/forward.hpp (Featherstone 2008, section 4.4 and table 5.1).
#include "sinew/kinematics/forward.hpp"

#include "sinew/detail/check.hpp"

#include "joint_kernels.hpp"

namespace sinew {

void forward_kinematics(const Model& model, Data& data, ConstVectorRef q) noexcept {
  SINEW_CHECK_DATA(model, data);
  SINEW_CHECK_SIZES(model, q);
  const double* qd = q.data();
  for (int i = 1; i < model.njoints(); ++i) {
    const JointModel& j = model.joints[i];
    detail::joint_transform(j, qd + j.idx_q, data.liMi[i]);
    if (j.parent == 0) data.oMi[i] = data.liMi[i];
    else data.oMi[i] = data.oMi[j.parent] * data.liMi[i];
  }
}

void forward_kinematics(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v) noexcept {
  SINEW_CHECK_DATA(model, data);
  SINEW_CHECK_SIZES(model, q, v);
  const double* qd = q.data();
  for (int i = 1; i < model.njoints(); ++i) {
    const JointModel& j = model.joints[i];
    detail::joint_transform(j, qd + j.idx_q, data.liMi[i]);
    data.oMi[i] = j.parent == 0 ? data.liMi[i] : data.oMi[j.parent] * data.liMi[i];
    detail::velocity_step(j, data.liMi[i], j.parent == 0 ? nullptr : &data.v[j.parent], v.data(), data.v[i]);
  }
}

void forward_kinematics(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v,
                        ConstVectorRef a) noexcept {
  const double* qd = q.data();
  for (int i = 1; i < model.njoints(); ++i) {
    const JointModel& j = model.joints[i];
    detail::joint_transform(j, qd + j.idx_q, data.liMi[i]);
    const Motion vJ = detail::subspace_motion(j, v.data() + j.idx_v);
    if (j.parent == 0) {
      data.oMi[i] = data.liMi[i];
      data.v[i] = vJ;
      data.a[i] = Motion();
    } else {
      data.oMi[i] = data.oMi[j.parent] * data.liMi[i];
      data.v[i] = data.liMi[i].actInv(data.v[j.parent]) + vJ;
      data.a[i] = data.liMi[i].actInv(data.a[j.parent]);
    }
    // a_i = liMi^-1 a_parent + S qdd_i + v_i x (S qd_i)
    detail::add_subspace_motion(j, a.data() + j.idx_v, data.a[i]);
    data.a[i] += data.v[i].cross(vJ);
  }
}

void update_frame_placements(const Model& model, Data& data) noexcept {
  SINEW_CHECK_DATA(model, data);
  for (int f = 0; f < model.nframes(); ++f) {
    const Frame& fr = model.frames[f];
    data.oMf[f] = data.oMi[fr.parent_joint] * fr.placement;
  }
}

const SE3& update_frame_placement(const Model& model, Data& data, int f) noexcept {
  SINEW_CHECK_DATA(model, data);
  SINEW_CHECK_INDEX(f, model.nframes(), "frame");
  const Frame& fr = model.frames[f];
  data.oMf[f] = data.oMi[fr.parent_joint] * fr.placement;
  return data.oMf[f];
}

namespace {
// A joint-frame motion m seen from frame f: LOCAL at the frame origin, or world-aligned, or WORLD.
Motion express(const Model& model, const Data& data, int f, ReferenceFrame rf, const Motion& m) {
  const Frame& fr = model.frames[f];
  if (rf == ReferenceFrame::World) return data.oMi[fr.parent_joint].act(m);
  const Motion local = fr.placement.actInv(m);
  if (rf == ReferenceFrame::Local) return local;
  const Matrix3 R = data.oMi[fr.parent_joint].rotation * fr.placement.rotation;
  return {R * local.linear, R * local.angular};
}
}  // namespace

Motion frame_velocity(const Model& model, const Data& data, int f, ReferenceFrame rf) noexcept {
  SINEW_CHECK_INDEX(f, model.nframes(), "frame");
  return express(model, data, f, rf, data.v[model.frames[f].parent_joint]);
}

Motion frame_acceleration(const Model& model, const Data& data, int f, ReferenceFrame rf) noexcept {
  SINEW_CHECK_INDEX(f, model.nframes(), "frame");
  return express(model, data, f, rf, data.a[model.frames[f].parent_joint]);
}

Motion frame_classical_acceleration(const Model& model, const Data& data, int f, ReferenceFrame rf) noexcept {
  SINEW_CHECK_INDEX(f, model.nframes(), "frame");
  // Point acceleration of the frame origin: a_lin + w x v_lin (same in any axes), WORLD = world-aligned.
  const ReferenceFrame axes = rf == ReferenceFrame::Local ? ReferenceFrame::Local : ReferenceFrame::LocalWorldAligned;
  const Motion v = frame_velocity(model, data, f, axes);
  Motion a = frame_acceleration(model, data, f, axes);
  a.linear += v.angular.cross(v.linear);
  return a;
}

}  // namespace sinew
