// SPDX-License-Identifier: BSD-3-Clause
// Armature, friction and flexible-joint models; equations in include/sinew/dynamics/actuators.hpp.
#include "sinew/dynamics/actuators.hpp"

#include <cmath>

#include "sinew/error.hpp"

namespace sinew {

void set_armature(Model& model, int dof, double gear_ratio, double rotor_inertia) {
  if (dof < 0 || dof >= model.nv) throw ArgumentError("set_armature: dof " + std::to_string(dof) + " out of range [0, " + std::to_string(model.nv) + ")");
  if (!(std::isfinite(gear_ratio) && std::isfinite(rotor_inertia) && rotor_inertia >= 0.0))
    throw ArgumentError("set_armature: gear ratio and rotor inertia must be finite, rotor inertia >= 0");
  for (const JointModel& j : model.joints)
    if (dof >= j.idx_v && dof < j.idx_v + j.nv && j.nv != 1)
      throw ArgumentError("set_armature: dof " + std::to_string(dof) + " belongs to " + joint_type_name(j.type) + " joint '" + j.name +
                          "'; armature models a motor on a 1-dof joint (on a multi-dof joint it would not conserve energy)");
  model.armature[dof] = gear_ratio * gear_ratio * rotor_inertia;
}

void joint_friction_torque(const Model& model, ConstVectorRef v, VectorRef tau_out, double smooth_velocity) noexcept {
  for (int k = 0; k < model.nv; ++k) {
    const double s = smooth_velocity > 0.0 ? std::tanh(v[k] / smooth_velocity) : (v[k] > 0.0 ? 1.0 : (v[k] < 0.0 ? -1.0 : 0.0));
    tau_out[k] = -model.damping[k] * v[k] - model.friction[k] * s;
  }
}

}  // namespace sinew
