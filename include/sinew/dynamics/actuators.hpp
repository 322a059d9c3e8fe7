// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Joint and actuator models of the Model that the rigid-body algorithms do not include.
//
// Armature: the rotor inertia reflected through the gear, N^2 J_m, is model.armature; rnea, crba
// and aba already add it to the diagonal of M (rnea.hpp). set_armature() sets it from N and J_m.
//
// Friction (URDF <dynamics damping friction>): the torque the joint applies to itself,
//   tau_f = -b v - tau_c sign(v)                 (viscous + Coulomb)
//   tau_f = -b v - tau_c tanh(v / v_s)           (smooth, for simulation: v_s > 0)
// The sign form is the physical one for controllers (feed-forward compensation); the simulator
// uses the smooth one (or treats Coulomb friction as a constraint). With v_s -> 0 they agree.
//
// Series-elastic / flexible joint (Spong 1987, "Modeling and control of elastic joint robots"):
// the motor (position theta, reflected inertia B = N^2 J_m) drives the link through a spring
// K and damper D:   M(q) qdd + h(q, qd) = tau_s,   B thetadd + tau_s = tau_m,
//   tau_s = K (theta - q) + D (thetad - qd).
#include "sinew/model/configuration.hpp"

namespace sinew {

/// model.armature[dof] = N^2 J_m, for the dof of a 1-dof joint (a diagonal armature on the
/// body-frame velocities of a spherical or free-flyer joint is not a physical inertia: it would
/// break energy conservation, so it is refused). This is the only mutation of a Model outside its builders; do it before
/// creating Data or any algorithm call, as for any Model edit).
void set_armature(Model& model, int dof, double gear_ratio, double rotor_inertia);

/// tau_f for the velocities v (nv), from model.damping and model.friction. smooth_velocity > 0
/// selects the tanh form. Returns through tau_out (nv).
void joint_friction_torque(const Model& model, ConstVectorRef v, VectorRef tau_out, double smooth_velocity = 0.0) noexcept;

/// One elastic joint: stiffness K, damping D, reflected motor inertia B = N^2 J_m.
struct FlexibleJoint {
  double stiffness = 0.0, damping = 0.0, motor_inertia = 0.0;
  /// tau_s = K (theta - q) + D (thetad - qd): the torque the spring applies to the link.
  double spring_torque(double theta, double thetad, double q, double qd) const noexcept {
    return stiffness * (theta - q) + damping * (thetad - qd);
  }
  /// thetadd = (tau_m - tau_s) / B.
  double motor_acceleration(double tau_m, double tau_s) const noexcept { return (tau_m - tau_s) / motor_inertia; }
};

}  // namespace sinew
