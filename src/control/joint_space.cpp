// SPDX-License-Identifier: BSD-3-Clause
// Joint-space model-based control; equations in include/sinew/control/joint_space.hpp.
#include "sinew/control/joint_space.hpp"

#include <cmath>

#include "sinew/dynamics/crba.hpp"
#include "sinew/dynamics/rnea.hpp"
#include "sinew/error.hpp"
#include "task_frame.hpp"

namespace sinew::control {

JointSpaceController::JointSpaceController(const Model& model, Law law, const VectorX& kp, const VectorX& kd)
    : model_(model), law_(law), kp_(kp), kd_(kd), e_(VectorX::Zero(model.nv)), ed_(VectorX::Zero(model.nv)),
      a_(VectorX::Zero(model.nv)), data_(model) {
  model.check_v(kp.size(), "kp");
  model.check_v(kd.size(), "kd");
  if ((kp.array() < 0).any() || (kd.array() < 0).any() || !kp.allFinite() || !kd.allFinite())
    throw ArgumentError("joint-space controller: gains must be finite and >= 0");
}

void JointSpaceController::tick(ConstVectorRef q, ConstVectorRef qd, ConstVectorRef q_d, ConstVectorRef qd_d,
                                ConstVectorRef qdd_d, VectorRef tau) noexcept {
  law_tick(q, qd, q_d, qd_d, qdd_d, tau);
  saturated_ = limit_torque_ ? detail::clamp_to_effort_limits(model_, tau) : 0;
}

void JointSpaceController::law_tick(ConstVectorRef q, ConstVectorRef qd, ConstVectorRef q_d, ConstVectorRef qd_d,
                                    ConstVectorRef qdd_d, VectorRef tau) noexcept {
  if (law_ == Law::GravityCompensation) {
    tau = generalized_gravity(model_, data_, q);
    return;
  }
  difference(model_, q, q_d, e_);  // q_d (-) q
  ed_ = qd_d - qd;
  if (law_ == Law::ComputedTorque) {
    // a = qdd_d + Kd e' + Kp e;  tau = M a + h = RNEA(q, qd, a)
    a_ = qdd_d + kd_.cwiseProduct(ed_) + kp_.cwiseProduct(e_);
    tau = rnea(model_, data_, q, qd, a_);
    return;
  }
  // impedance: M qdd_d + h + K e + D e'
  tau = rnea(model_, data_, q, qd, qdd_d);
  tau += kp_.cwiseProduct(e_) + kd_.cwiseProduct(ed_);
}

VectorX JointSpaceController::critical_damping(const Model& model, ConstVectorRef q, const VectorX& K) {
  model.check_v(K.size(), "K");
  Data d(model);
  const MatrixX& M = crba(model, d, q);
  VectorX D(model.nv);
  for (int i = 0; i < model.nv; ++i) D[i] = 2.0 * std::sqrt(M(i, i) * K[i]);
  return D;
}

}  // namespace sinew::control
