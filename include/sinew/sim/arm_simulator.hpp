// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A contact-free simulation of a robot to test controllers on (Simulator is the one with
// contacts): forward dynamics by the articulated-body algorithm (Featherstone 2008, table 7.1),
// integrated at a fixed step h by the contact-free integrators (integrators.hpp), with an
// optional external wrench at one frame:
//   qdd = ABA(q, v, tau + J_f^T F_ext - damping v)      (J_f: LOCAL_WORLD_ALIGNED, F = [force; torque])
// Euler is semi-implicit (symplectic: bounded energy error); RK4 holds tau and F_ext over the step.
// The joint damping of the Model acts as a viscous torque; armature is in ABA. step() is noexcept
// and does not allocate.
#include "sinew/model/data.hpp"
#include "sinew/sim/integrators.hpp"

namespace sinew::sim {

class ArmSimulator {
 public:
  /// Throws ArgumentError when dt is not positive and finite, or for the Implicit integrator
  /// (the Simulator's; here Euler or RK4).
  ArmSimulator(const Model& model, double dt, Integrator integrator = Integrator::Euler);
  /// State (q, v); t restarts at 0 and the external wrench is cleared.
  void reset(ConstVectorRef q, ConstVectorRef v);
  /// Wrench [force; torque] (world axes) applied at the origin of `frame` from now on.
  void set_external_wrench(int frame, const Vector6& wrench);
  void clear_external_wrench() noexcept { ext_frame_ = -1; }
  /// Advances by one step under the joint torques tau (nv). Returns false (state untouched) when
  /// the result is not finite.
  bool step(ConstVectorRef tau) noexcept;

  const VectorX& q() const { return q_; }
  const VectorX& v() const { return v_; }
  const VectorX& qdd() const { return a_; }  ///< acceleration of the last step (its first stage)
  double t() const { return t_; }
  double dt() const { return dt_; }

 private:
  void acceleration(ConstVectorRef q, ConstVectorRef v, ConstVectorRef tau, VectorRef qdd) noexcept;
  const Model& model_;
  double dt_, t_ = 0.0;
  Integrator integrator_;
  Data data_;
  ContactFreeIntegrator stepper_;
  VectorX q_, v_, a_, tau_, qn_, vn_;
  MatrixX J_;
  int ext_frame_ = -1;
  Vector6 wrench_ = Vector6::Zero();
};

}  // namespace sinew::sim
