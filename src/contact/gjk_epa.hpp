// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// GJK distance and EPA penetration depth between two convex "core" shapes given by support
// functions (internal to the collision layer; see gjk_epa.cpp).
#include "narrow.hpp"

namespace sinew::contact::detail {

/// Support point of the core of g in direction d (world): the sphere's centre, the capsule's
/// segment, the box, the cylinder, the convex mesh. Spheres and capsules are their core
/// inflated by radius(g).
Vector3 core_support(const Posed& g, const Vector3& d) noexcept;
double core_radius(const Posed& g) noexcept;

struct Penetration {
  bool valid = false;       // false: the algorithm failed (degenerate input); nothing reported
  bool overlap = false;     // the cores overlap (EPA ran)
  double distance = 0.0;    // cores' distance (> 0) or minus their penetration depth
  Vector3 normal = Vector3::UnitZ();  // from a to b
  Vector3 pa = Vector3::Zero(), pb = Vector3::Zero();  // witness points on each core
};

/// GJK (Gilbert, Johnson, Keerthi 1988) for the distance of the cores; when they overlap, EPA
/// (van den Bergen 2001) on the Minkowski difference for the depth and direction.
Penetration gjk_epa(const Posed& a, const Posed& b) noexcept;

}  // namespace sinew::contact::detail
