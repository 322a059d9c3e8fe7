// SPDX-License-Identifier: BSD-3-Clause
// Coriolis matrix by composite body factorisations; equations in include/sinew/dynamics/coriolis.hpp.
#include "sinew/dynamics/coriolis.hpp"

#include "sinew/kinematics/jacobian.hpp"
#include "spatial_matrix.hpp"

#include "sinew/detail/check.hpp"

namespace sinew {

const MatrixX& coriolis_matrix(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v) noexcept {
  SINEW_CHECK_STATE(model, data, q, v);
  compute_joint_jacobians_time_variation(model, data, q, v);  // data.oMi, data.ov, data.J, data.dJ
  const int n = model.njoints();
  for (int i = 1; i < n; ++i) {
    const OriginInertia oI = model.origin_inertias[i].transformed(data.oMi[i]);
    const Motion& V = data.ov[i];
    const Matrix6 Vx = V.cross_matrix();
    const Matrix6 Y = oI.matrix();
    data.oYmat[i] = Y;
    // V x* = -(V x)^T
    data.oB[i].noalias() = 0.5 * (-Vx.transpose() * Y - Y * Vx);
    data.oB[i] += 0.5 * detail::force_cross_bar((oI * V).vector());
  }
  for (int i = n - 1; i >= 1; --i) {
    const int p = model.joints[i].parent;
    if (p == 0) continue;
    data.oYmat[p] += data.oYmat[i];
    data.oB[p] += data.oB[i];
  }
  MatrixX& C = data.C;
  for (int i = 1; i < n; ++i) {
    const JointModel& ji = model.joints[i];
    const Matrix6& Y = data.oYmat[i];
    const Matrix6& B = data.oB[i];
    for (int kc = 0; kc < ji.nv; ++kc) {
      const int c = ji.idx_v + kc;
      const Vector6 s_c = data.J.col(c), ds_c = data.dJ.col(c);
      const Vector6 X = Y * ds_c + B * s_c;       // C(r, c) = s_r . X
      const Vector6 a = Y * s_c, b = B.transpose() * s_c;  // C(c, r) = a . ds_r + b . s_r
      for (int node = i; node != 0; node = model.joints[node].parent) {
        const JointModel& jr = model.joints[node];
        for (int kr = 0; kr < jr.nv; ++kr) {
          const int r = jr.idx_v + kr;
          C(r, c) = data.J.col(r).dot(X);
          C(c, r) = a.dot(data.dJ.col(r)) + b.dot(data.J.col(r));
        }
      }
    }
  }
  return C;
}

void mass_matrix_time_derivative(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v,
                                 Eigen::Ref<MatrixX> dM) noexcept {
  coriolis_matrix(model, data, q, v);
  dM = data.C + data.C.transpose();
}

}  // namespace sinew
