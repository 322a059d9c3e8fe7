// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Helpers of the collision tests: two geoms on two free bodies placed directly in the world.
#include <vector>

#include "sinew/contact/collision.hpp"

namespace sinew::contact::test {

inline Geom make_geom(Shape s, const Vector3& size, int mesh = -1) {
  Geom g;
  g.shape = s, g.size = size, g.mesh = mesh;
  return g;
}
inline Geom plane() { return make_geom(Shape::Plane, Vector3::Zero()); }
inline Geom sphere(double r) { return make_geom(Shape::Sphere, Vector3(r, 0, 0)); }
inline Geom box(double x, double y, double z) { return make_geom(Shape::Box, Vector3(x, y, z)); }
inline Geom capsule(double r, double h) { return make_geom(Shape::Capsule, Vector3(r, h, 0)); }
inline Geom cylinder(double r, double h) { return make_geom(Shape::Cylinder, Vector3(r, h, 0)); }

inline SE3 pose(const Vector3& p, const Matrix3& R = Matrix3::Identity()) { return SE3(R, p); }
inline Matrix3 rot(double angle, const Vector3& axis) { return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix(); }

/// Contacts of geom a at pose Xa (body 1) against geom b at Xb (body 2).
inline std::vector<ContactPoint> contacts(Geom a, const SE3& Xa, Geom b, const SE3& Xb,
                                          std::vector<ConvexMesh> meshes = {}) {
  a.body = 1, b.body = 2;
  CollisionWorld w({a, b}, std::move(meshes), 64);
  std::vector<ContactPoint> out(64);
  const std::vector<SE3> oMi = {SE3(), Xa, Xb};
  out.resize(static_cast<std::size_t>(w.detect(oMi, out)));
  return out;
}

/// The 8 corners of a box of half-extents h as a convex mesh.
inline ConvexMesh box_mesh(const Vector3& h) {
  ConvexMesh m;
  for (int k = 0; k < 8; ++k) m.vertices.emplace_back((k & 1 ? 1 : -1) * h.x(), (k & 2 ? 1 : -1) * h.y(), (k & 4 ? 1 : -1) * h.z());
  return m;
}

inline double max_depth(const std::vector<ContactPoint>& cs) {
  double d = -1e300;
  for (const auto& c : cs) d = std::max(d, c.depth);
  return d;
}

}  // namespace sinew::contact::test
