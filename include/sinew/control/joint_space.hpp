// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Model-based joint-space control of an arm (Siciliano et al. 2009, sections 8.5 and 9.2):
//   gravity compensation   tau = G(q)
//   computed torque        tau = M(q) (qdd_d + Kd (qd_d - qd) + Kp (q_d - q)) + h(q, qd)
//                          -> the error obeys e'' + Kd e' + Kp e = 0 (exact model)
//   joint impedance        tau = M(q) qdd_d + h(q, qd) + K (q_d - q) + D (qd_d - qd)
//                          -> at rest under an external joint torque tau_ext: q - q_d = K^-1 tau_ext
// Gains are per joint (diagonal). critical_damping(M, K) gives D = 2 sqrt(M_ii K_i) per joint (the
// diagonal approximation of D = 2 sqrt(M K), which a diagonal gain vector can hold; the exact matrix
// form is control::critical_damping(M, K) in critical_damping.hpp). Each controller owns its Data: tick() is noexcept and
// does not allocate. Errors on the configuration use difference(q, q_d), so continuous joints wrap.
// tau is clamped to the Model's effort limits (saturated() counts the clipped joints) unless
// set_torque_limits(false).
#include "sinew/model/configuration.hpp"
#include "sinew/model/data.hpp"

namespace sinew::control {

class JointSpaceController {
 public:
  enum class Law : std::uint8_t { GravityCompensation, ComputedTorque, Impedance };
  /// kp, kd: nv entries (stiffness K and damping D for Impedance). Throws ArgumentError on sizes
  /// or negative gains.
  JointSpaceController(const Model& model, Law law, const VectorX& kp, const VectorX& kd);
  /// tau (nv) for the state (q, qd) and the reference (q_d, qd_d, qdd_d).
  void tick(ConstVectorRef q, ConstVectorRef qd, ConstVectorRef q_d, ConstVectorRef qd_d, ConstVectorRef qdd_d,
            VectorRef tau) noexcept;
  /// D_i = 2 sqrt(M_ii(q) K_i): critical damping of each joint at q.
  static VectorX critical_damping(const Model& model, ConstVectorRef q, const VectorX& K);
  void set_torque_limits(bool on) noexcept { limit_torque_ = on; }
  int saturated() const noexcept { return saturated_; }  ///< joints clipped by the last tick
  void reset() noexcept { saturated_ = 0; }

 private:
  void law_tick(ConstVectorRef q, ConstVectorRef qd, ConstVectorRef q_d, ConstVectorRef qd_d, ConstVectorRef qdd_d,
                VectorRef tau) noexcept;
  const Model& model_;
  Law law_;
  bool limit_torque_ = true;
  int saturated_ = 0;
  VectorX kp_, kd_, e_, ed_, a_;
  Data data_;
};

}  // namespace sinew::control
