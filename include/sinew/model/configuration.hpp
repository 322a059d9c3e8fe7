// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Configuration-space operations over a whole model: the only way to add a velocity to a
// configuration. Per joint, on its Lie group:
//   integrate(q, v)    = q (+) v      revolute/prismatic: q + v; spherical: Q exp(w);
//                                     free flyer: M exp6(v); planar: M exp_SE2(v)
//   difference(q0, q1) = q1 (-) q0    so that integrate(q0, difference(q0, q1)) == q1
//   interpolate(q0, q1, u) = integrate(q0, u * difference(q0, q1))
// Reference: Sola et al. 2018 (arXiv:1812.01537), section 3.3. All are allocation-free.
#include <cstdint>

#include "sinew/model/model.hpp"

namespace sinew {

using ConstVectorRef = const Eigen::Ref<const VectorX>&;
using VectorRef = Eigen::Ref<VectorX>;

void integrate(const Model& model, ConstVectorRef q, ConstVectorRef v, VectorRef q_out) noexcept;
void difference(const Model& model, ConstVectorRef q0, ConstVectorRef q1, VectorRef v_out) noexcept;
void interpolate(const Model& model, ConstVectorRef q0, ConstVectorRef q1, double u, VectorRef q_out) noexcept;
/// Zero for scalar joints, identity for quaternions.
void neutral(const Model& model, VectorRef q_out) noexcept;
/// Normalizes the quaternions in q.
void normalize(const Model& model, VectorRef q) noexcept;
/// True when every quaternion in q has unit norm to tol.
bool is_normalized(const Model& model, ConstVectorRef q, double tol = 1e-10) noexcept;
/// Uniform within position limits; continuous joints in [-pi, pi]; quaternions uniform on S^3;
/// free-flyer and planar translations within their limits ([-1, 1] when the model has none).
void random_configuration(const Model& model, std::uint64_t& seed, VectorRef q_out) noexcept;
/// Sets each mimic joint from its leader: q[j] = multiplier * q[leader] + offset.
void apply_mimic(const Model& model, VectorRef q) noexcept;

// Allocating conveniences for scripts and tests (not for a control loop).
VectorX integrate(const Model& model, ConstVectorRef q, ConstVectorRef v);
VectorX difference(const Model& model, ConstVectorRef q0, ConstVectorRef q1);
VectorX interpolate(const Model& model, ConstVectorRef q0, ConstVectorRef q1, double u);
VectorX neutral(const Model& model);
VectorX random_configuration(const Model& model, std::uint64_t seed);

/// splitmix64: the small, seedable generator behind random_configuration (Steele et al. 2014).
std::uint64_t splitmix64(std::uint64_t& state) noexcept;
/// Uniform double in [0, 1) from splitmix64.
double uniform01(std::uint64_t& state) noexcept;

}  // namespace sinew
