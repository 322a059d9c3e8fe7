// SPDX-License-Identifier: BSD-3-Clause
// Centre of mass, its velocity and Jacobian; equations in include/sinew/kinematics/center_of_mass.hpp.
#include "sinew/kinematics/center_of_mass.hpp"

#include "sinew/detail/check.hpp"

#include "joint_kernels.hpp"
#include "sinew/kinematics/forward.hpp"
#include "sinew/kinematics/jacobian.hpp"

namespace sinew {

namespace {
// Subtree masses and centres of mass from data.oMi (backward pass over the tree).
void subtree_coms(const Model& model, Data& data) {
  const int n = model.njoints();
  for (int i = 0; i < n; ++i) {
    const Inertia& I = model.inertias[i];
    data.mass[i] = I.mass;
    data.com[i] = I.mass * data.oMi[i].act(I.lever);
  }
  for (int i = n - 1; i > 0; --i) {
    const int p = model.joints[i].parent;
    data.mass[p] += data.mass[i];
    data.com[p] += data.com[i];
  }
  for (int i = 0; i < n; ++i) {
    if (data.mass[i] > 0) data.com[i] /= data.mass[i];
    else data.com[i] = data.oMi[i].translation;
  }
}
}  // namespace

const Vector3& center_of_mass(const Model& model, Data& data, ConstVectorRef q) noexcept {
  SINEW_CHECK_DATA(model, data);
  SINEW_CHECK_SIZES(model, q);
  forward_kinematics(model, data, q);
  subtree_coms(model, data);
  return data.com[0];
}

const Vector3& center_of_mass(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v) noexcept {
  SINEW_CHECK_DATA(model, data);
  SINEW_CHECK_SIZES(model, q, v);
  forward_kinematics(model, data, q, v);
  subtree_coms(model, data);
  // momentum route: vc = sum_i m_i R_i (v_i + w_i x c_i) / m
  Vector3 p = Vector3::Zero();
  for (int i = 1; i < model.njoints(); ++i) {
    const Inertia& I = model.inertias[i];
    p += I.mass * (data.oMi[i].rotation * (data.v[i].linear + data.v[i].angular.cross(I.lever)));
  }
  data.vcom = data.mass[0] > 0 ? Vector3(p / data.mass[0]) : Vector3::Zero();
  return data.com[0];
}

const Matrix3X& jacobian_center_of_mass(const Model& model, Data& data, ConstVectorRef q) noexcept {
  SINEW_CHECK_DATA(model, data);
  SINEW_CHECK_SIZES(model, q);
  compute_joint_jacobians(model, data, q);
  subtree_coms(model, data);
  const double m = data.mass[0];
  for (int i = 1; i < model.njoints(); ++i) {
    const JointModel& j = model.joints[i];
    const double w = m > 0 ? data.mass[i] / m : 0.0;
    for (int k = j.idx_v; k < j.idx_v + j.nv; ++k)
      data.Jcom.col(k) = w * (data.J.col(k).head<3>() + data.J.col(k).tail<3>().cross(data.com[i]));
  }
  return data.Jcom;
}

}  // namespace sinew
