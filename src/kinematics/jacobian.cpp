// SPDX-License-Identifier: BSD-3-Clause
// Joint and frame Jacobians and their time variation; equations in include/sinew/kinematics/jacobian.hpp.
#include "sinew/kinematics/jacobian.hpp"

#include "sinew/detail/check.hpp"

#include "joint_kernels.hpp"
#include "sinew/kinematics/forward.hpp"

namespace sinew {

void compute_joint_jacobians(const Model& model, Data& data) noexcept {
  SINEW_CHECK_DATA(model, data);
  for (int i = 1; i < model.njoints(); ++i) detail::world_columns(model.joints[i], data.oMi[i], data.J);
}

void compute_joint_jacobians(const Model& model, Data& data, ConstVectorRef q) noexcept {
  SINEW_CHECK_DATA(model, data);
  SINEW_CHECK_SIZES(model, q);
  const double* qd = q.data();
  for (int i = 1; i < model.njoints(); ++i) {
    const JointModel& j = model.joints[i];
    detail::joint_transform(j, qd + j.idx_q, data.liMi[i]);
    data.oMi[i] = j.parent == 0 ? data.liMi[i] : data.oMi[j.parent] * data.liMi[i];
    detail::world_columns(j, data.oMi[i], data.J);
  }
}

void compute_joint_jacobians_time_variation(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v) noexcept {
  SINEW_CHECK_DATA(model, data);
  SINEW_CHECK_SIZES(model, q, v);
  forward_kinematics(model, data, q, v);
  for (int i = 1; i < model.njoints(); ++i) {
    const JointModel& j = model.joints[i];
    detail::world_columns(j, data.oMi[i], data.J);
    data.ov[i] = data.oMi[i].act(data.v[i]);
    // dJ_k = ov_i x J_k  (S is constant in the joint frame)
    for (int k = j.idx_v; k < j.idx_v + j.nv; ++k) {
      const Motion col = data.ov[i].cross(Motion(data.J.col(k)));
      data.dJ.col(k) = col.vector();
    }
  }
}

namespace {
void jacobian_at(const Model& model, const Data& data, int joint, const SE3& oMf, ReferenceFrame rf, MatrixRef J) {
  detail::set_zero(J);
  for (int s : model.supports[joint]) {
    const JointModel& j = model.joints[s];
    for (int k = j.idx_v; k < j.idx_v + j.nv; ++k) {
      auto col = J.template block<6, 1>(0, k);
      col = data.J.template block<6, 1>(0, k);
      detail::world_column_to(rf, oMf, col);
    }
  }
}
}  // namespace

void joint_jacobian(const Model& model, const Data& data, int joint, ReferenceFrame rf, MatrixRef J) noexcept {
  SINEW_CHECK_INDEX(joint, model.njoints(), "joint");
  SINEW_DEBUG_CHECK(J.rows() == 6 && J.cols() == model.nv, "%s: J must be 6 x nv", __func__);
  jacobian_at(model, data, joint, data.oMi[joint], rf, J);
}

void frame_jacobian(const Model& model, const Data& data, int frame, ReferenceFrame rf, MatrixRef J) noexcept {
  SINEW_CHECK_INDEX(frame, model.nframes(), "frame");
  SINEW_DEBUG_CHECK(J.rows() == 6 && J.cols() == model.nv, "%s: J must be 6 x nv", __func__);
  const Frame& f = model.frames[frame];
  jacobian_at(model, data, f.parent_joint, data.oMi[f.parent_joint] * f.placement, rf, J);
}

void frame_jacobian_time_variation(const Model& model, const Data& data, int frame, ReferenceFrame rf,
                                   MatrixRef dJ) noexcept {
  const Frame& f = model.frames[frame];
  const SE3 oMf = data.oMi[f.parent_joint] * f.placement;
  const Motion& ov = data.ov[f.parent_joint];
  const Vector3 p_dot = ov.linear + ov.angular.cross(oMf.translation);  // world velocity of the frame origin
  detail::set_zero(dJ);
  for (int s : model.supports[f.parent_joint]) {
    const JointModel& j = model.joints[s];
    for (int k = j.idx_v; k < j.idx_v + j.nv; ++k) {
      if (rf == ReferenceFrame::World) {
        dJ.col(k) = data.dJ.col(k);
        continue;
      }
      // LWA: d/dt [J_lin - p x J_ang] = dJ_lin - p x dJ_ang - p_dot x J_ang
      const Vector3 Jw = data.J.col(k).tail<3>(), dJw = data.dJ.col(k).tail<3>();
      const Vector3 Jv = data.J.col(k).head<3>() - oMf.translation.cross(Jw);
      const Vector3 dJv = data.dJ.col(k).head<3>() - oMf.translation.cross(dJw) - p_dot.cross(Jw);
      if (rf == ReferenceFrame::LocalWorldAligned) {
        dJ.col(k).head<3>() = dJv;
        dJ.col(k).tail<3>() = dJw;
      } else {  // LOCAL: d/dt (R^T x) = R^T (dx - w x x)
        const Matrix3 Rt = oMf.rotation.transpose();
        dJ.col(k).head<3>() = Rt * (dJv - ov.angular.cross(Jv));
        dJ.col(k).tail<3>() = Rt * (dJw - ov.angular.cross(Jw));
      }
    }
  }
}

void compute_frame_jacobian(const Model& model, Data& data, ConstVectorRef q, int frame, ReferenceFrame rf,
                            MatrixRef J) noexcept {
  const Frame& f = model.frames[frame];
  const std::vector<int>& chain = model.supports[f.parent_joint];
  const double* qd = q.data();
  // kinematics of the supporting chain only
  for (int i : chain) {
    const JointModel& j = model.joints[i];
    detail::joint_transform(j, qd + j.idx_q, data.liMi[i]);
    data.oMi[i] = j.parent == 0 ? data.liMi[i] : data.oMi[j.parent] * data.liMi[i];
  }
  const SE3& oMf = data.oMf[frame] = data.oMi[f.parent_joint] * f.placement;
  detail::set_zero(J);
  for (int i : chain) {
    const JointModel& j = model.joints[i];
    detail::world_columns(j, data.oMi[i], J);
    for (int k = j.idx_v; k < j.idx_v + j.nv; ++k) detail::world_column_to(rf, oMf, J.template block<6, 1>(0, k));
  }
}

}  // namespace sinew
