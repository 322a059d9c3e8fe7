// Contact-free arm simulation; equations in include/sinew/control/arm_sim.hpp.
#include "sinew/control/arm_sim.hpp"

#include <cmath>

#include "sinew/dynamics/aba.hpp"
#include "sinew/error.hpp"
#include "sinew/kinematics/forward.hpp"
#include "sinew/kinematics/jacobian.hpp"

namespace sinew::control {

ArmSimulator::ArmSimulator(const Model& model, double dt, Integrator integrator)
    : model_(model), dt_(dt), integrator_(integrator), data_(model) {
  if (!(dt > 0) || !std::isfinite(dt)) throw ArgumentError("arm simulator: the time step must be positive and finite");
  for (VectorX* x : {&q_, &qn_, &qs_}) *x = VectorX::Zero(model.nq);
  for (VectorX* x : {&v_, &a_, &tau_, &vn_, &k1q_, &k2q_, &k3q_, &k4q_, &k1v_, &k2v_, &k3v_, &k4v_, &vs_})
    *x = VectorX::Zero(model.nv);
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
  if (integrator_ == Integrator::SemiImplicitEuler) {
    acceleration(q_, v_, tau, a_);
    vn_ = v_ + h * a_;
    k1q_ = h * vn_;
    integrate(model_, q_, k1q_, qn_);
  } else {
    // stage k: (dq, dv) = (v_s, qdd(q_s, v_s)); q_s = q (+) c h dq_prev, v_s = v + c h dv_prev
    k1q_ = v_;
    acceleration(q_, v_, tau, k1v_);
    a_ = k1v_;
    vs_ = 0.5 * h * k1q_;
    integrate(model_, q_, vs_, qs_);
    k2q_ = v_ + 0.5 * h * k1v_;
    acceleration(qs_, k2q_, tau, k2v_);
    vs_ = 0.5 * h * k2q_;
    integrate(model_, q_, vs_, qs_);
    k3q_ = v_ + 0.5 * h * k2v_;
    acceleration(qs_, k3q_, tau, k3v_);
    vs_ = h * k3q_;
    integrate(model_, q_, vs_, qs_);
    k4q_ = v_ + h * k3v_;
    acceleration(qs_, k4q_, tau, k4v_);
    vs_ = (h / 6.0) * (k1q_ + 2.0 * k2q_ + 2.0 * k3q_ + k4q_);
    integrate(model_, q_, vs_, qn_);
    vn_ = v_ + (h / 6.0) * (k1v_ + 2.0 * k2v_ + 2.0 * k3v_ + k4v_);
  }
  if (!qn_.allFinite() || !vn_.allFinite()) return false;
  q_.swap(qn_);
  v_.swap(vn_);
  t_ += h;
  return true;
}

}  // namespace sinew::control
