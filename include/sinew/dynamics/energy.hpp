// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Kinetic and potential energy of the moving bodies:
//   T = 1/2 sum_i v_i . I_i v_i = 1/2 v^T M_rigid v  (without armature, which adds 1/2 sum armature v^2)
//   U = - sum_i m_i g . c_i    (c_i the body's centre of mass in the world)
// The bodies merged into the world (a fixed base) do not move and are left out of U (a constant).
#include "sinew/model/configuration.hpp"
#include "sinew/model/data.hpp"

namespace sinew {

/// Kinetic energy including the rotor energy 1/2 armature v^2; stored in data.kinetic_energy.
double kinetic_energy(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v) noexcept;
/// Potential energy in the model's gravity field; stored in data.potential_energy.
double potential_energy(const Model& model, Data& data, ConstVectorRef q) noexcept;

}  // namespace sinew
