// SPDX-License-Identifier: BSD-3-Clause
// Null-space redundancy resolution and secondary-objective gradients; equations in
// include/sinew/ik/redundancy.hpp.
#include "sinew/ik/redundancy.hpp"

#include <Eigen/Cholesky>
#include <cmath>

#include "sinew/kinematics/analysis.hpp"
#include "sinew/kinematics/jacobian.hpp"

namespace sinew {

RedundancyWorkspace::RedundancyWorkspace(const Model& model)
    : y(VectorX::Zero(6)),
      Jt_y(VectorX::Zero(model.nv)),
      qd_task(VectorX::Zero(model.nv)),
      q_tmp(VectorX::Zero(model.nq)),
      v_tmp(VectorX::Zero(model.nv)),
      Jf(MatrixX::Zero(6, model.nv)) {}

bool redundancy_step(const Eigen::Ref<const MatrixX>& J, const Eigen::Ref<const VectorX>& xd, ConstVectorRef qd0,
                     double lambda, VectorRef qd) noexcept {
  const Eigen::Index m = J.rows();
  if (m < 1 || m > 6 || xd.size() != m) return false;
  // A = J J^T + lambda^2 I, at most 6 x 6 (fixed capacity: no allocation)
  using SmallMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>;
  using SmallVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1>;
  SmallMatrix A(m, m);
  A.noalias() = J.lazyProduct(J.transpose());  // coefficient-based: a GEMM would allocate its blocking space
  A.diagonal().array() += lambda * lambda;
  const Eigen::LLT<SmallMatrix> llt(A);
  if (llt.info() != Eigen::Success) return false;
  // task part J# xd, then the projection of qd0: qd = qd0 + J^T A^-1 (xd - J qd0)
  SmallVector r(m);
  r.noalias() = J * qd0;  // (a negated product would go through a heap temporary)
  r = xd - r;
  const SmallVector y = llt.solve(r);
  qd = qd0;
  qd.noalias() += J.transpose() * y;
  return true;
}

void joint_limit_gradient(const Model& model, ConstVectorRef q, VectorRef grad) noexcept {
  grad.setZero();
  int n = 0;
  for (int i = 1; i < model.njoints(); ++i) n += model.joints[i].nv;
  for (int i = 1; i < model.njoints(); ++i) {
    const JointModel& j = model.joints[i];
    if (j.nq != 1) continue;
    const double lo = model.lower_position_limit[j.idx_q], hi = model.upper_position_limit[j.idx_q];
    if (!std::isfinite(lo) || !std::isfinite(hi) || hi <= lo) continue;
    const double range = hi - lo;
    grad[j.idx_v] = (q[j.idx_q] - 0.5 * (lo + hi)) / (range * range * n);
  }
}

void posture_gradient(const Model& model, ConstVectorRef q, ConstVectorRef q_ref, ConstVectorRef weights, VectorRef grad) noexcept {
  grad.setZero();
  for (int i = 1; i < model.njoints(); ++i) {
    const JointModel& j = model.joints[i];
    if (j.nq != 1) continue;
    grad[j.idx_v] = weights[j.idx_v] * (q[j.idx_q] - q_ref[j.idx_q]);
  }
}

void manipulability_gradient(const Model& model, Data& data, ConstVectorRef q, int frame, RedundancyWorkspace& ws,
                             VectorRef grad) noexcept {
  const double eps = 1e-6;
  for (int k = 0; k < model.nv; ++k) {
    double w[2];
    for (int s = 0; s < 2; ++s) {
      ws.v_tmp.setZero();
      ws.v_tmp[k] = s == 0 ? eps : -eps;
      integrate(model, q, ws.v_tmp, ws.q_tmp);
      compute_frame_jacobian(model, data, ws.q_tmp, frame, ReferenceFrame::LocalWorldAligned, ws.Jf);
      w[s] = manipulability(ws.Jf);
    }
    grad[k] = (w[0] - w[1]) / (2 * eps);
  }
}

}  // namespace sinew
