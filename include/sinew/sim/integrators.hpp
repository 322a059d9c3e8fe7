// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The contact-free integrators, shared by every contact-free stepper (the Simulator's RK4 scenes,
// ArmSimulator). Given the forward dynamics qdd = a(q, v) at fixed inputs over the step h:
//   semi-implicit Euler:  v+ = v + h a(q, v),   q+ = q (+) h v+          (symplectic)
//   RK4:  stages s = 1..4 with c = (0, 1/2, 1/2, 1), w = (1, 2, 2, 1):
//           q_s = q (+) c_s h kq_{s-1},  v_s = v + c_s h kv_{s-1},  kq_s = v_s,  kv_s = a(q_s, v_s)
//         q+ = q (+) h/6 sum w_s kq_s,   v+ = v + h/6 sum w_s kv_s
// (Hairer, Lubich and Wanner 2006, "Geometric Numerical Integration", I.1 and II.1; the stage
// configurations use integrate(), first order in the Lie-group correction for free-flyers and
// spherical joints, as MuJoCo's RK4.) `accel(q, v, qdd)` writes a(q, v); it must not allocate.
// Nothing here allocates after construction.
#include "sinew/model/configuration.hpp"
#include "sinew/sim/scene.hpp"

namespace sinew::sim {

class ContactFreeIntegrator {
 public:
  explicit ContactFreeIntegrator(const Model& model);

  /// One step of `kind` (Euler or RK4) from (q, v): writes (q_next, v_next) and the acceleration
  /// of the first stage into a0. q_next and v_next must not alias q and v.
  template <class Accel>
  void step(Integrator kind, const Model& model, ConstVectorRef q, ConstVectorRef v, double h, Accel&& accel,
            VectorX& q_next, VectorX& v_next, VectorX& a0) noexcept {
    if (kind == Integrator::RK4) return rk4(model, q, v, h, accel, q_next, v_next, a0);
    accel(q, v, a0);
    v_next = v + h * a0;
    dq_ = h * v_next;
    integrate(model, q, dq_, q_next);
  }

 private:
  template <class Accel>
  void rk4(const Model& model, ConstVectorRef q, ConstVectorRef v, double h, Accel& accel, VectorX& q_next,
           VectorX& v_next, VectorX& a0) noexcept {
    static constexpr double c[4] = {0.0, 0.5, 0.5, 1.0}, w[4] = {1.0, 2.0, 2.0, 1.0};
    sum_q_.setZero(), sum_v_.setZero(), kq_.setZero(), kv_.setZero();
    for (int s = 0; s < 4; ++s) {
      dq_ = (c[s] * h) * kq_;
      integrate(model, q, dq_, qs_);
      vs_ = v + (c[s] * h) * kv_;
      accel(qs_, vs_, kv_);
      if (s == 0) a0 = kv_;
      kq_ = vs_;
      sum_q_ += w[s] * kq_;
      sum_v_ += w[s] * kv_;
    }
    dq_ = (h / 6.0) * sum_q_;
    integrate(model, q, dq_, q_next);
    v_next = v + (h / 6.0) * sum_v_;
  }

  VectorX qs_, vs_, kq_, kv_, sum_q_, sum_v_, dq_;
};

}  // namespace sinew::sim
