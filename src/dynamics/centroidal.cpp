// SPDX-License-Identifier: BSD-3-Clause
// Centroidal momentum matrix and its time variation; equations in include/sinew/dynamics/centroidal.hpp.
#include "sinew/dynamics/centroidal.hpp"

#include "../kinematics/joint_kernels.hpp"
#include "sinew/kinematics/forward.hpp"

#include "sinew/detail/check.hpp"

namespace sinew {
namespace {

// Moves a world-frame wrench (about the world origin) to the point c, world axes.
Force about(const Vector3& c, const Force& f) { return {f.linear, f.angular - c.cross(f.linear)}; }

}  // namespace

const Matrix6X& centroidal_momentum_matrix(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v) noexcept {
  SINEW_CHECK_STATE(model, data, q, v);
  const int n = model.njoints();
  forward_kinematics(model, data, q);
  for (int i = 1; i < n; ++i) data.oYcrb[i] = model.origin_inertias[i].transformed(data.oMi[i]);
  OriginInertia total = model.origin_inertias[0];  // bodies merged into the world: they shift G, carry no momentum
  for (int i = n - 1; i >= 1; --i) {
    const int p = model.joints[i].parent;
    if (p == 0) total += data.oYcrb[i];
    else data.oYcrb[p] += data.oYcrb[i];
  }
  const Vector3 G = total.mass > 0.0 ? Vector3(total.h / total.mass) : Vector3::Zero();
  data.mass[0] = total.mass;
  data.com[0] = G;
  for (int i = 1; i < n; ++i) {
    const JointModel& j = model.joints[i];
    for (int k = 0; k < j.nv; ++k) {
      const Motion s = data.oMi[i].act(detail::subspace_column(j, k));
      const Force hk = about(G, data.oYcrb[i] * s);
      data.Ag.block<3, 1>(0, j.idx_v + k) = hk.linear;
      data.Ag.block<3, 1>(3, j.idx_v + k) = hk.angular;
    }
  }
  const Vector6 h = data.Ag * v;
  data.hg = Force(h);
  data.Ig = total.transformed(SE3(Matrix3::Identity(), -G)).matrix();
  return data.Ag;
}

const Force& centroidal_momentum_time_variation(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v) noexcept {
  centroidal_momentum_matrix(model, data, q, v);
  // RNEA forward pass with qdd = 0 and no gravity; body forces summed in the world frame.
  Force sum;
  for (int i = 1; i < model.njoints(); ++i) {
    const JointModel& j = model.joints[i];
    const Motion vJ = detail::velocity_step(j, data.liMi[i], j.parent == 0 ? nullptr : &data.v[j.parent], v.data(), data.v[i]);
    data.a[i] = j.parent == 0 ? Motion() : data.liMi[i].actInv(data.a[j.parent]);
    data.a[i] += data.v[i].cross(vJ);
    const OriginInertia& I = model.origin_inertias[i];
    sum += data.oMi[i].act(I * data.a[i] + data.v[i].cross(I * data.v[i]));
  }
  data.dAg_v = about(data.com[0], sum);
  return data.dAg_v;
}

}  // namespace sinew
