// Analytic derivatives of RNEA; equations in include/sinew/dynamics/rnea_derivatives.hpp
// (Carpentier and Mansard, RSS 2018, section IV).
#include "sinew/dynamics/rnea_derivatives.hpp"

#include "../kinematics/joint_kernels.hpp"
#include "spatial_matrix.hpp"

namespace sinew {
namespace {

// Matrix of m -> m x* f for f = [f; n] (skew): [[0, -[f]], [-[f], -[n]]].
Matrix6 force_bar(const Vector6& f) {
  Matrix6 X = Matrix6::Zero();
  const Matrix3 F = hat(Vector3(f.head<3>()));
  X.topRightCorner<3, 3>() = -F;
  X.bottomLeftCorner<3, 3>() = -F;
  X.bottomRightCorner<3, 3>() = -hat(Vector3(f.tail<3>()));
  return X;
}

int subtree_dof_end(const Model& model, int i) {
  const int e = model.subtree_end[i];
  return e < model.njoints() ? model.joints[e].idx_v : model.nv;
}

}  // namespace

void rnea_derivatives(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v, ConstVectorRef a) noexcept {
  const int n = model.njoints();
  const Vector6 minus_g = -model.gravity.vector();
  for (int i = 1; i < n; ++i) {
    const JointModel& j = model.joints[i];
    const int iv = j.idx_v, nvi = j.nv;
    detail::joint_transform(j, q.data() + j.idx_q, data.liMi[i]);
    data.oMi[i] = j.parent == 0 ? data.liMi[i] : data.oMi[j.parent] * data.liMi[i];
    detail::world_columns(j, data.oMi[i], data.J);
    const auto Ji = data.J.middleCols(iv, nvi);
    const Vector6 V_par = j.parent == 0 ? Vector6::Zero() : data.ov[j.parent].vector();
    const Vector6& A_par = j.parent == 0 ? minus_g : data.oa_gf[j.parent];
    const Vector6 V = V_par + Ji * v.segment(iv, nvi);
    const Matrix6 adV = Motion(V).cross_matrix();
    data.ov[i] = Motion(V);
    data.dJ.middleCols(iv, nvi).noalias() = adV * Ji;
    data.oa_gf[i] = A_par + Ji * a.segment(iv, nvi) + data.dJ.middleCols(iv, nvi) * v.segment(iv, nvi);
    const Matrix6 adA_par = Motion(A_par).cross_matrix();
    if (j.parent == 0) {
      data.dVdq.middleCols(iv, nvi).setZero();
      data.dAdq.middleCols(iv, nvi).noalias() = adA_par * Ji;
    } else {
      const Matrix6 adV_par = Motion(V_par).cross_matrix();
      data.dVdq.middleCols(iv, nvi).noalias() = adV_par * Ji;
      data.dAdq.middleCols(iv, nvi).noalias() = adA_par * Ji + adV_par * data.dVdq.middleCols(iv, nvi);
    }
    data.dAdv.middleCols(iv, nvi) = data.dJ.middleCols(iv, nvi) + data.dVdq.middleCols(iv, nvi);
    const Matrix6 Y = data.Ibody[i].transformed(data.oMi[i]).matrix();
    const Vector6 h = Y * V;
    data.oYmat[i] = Y;
    // V x* = -(V x)^T
    data.of[i].noalias() = Y * data.oa_gf[i] - adV.transpose() * h;
    data.oB[i].noalias() = -adV.transpose() * Y - Y * adV;
    data.oB[i] += force_bar(h);
  }
  for (int i = n - 1; i >= 1; --i) {
    const JointModel& j = model.joints[i];
    const int iv = j.idx_v, nvi = j.nv, end = subtree_dof_end(model, i);
    const auto Ji = data.J.middleCols(iv, nvi);
    const Matrix6& Yc = data.oYmat[i];
    const Matrix6& Dc = data.oB[i];
    const Vector6& fc = data.of[i];
    data.tau.segment(iv, nvi).noalias() = Ji.transpose() * fc;
    // column quantities of joint i (its subtree is complete now)
    for (int k = 0; k < nvi; ++k) {
      const Force Jxf = Motion(Vector6(Ji.col(k))).cross(Force(fc));
      data.dFdq.col(iv + k) = Jxf.vector();
    }
    data.dFdq.middleCols(iv, nvi).noalias() += Yc * data.dAdq.middleCols(iv, nvi) + Dc * data.dVdq.middleCols(iv, nvi);
    data.dFdv.middleCols(iv, nvi).noalias() = Yc * data.dAdv.middleCols(iv, nvi) + Dc * Ji;
    // rows of joint i: the joint itself and the joints below it
    const Eigen::Matrix<double, Eigen::Dynamic, 6, 0, 6, 6> R1 = Ji.transpose() * Yc, R2 = Ji.transpose() * Dc;
    data.dtau_dq.block(iv, iv, nvi, nvi).noalias() = R1 * data.dAdq.middleCols(iv, nvi) + R2 * data.dVdq.middleCols(iv, nvi);
    if (end > iv + nvi)
      data.dtau_dq.block(iv, iv + nvi, nvi, end - iv - nvi).noalias() = Ji.transpose() * data.dFdq.middleCols(iv + nvi, end - iv - nvi);
    data.dtau_dv.block(iv, iv, nvi, end - iv).noalias() = Ji.transpose() * data.dFdv.middleCols(iv, end - iv);
    // rows of joint i against the joints above it
    for (int c = data.dof_parent[iv]; c >= 0; c = data.dof_parent[c]) {
      data.dtau_dq.block(iv, c, nvi, 1).noalias() = R1 * data.dAdq.col(c) + R2 * data.dVdq.col(c);
      data.dtau_dv.block(iv, c, nvi, 1).noalias() = R1 * data.dAdv.col(c) + R2 * data.J.col(c);
    }
    if (j.parent != 0) {
      data.oYmat[j.parent] += Yc;
      data.oB[j.parent] += Dc;
      data.of[j.parent] += fc;
    }
  }
  // Entries coupling dofs on different branches are structurally zero: zeroed by Data, never written.
  for (int k = 0; k < model.nv; ++k) data.tau[k] += model.armature[k] * a[k];
}

}  // namespace sinew
