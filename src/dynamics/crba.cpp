// SPDX-License-Identifier: BSD-3-Clause
// Composite rigid-body algorithm; equations in include/sinew/dynamics/crba.hpp
// (Featherstone 2008, table 6.2).
#include "sinew/dynamics/crba.hpp"

#include "../kinematics/joint_kernels.hpp"

#include "sinew/detail/check.hpp"

namespace sinew {

const MatrixX& crba(const Model& model, Data& data, ConstVectorRef q) noexcept {
  SINEW_CHECK_STATE(model, data, q);
  const int n = model.njoints();
  for (int i = 1; i < n; ++i) {
    const JointModel& j = model.joints[i];
    detail::joint_transform(j, q.data() + j.idx_q, data.liMi[i]);
    data.Ycrb[i] = model.origin_inertias[i];
  }
  MatrixX& M = data.M;
  double col[6];
  for (int i = n - 1; i >= 1; --i) {
    const JointModel& ji = model.joints[i];
    for (int k = 0; k < ji.nv; ++k) {
      const int ci = ji.idx_v + k;
      Force F = data.Ycrb[i] * detail::subspace_column(ji, k);
      detail::subspace_transpose(ji, F, col);
      for (int r = 0; r < ji.nv; ++r) M(ji.idx_v + r, ci) = col[r];
      M(ci, ci) += model.armature[ci];
      for (int node = i; model.joints[node].parent != 0;) {
        F = data.liMi[node].act(F);
        node = model.joints[node].parent;
        const JointModel& jn = model.joints[node];
        detail::subspace_transpose(jn, F, col);
        for (int r = 0; r < jn.nv; ++r) M(ci, jn.idx_v + r) = M(jn.idx_v + r, ci) = col[r];
      }
    }
    if (ji.parent != 0) data.Ycrb[ji.parent] += data.Ycrb[i].transformed(data.liMi[i]);
  }
  return M;
}

}  // namespace sinew
