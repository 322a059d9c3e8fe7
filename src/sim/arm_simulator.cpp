// SPDX-License-Identifier: BSD-3-Clause
// Contact-free simulation with an external wrench; equations in include/sinew/sim/arm_simulator.hpp.
#include "sinew/sim/arm_simulator.hpp"

#include <cmath>

#include "sinew/dynamics/aba.hpp"
#include "sinew/error.hpp"
#include "sinew/kinematics/forward.hpp"
#include "sinew/kinematics/jacobian.hpp"

namespace sinew::sim {

ArmSimulator::ArmSimulator(const Model& model, double dt, Integrator integrator)
    : model_(model), dt_(dt), integrator_(integrator), data_(model), stepper_(model) {
  if (!(dt > 0) || !std::isfinite(dt)) throw ArgumentError("arm simulator: the time step must be positive and finite");
  if (integrator != Integrator::Euler && integrator != Integrator::RK4)
    throw ArgumentError("arm simulator: the integrator must be euler or rk4");
  for (VectorX* x : {&q_, &qn_}) *x = VectorX::Zero(model.nq);
  for (VectorX* x : {&v_, &a_, &tau_, &vn_}) *x = VectorX::Zero(model.nv);
  neutral(model, q_);
  J_ = MatrixX::Zero(6, model.nv);
}

void ArmSimulator::reset(ConstVectorRef q, ConstVectorRef v) {
  model_.check_q(q.size());
  model_.check_v(v.size());
  q_ = q;
  v_ = v;
  a_.setZero();
  t_ = 0.0;
  ext_frame_ = -1;
}

void ArmSimulator::set_external_wrench(int frame, const Vector6& wrench) {
  if (frame < 0 || frame >= model_.nframes()) throw ArgumentError("arm simulator: frame index out of range");
  if (!wrench.allFinite()) throw ArgumentError("arm simulator: the external wrench must be finite");
  ext_frame_ = frame;
  wrench_ = wrench;
}

void ArmSimulator::acceleration(ConstVectorRef q, ConstVectorRef v, ConstVectorRef tau, VectorRef qdd) noexcept {
  tau_ = tau - model_.damping.cwiseProduct(v);
  if (ext_frame_ >= 0) {
    compute_joint_jacobians(model_, data_, q);
    update_frame_placement(model_, data_, ext_frame_);
    frame_jacobian(model_, data_, ext_frame_, ReferenceFrame::LocalWorldAligned, J_);
    tau_.noalias() += J_.transpose() * wrench_;
  }
  qdd = aba(model_, data_, q, v, tau_);
}

bool ArmSimulator::step(ConstVectorRef tau) noexcept {
  const double h = dt_;
  const auto accel = [&](ConstVectorRef q, ConstVectorRef v, VectorX& qdd) { acceleration(q, v, tau, qdd); };
  stepper_.step(integrator_, model_, q_, v_, h, accel, qn_, vn_, a_);
  if (!qn_.allFinite() || !vn_.allFinite()) return false;
  q_.swap(qn_);
  v_.swap(vn_);
  t_ += h;
  return true;
}

}  // namespace sinew::sim
