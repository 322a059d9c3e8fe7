// SPDX-License-Identifier: BSD-3-Clause
// Kinetic and potential energy; equations in include/sinew/dynamics/energy.hpp.
#include "sinew/dynamics/energy.hpp"

#include "sinew/kinematics/forward.hpp"

namespace sinew {

double kinetic_energy(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v) noexcept {
  forward_kinematics(model, data, q, v);
  double T = 0.0;
  for (int i = 1; i < model.njoints(); ++i) T += (model.origin_inertias[i] * data.v[i]).dot(data.v[i]);
  for (int k = 0; k < model.nv; ++k) T += model.armature[k] * v[k] * v[k];
  return data.kinetic_energy = 0.5 * T;
}

double potential_energy(const Model& model, Data& data, ConstVectorRef q) noexcept {
  forward_kinematics(model, data, q);
  double U = 0.0;
  for (int i = 1; i < model.njoints(); ++i) {
    const OriginInertia& I = model.origin_inertias[i];
    const Vector3 mc = data.oMi[i].rotation * I.h + I.mass * data.oMi[i].translation;
    U -= model.gravity.linear.dot(mc);
  }
  return data.potential_energy = U;
}

}  // namespace sinew
