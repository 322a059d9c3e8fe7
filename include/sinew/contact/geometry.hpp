// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Collision geometry of a scene (contact layer). Shapes follow MuJoCo's conventions, so an MJCF
// scene converts one to one: sizes are half-extents, capsules and cylinders lie along their
// local z axis, a plane is the local z = 0 plane with its normal +z (infinite).
#include <cstdint>
#include <string>
#include <vector>

#include "sinew/contact/types.hpp"
#include "sinew/spatial/se3.hpp"

namespace sinew::contact {

enum class Shape : std::uint8_t { Plane, Sphere, Box, Capsule, Cylinder, Convex };
const char* shape_name(Shape s);

/// A convex polytope given by its vertices (local frame of its geom). The collision layer works on
/// the vertices directly: support points for GJK / EPA (interior vertices are harmless), and the
/// face touching another shape is found as the vertices within 0.02 rad of the support plane.
struct ConvexMesh {
  std::string name;
  std::vector<Vector3> vertices;
};

struct Geom {
  std::string name;
  Shape shape = Shape::Sphere;
  int body = 0;            ///< sinew joint index the geom moves with (0: static, the world)
  SE3 placement;           ///< pose in that joint's frame
  Vector3 size = Vector3::Zero();  ///< sphere (r); box (hx, hy, hz); capsule/cylinder (r, half-length)
  int mesh = -1;           ///< Convex: index into the world's meshes
  Material material;
  std::uint32_t contype = 1, conaffinity = 1;  ///< a pair collides if (ta & cb) || (tb & ca)
  double margin = 0.0;     ///< contacts are reported while the gap is below this
  /// MuJoCo's gap: of the margin, the outer `gap` only reports the contact; the solvers' contact
  /// surface is at margin - gap (ContactPoint::margin). gap = margin: detection only.
  double gap = 0.0;
  double solmix = 1.0;     ///< weight of this geom's softness in a pair's average (MuJoCo's solmix)
  /// MuJoCo's geom priority: in a pair of different priorities the higher one's material
  /// (friction, restitution, softness) is used as it is, instead of the mix.
  int priority = 0;
};

}  // namespace sinew::contact
