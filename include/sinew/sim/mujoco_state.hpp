// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// State conversion between MuJoCo's qpos / qvel and sinew's q / v, for a Model converted from an
// MJCF file (sim/mjcf.hpp: same joint order, same nq and nv, so only the layout differs):
//   free joint:  qpos [p, w, x, y, z]   <->  q [p, x, y, z, w]
//                qvel [v_world, w_body] <->  v [R^T v_world, w_body]   (R the body rotation)
//   ball joint:  qpos [w, x, y, z]      <->  q [x, y, z, w]; qvel = v (body-frame angular velocity)
//   hinge, slide: identical.
// Plain arrays on MuJoCo's side, so this header needs no MuJoCo include. No allocation.
#include "sinew/model/configuration.hpp"

namespace sinew::sim {

void q_from_mujoco(const Model& model, const double* qpos, VectorRef q) noexcept;
void q_to_mujoco(const Model& model, ConstVectorRef q, double* qpos) noexcept;
/// q is the sinew configuration the velocity belongs to (for the free joints' rotation).
void v_from_mujoco(const Model& model, ConstVectorRef q, const double* qvel, VectorRef v) noexcept;
void v_to_mujoco(const Model& model, ConstVectorRef q, ConstVectorRef v, double* qvel) noexcept;

}  // namespace sinew::sim
