// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Narrow phase of the collision layer (internal): one geom placed in the world, the contact
// manifold of one pair, and the pair routines. Every routine writes its normal from its first
// geom to its second, depth > 0 for penetration, and positions midway between the surfaces.
#include <vector>

#include "sinew/contact/geometry.hpp"

namespace sinew::contact::detail {

/// Points a pair routine may produce before the manifold is reduced to kMaxPairContacts.
inline constexpr int kMaxManifold = 16;

struct Manifold {
  int n = 0;
  Vector3 normal = Vector3::UnitZ();  // from the first geom to the second, world
  Vector3 pos[kMaxManifold];
  double depth[kMaxManifold] = {};
  void add(const Vector3& p, double d) {
    if (n < kMaxManifold) pos[n] = p, depth[n] = d, ++n;
  }
};

/// A geom in the world: its shape, size and pose (rotation columns are its local axes).
struct Posed {
  Shape shape = Shape::Sphere;
  Vector3 size = Vector3::Zero();
  Matrix3 R = Matrix3::Identity();
  Vector3 p = Vector3::Zero();
  const std::vector<Vector3>* vertices = nullptr;  // Convex: local vertices
  Vector3 axis() const { return R.col(2); }
};

/// Dispatches on the two shapes. m.normal points from a to b. Pairs are reported while the gap
/// is below margin.
void collide(const Posed& a, const Posed& b, double margin, Manifold& m) noexcept;

// ---- analytic pairs (primitives.cpp) ----
void plane_sphere(const Posed& plane, const Posed& s, double margin, Manifold& m) noexcept;
void plane_box(const Posed& plane, const Posed& b, double margin, Manifold& m) noexcept;
void plane_capsule(const Posed& plane, const Posed& c, double margin, Manifold& m) noexcept;
void plane_cylinder(const Posed& plane, const Posed& c, double margin, Manifold& m) noexcept;
void plane_convex(const Posed& plane, const Posed& c, double margin, Manifold& m) noexcept;
void sphere_sphere(const Posed& a, const Posed& b, double margin, Manifold& m) noexcept;
void sphere_capsule(const Posed& s, const Posed& c, double margin, Manifold& m) noexcept;
void sphere_box(const Posed& s, const Posed& b, double margin, Manifold& m) noexcept;
void capsule_capsule(const Posed& a, const Posed& b, double margin, Manifold& m) noexcept;
// ---- box-box by separating axes (box_box.cpp) ----
void box_box(const Posed& a, const Posed& b, double margin, Manifold& m) noexcept;
// ---- everything else by GJK / EPA on the support functions (convex_pairs.cpp) ----
void gjk_epa_pair(const Posed& a, const Posed& b, double margin, Manifold& m) noexcept;

// ---- shared helpers ----
/// Closest points of segments [p0, p1] and [q0, q1]: s, t in [0, 1] (Ericson 2005, 5.1.9).
void closest_segment_segment(const Vector3& p0, const Vector3& p1, const Vector3& q0, const Vector3& q1,
                             double& s, double& t) noexcept;
/// Clips the incident polygon (world points) against the side planes of the reference polygon
/// (convex, ordered, in the plane through ref[0] with unit normal n pointing towards the
/// incident body; Sutherland and Hodgman 1974), and adds to m every clipped point whose depth
/// (ref plane height minus its height along n, plus r_inc, the incident shape's radius) exceeds
/// -margin, at the midpoint between the two surfaces. flip: the reference belongs to the pair's
/// second geom (then m.normal = -n). Returns the number of points added.
int clip_incident(const Vector3* ref, int nref, const Vector3& n, const Vector3* inc, int ninc, double r_inc,
                  double margin, Manifold& m) noexcept;
/// Keeps at most kMaxPairContacts points: the deepest, then the farthest from it, then the two
/// that add the largest triangle areas on either side (the usual area-maximising reduction).
void reduce_manifold(Manifold& m) noexcept;

}  // namespace sinew::contact::detail
