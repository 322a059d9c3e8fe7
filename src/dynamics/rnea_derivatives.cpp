// SPDX-License-Identifier: BSD-3-Clause
// Analytic derivatives of RNEA; equations in include/sinew/dynamics/rnea_derivatives.hpp
// (Carpentier and Mansard, RSS 2018, section IV).
#include "sinew/dynamics/rnea_derivatives.hpp"

#include "../kinematics/joint_kernels.hpp"
#include "spatial_matrix.hpp"

#include "sinew/detail/check.hpp"

namespace sinew {
namespace {

// One joint of the forward pass; NV is 1 (most joints: fixed-size, unrolled) or Dynamic.
template <int NV>
void forward_step(const Model& model, Data& data, int i, const double* q, ConstVectorRef v, ConstVectorRef a,
                  const Vector6& minus_g) {
  DerivativeData& D = *data.derivatives;
  const JointModel& j = model.joints[i];
  const int iv = j.idx_v, nvi = j.nv;
  detail::joint_transform(j, q + j.idx_q, data.liMi[i]);
  data.oMi[i] = j.parent == 0 ? data.liMi[i] : data.oMi[j.parent] * data.liMi[i];
  detail::world_columns(j, data.oMi[i], data.J);
  const auto Ji = data.J.template middleCols<NV>(iv, nvi);
  auto dJ = data.dJ.template middleCols<NV>(iv, nvi);
  auto dVdq = D.dVdq.template middleCols<NV>(iv, nvi);
  auto dAdq = D.dAdq.template middleCols<NV>(iv, nvi);
  const Vector6 V_par = j.parent == 0 ? Vector6::Zero() : data.ov[j.parent].vector();
  const Vector6& A_par = j.parent == 0 ? minus_g : D.oa_gf[j.parent];
  const Vector6 V = V_par + Ji * v.template segment<NV>(iv, nvi);
  const Motion mV(V), mV_par(V_par), mA_par(A_par);
  data.ov[i] = mV;
  for (int k = 0; k < nvi; ++k) {
    const Motion s(Vector6(Ji.col(k)));
    dJ.col(k) = mV.cross(s).vector();
    const Motion dv = mV_par.cross(s);
    dVdq.col(k) = dv.vector();
    dAdq.col(k) = (mA_par.cross(s) + mV_par.cross(dv)).vector();
  }
  D.dAdv.template middleCols<NV>(iv, nvi) = dJ + dVdq;
  D.oa_gf[i] = A_par + Ji * a.template segment<NV>(iv, nvi) + dJ * v.template segment<NV>(iv, nvi);
  const Matrix6 Y = model.origin_inertias[i].transformed(data.oMi[i]).matrix();
  const Matrix6 adV = mV.cross_matrix();
  const Vector6 h = Y * V;
  data.oYmat[i] = Y;
  // V x* = -(V x)^T
  D.of[i].noalias() = Y * D.oa_gf[i] - adV.transpose() * h;
  // -(V x)^T Y - Y (V x) = -(X + X^T) with X = (V x)^T Y, since Y is symmetric
  const Matrix6 X = adV.transpose() * Y;
  data.oB[i] = detail::force_cross_bar(h) - X - X.transpose();
}

// One joint of the backward pass: its rows of dtau/dq and dtau/dv, then the composite sums.
template <int NV>
void backward_step(const Model& model, Data& data, int i) {
  DerivativeData& D = *data.derivatives;
  const JointModel& j = model.joints[i];
  const int iv = j.idx_v, nvi = j.nv, end = model.dof_subtree_end[iv];
  const auto Ji = data.J.template middleCols<NV>(iv, nvi);
  const Matrix6& Yc = data.oYmat[i];
  const Matrix6& Dc = data.oB[i];
  const Vector6& fc = D.of[i];
  data.tau.template segment<NV>(iv, nvi).noalias() = Ji.transpose() * fc;
  auto dFdq = D.dFdq.template middleCols<NV>(iv, nvi);
  for (int k = 0; k < nvi; ++k) dFdq.col(k) = Motion(Vector6(Ji.col(k))).cross(Force(fc)).vector();
  dFdq.noalias() += Yc * D.dAdq.template middleCols<NV>(iv, nvi) + Dc * D.dVdq.template middleCols<NV>(iv, nvi);
  D.dFdv.template middleCols<NV>(iv, nvi).noalias() = Yc * D.dAdv.template middleCols<NV>(iv, nvi) + Dc * Ji;
  // rows of joint i: the joint itself and the joints below it
  using Rows = Eigen::Matrix<double, NV, 6, (NV == 1 ? Eigen::RowMajor : Eigen::ColMajor), (NV == 1 ? 1 : 6), 6>;
  const Rows R1 = Ji.transpose() * Yc, R2 = Ji.transpose() * Dc;
  D.dtau_dq.template block<NV, NV>(iv, iv, nvi, nvi).noalias() =
      R1 * D.dAdq.template middleCols<NV>(iv, nvi) + R2 * D.dVdq.template middleCols<NV>(iv, nvi);
  if (end > iv + nvi)
    D.dtau_dq.block(iv, iv + nvi, nvi, end - iv - nvi).noalias() = Ji.transpose() * D.dFdq.middleCols(iv + nvi, end - iv - nvi);
  D.dtau_dv.block(iv, iv, nvi, end - iv).noalias() = Ji.transpose() * D.dFdv.middleCols(iv, end - iv);
  // rows of joint i against the joints above it
  for (int c = model.dof_parent[iv]; c >= 0; c = model.dof_parent[c]) {
    D.dtau_dq.template block<NV, 1>(iv, c, nvi, 1).noalias() = R1 * D.dAdq.col(c) + R2 * D.dVdq.col(c);
    D.dtau_dv.template block<NV, 1>(iv, c, nvi, 1).noalias() = R1 * D.dAdv.col(c) + R2 * data.J.col(c);
  }
  if (j.parent != 0) {
    data.oYmat[j.parent] += Yc;
    data.oB[j.parent] += Dc;
    D.of[j.parent] += fc;
  }
}

}  // namespace

void rnea_derivatives(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v, ConstVectorRef a) noexcept {
  SINEW_CHECK_STATE(model, data, q, v, a);
  data.reserve_derivatives(model);  // allocates on the first call only
  const int n = model.njoints();
  const Vector6 minus_g = -model.gravity.vector();
  for (int i = 1; i < n; ++i) {
    if (model.joints[i].nv == 1) forward_step<1>(model, data, i, q.data(), v, a, minus_g);
    else forward_step<Eigen::Dynamic>(model, data, i, q.data(), v, a, minus_g);
  }
  for (int i = n - 1; i >= 1; --i) {
    if (model.joints[i].nv == 1) backward_step<1>(model, data, i);
    else backward_step<Eigen::Dynamic>(model, data, i);
  }
  // Entries coupling dofs on different branches are structurally zero: zeroed by DerivativeData, never written.
  for (int k = 0; k < model.nv; ++k) data.tau[k] += model.armature[k] * a[k];
}

}  // namespace sinew
