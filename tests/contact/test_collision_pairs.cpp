// SPDX-License-Identifier: BSD-3-Clause
// Narrow-phase pairs against closed-form configurations: depth, normal (from a to b), contact
// points, the manifold of flat contacts, and the frame convention.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "collision_helpers.hpp"

using namespace sinew;
using namespace sinew::contact;
using namespace sinew::contact::test;

namespace {

void expect_vec(const Vector3& a, const Vector3& b, double tol) { EXPECT_LT((a - b).norm(), tol) << a.transpose() << " vs " << b.transpose(); }

// every contact point has a unit normal, a right-handed orthonormal frame with the normal first
void expect_frames(const std::vector<ContactPoint>& cs) {
  for (const auto& c : cs) {
    EXPECT_NEAR(c.normal.norm(), 1.0, 1e-12);
    EXPECT_LT((c.frame.col(0) - c.normal).norm(), 1e-12);
    EXPECT_LT((c.frame.transpose() * c.frame - Matrix3::Identity()).norm(), 1e-12);
    EXPECT_NEAR(c.frame.determinant(), 1.0, 1e-12);
  }
}

// does some contact lie at p (within tol)?
bool has_point(const std::vector<ContactPoint>& cs, const Vector3& p, double tol) {
  return std::any_of(cs.begin(), cs.end(), [&](const ContactPoint& c) { return (c.position - p).norm() < tol; });
}

}  // namespace

TEST(CollisionPairs, PlaneSphere) {
  const auto cs = contacts(plane(), pose(Vector3(0, 0, 0.1)), sphere(0.2), pose(Vector3(1, 2, 0.28)));
  ASSERT_EQ(cs.size(), 1u);
  EXPECT_NEAR(cs[0].depth, 0.02, 1e-14);
  expect_vec(cs[0].normal, Vector3::UnitZ(), 1e-14);
  expect_vec(cs[0].position, Vector3(1, 2, 0.09), 1e-14);  // midway between z = 0.08 and z = 0.1
  expect_frames(cs);
  EXPECT_TRUE(contacts(plane(), pose(Vector3::Zero()), sphere(0.2), pose(Vector3(0, 0, 0.2001))).empty());
}

TEST(CollisionPairs, BoxRestingOnPlaneRotated30Degrees) {
  // plane tilted by 30 degrees about y; the box has its orientation, sunk by 1 mm along the normal
  const Matrix3 R = rot(M_PI / 6, Vector3::UnitY());
  const Vector3 n = R.col(2);
  const double d = 1e-3;
  const auto cs = contacts(plane(), pose(Vector3(0.3, 0, -0.2), R), box(0.05, 0.1, 0.05),
                           pose(Vector3(0.3, 0, -0.2) + (0.05 - d) * n + 0.02 * R.col(0), R));
  ASSERT_EQ(cs.size(), 4u);
  expect_frames(cs);
  for (const auto& c : cs) {
    EXPECT_NEAR(c.depth, d, 1e-12);
    expect_vec(c.normal, n, 1e-12);
    const Vector3 local = R.transpose() * (c.position - Vector3(0.3, 0, -0.2));
    EXPECT_NEAR(local.z(), -d / 2, 1e-12);  // midway
    EXPECT_NEAR(std::abs(local.x() - 0.02), 0.05, 1e-12);
    EXPECT_NEAR(std::abs(local.y()), 0.1, 1e-12);
  }
}

TEST(CollisionPairs, BoxOnPlaneEdgeAndCorner) {
  // on an edge (rotated 45 degrees about x): 2 points; on a corner: 1
  const double e = 0.05 * std::sqrt(2.0);
  const auto edge = contacts(plane(), pose(Vector3::Zero()), box(0.05, 0.05, 0.05), pose(Vector3(0, 0, e - 0.002), rot(M_PI / 4, Vector3::UnitX())));
  ASSERT_EQ(edge.size(), 2u);
  for (const auto& c : edge) EXPECT_NEAR(c.depth, 0.002, 1e-12);
  const Matrix3 Rc = rot(std::atan(std::sqrt(2.0)), Vector3(1, -1, 0));  // a body diagonal along z
  const double h = 0.05 * std::sqrt(3.0);
  const auto corner = contacts(plane(), pose(Vector3::Zero()), box(0.05, 0.05, 0.05), pose(Vector3(0, 0, h - 0.003), Rc));
  ASSERT_EQ(corner.size(), 1u);
  EXPECT_NEAR(corner[0].depth, 0.003, 1e-12);
  expect_vec(corner[0].position, Vector3(0, 0, -0.0015), 1e-12);
}

TEST(CollisionPairs, PlaneCapsule) {
  // lying: both end spheres touch; standing: the lower one
  const auto lying = contacts(plane(), pose(Vector3::Zero()), capsule(0.05, 0.2), pose(Vector3(0, 0, 0.049), rot(M_PI / 2, Vector3::UnitY())));
  ASSERT_EQ(lying.size(), 2u);
  EXPECT_TRUE(has_point(lying, Vector3(0.2, 0, -0.0005), 1e-12));
  EXPECT_TRUE(has_point(lying, Vector3(-0.2, 0, -0.0005), 1e-12));
  const auto standing = contacts(plane(), pose(Vector3::Zero()), capsule(0.05, 0.2), pose(Vector3(0, 0, 0.248)));
  ASSERT_EQ(standing.size(), 1u);
  EXPECT_NEAR(standing[0].depth, 0.002, 1e-12);
}

TEST(CollisionPairs, PlaneCylinder) {
  // upright: 4 rim points; lying: 2 (one per end disc); tilted on its rim: 1
  const auto up = contacts(plane(), pose(Vector3::Zero()), cylinder(0.05, 0.1), pose(Vector3(0, 0, 0.099)));
  ASSERT_EQ(up.size(), 4u);
  for (const auto& c : up) {
    EXPECT_NEAR(c.depth, 0.001, 1e-12);
    EXPECT_NEAR(std::hypot(c.position.x(), c.position.y()), 0.05, 1e-12);
  }
  const auto lying = contacts(plane(), pose(Vector3::Zero()), cylinder(0.05, 0.1), pose(Vector3(0, 0, 0.049), rot(M_PI / 2, Vector3::UnitX())));
  ASSERT_EQ(lying.size(), 2u);
  EXPECT_TRUE(has_point(lying, Vector3(0, 0.1, -0.0005), 1e-12));
  EXPECT_TRUE(has_point(lying, Vector3(0, -0.1, -0.0005), 1e-12));
  const double t = 0.3;  // tilt about x: lowest rim point at z = zc - h cos t - r sin t
  const double zc = 0.1 * std::cos(t) + 0.05 * std::sin(t) - 0.002;
  const auto tilted = contacts(plane(), pose(Vector3::Zero()), cylinder(0.05, 0.1), pose(Vector3(0, 0, zc), rot(t, Vector3::UnitX())));
  ASSERT_EQ(tilted.size(), 1u);
  EXPECT_NEAR(tilted[0].depth, 0.002, 1e-12);
}

TEST(CollisionPairs, SphereSphereAndCapsule) {
  const auto ss = contacts(sphere(0.1), pose(Vector3(0, 0, 0)), sphere(0.2), pose(Vector3(0.18, 0.24, 0)));
  ASSERT_EQ(ss.size(), 1u);
  EXPECT_NEAR(ss[0].depth, 0.3 - 0.3, 1e-14);  // distance 0.3 = r_a + r_b: touching
  expect_vec(ss[0].normal, Vector3(0.6, 0.8, 0), 1e-14);
  expect_vec(ss[0].position, Vector3(0.06, 0.08, 0), 1e-14);
  // sphere beside the middle of a capsule along z, then beyond its end cap
  const auto sc = contacts(sphere(0.1), pose(Vector3(0.14, 0, 0.05)), capsule(0.05, 0.2), pose(Vector3::Zero()));
  ASSERT_EQ(sc.size(), 1u);
  EXPECT_NEAR(sc[0].depth, 0.01, 1e-14);
  expect_vec(sc[0].normal, -Vector3::UnitX(), 1e-14);
  const auto cap = contacts(sphere(0.1), pose(Vector3(0, 0, 0.34)), capsule(0.05, 0.2), pose(Vector3::Zero()));
  ASSERT_EQ(cap.size(), 1u);
  EXPECT_NEAR(cap[0].depth, 0.01, 1e-14);
  expect_vec(cap[0].normal, -Vector3::UnitZ(), 1e-14);
}

TEST(CollisionPairs, CapsuleCapsuleCrossedAndParallel) {
  // crossed at right angles, one above the other: one point
  const auto crossed = contacts(capsule(0.05, 0.3), pose(Vector3::Zero(), rot(M_PI / 2, Vector3::UnitY())), capsule(0.04, 0.3),
                                pose(Vector3(0.1, 0.05, 0.085), rot(M_PI / 2, Vector3::UnitX())));
  ASSERT_EQ(crossed.size(), 1u);
  EXPECT_NEAR(crossed[0].depth, 0.005, 1e-14);
  expect_vec(crossed[0].normal, Vector3::UnitZ(), 1e-14);
  expect_vec(crossed[0].position, Vector3(0.1, 0, 0.0475), 1e-14);
  // parallel along x, overlapping over x in [0.1, 0.3]: both ends of the overlap
  const Matrix3 Rx = rot(M_PI / 2, Vector3::UnitY());
  const auto par = contacts(capsule(0.05, 0.3), pose(Vector3::Zero(), Rx), capsule(0.05, 0.2), pose(Vector3(0.3, 0, 0.098), Rx));
  ASSERT_EQ(par.size(), 2u);
  for (const auto& c : par) EXPECT_NEAR(c.depth, 0.002, 1e-14);
  EXPECT_TRUE(has_point(par, Vector3(0.1, 0, 0.049), 1e-12));
  EXPECT_TRUE(has_point(par, Vector3(0.3, 0, 0.049), 1e-12));
}

TEST(CollisionPairs, SphereBoxFaceCornerInside) {
  const Matrix3 R = rot(0.7, Vector3(1, 2, 3));
  const Vector3 c(0.1, -0.2, 0.3);
  const Vector3 h(0.1, 0.2, 0.3);
  // over the +y face
  auto cs = contacts(sphere(0.05), pose(c + R * Vector3(0.02, 0.24, -0.1)), box(h.x(), h.y(), h.z()), pose(c, R));
  ASSERT_EQ(cs.size(), 1u);
  EXPECT_NEAR(cs[0].depth, 0.01, 1e-12);
  expect_vec(cs[0].normal, -R.col(1), 1e-12);
  // in the corner region (+x, +y, +z): distance to the corner
  const Vector3 off(0.02, 0.03, 0.0);
  cs = contacts(sphere(0.05), pose(c + R * (h + off)), box(h.x(), h.y(), h.z()), pose(c, R));
  ASSERT_EQ(cs.size(), 1u);
  EXPECT_NEAR(cs[0].depth, 0.05 - off.norm(), 1e-12);
  expect_vec(cs[0].normal, -R * off.normalized(), 1e-12);
  // centre inside, nearest the -z face
  cs = contacts(sphere(0.05), pose(c + R * Vector3(0, 0, -0.28)), box(h.x(), h.y(), h.z()), pose(c, R));
  ASSERT_EQ(cs.size(), 1u);
  EXPECT_NEAR(cs[0].depth, 0.07, 1e-12);
  expect_vec(cs[0].normal, R.col(2), 1e-12);  // from the sphere into the box: +z of the box
}

TEST(CollisionPairs, BoxOnBoxAlignedAndOffset) {
  // box b on box a, offset by (0.03, -0.02) and sunk 1 mm: 4 points at the overlap rectangle
  const auto cs = contacts(box(0.05, 0.05, 0.05), pose(Vector3::Zero()), box(0.05, 0.05, 0.05), pose(Vector3(0.03, -0.02, 0.099)));
  ASSERT_EQ(cs.size(), 4u);
  expect_frames(cs);
  for (const auto& c : cs) {
    EXPECT_NEAR(c.depth, 0.001, 1e-12);
    expect_vec(c.normal, Vector3::UnitZ(), 1e-12);
  }
  for (const double x : {-0.02, 0.05})
    for (const double y : {-0.05, 0.03}) EXPECT_TRUE(has_point(cs, Vector3(x, y, 0.0495), 1e-12)) << x << " " << y;
}

TEST(CollisionPairs, BoxOnBoxRotated45KeepsFourDeepestOfTheOctagon) {
  // a 45-degree yawed cube on a cube: the overlap is a regular octagon, reduced to 4 of its corners
  const auto cs = contacts(box(0.05, 0.05, 0.05), pose(Vector3::Zero()), box(0.05, 0.05, 0.05),
                           pose(Vector3(0, 0, 0.098), rot(M_PI / 4, Vector3::UnitZ())));
  ASSERT_EQ(cs.size(), 4u);
  const double rout = 0.05 / std::cos(M_PI / 8);  // corners of the octagon
  for (const auto& c : cs) {
    EXPECT_NEAR(c.depth, 0.002, 1e-12);
    EXPECT_NEAR(c.position.z(), 0.049, 1e-12);
    const double r = std::hypot(c.position.x(), c.position.y());
    EXPECT_NEAR(r, rout, 1e-12);
  }
  // the 4 points span a quadrilateral containing the centre (a stable support)
  Vector3 mean = Vector3::Zero();
  for (const auto& c : cs) mean += c.position / 4;
  EXPECT_LT(std::hypot(mean.x(), mean.y()), 0.02);
}

TEST(CollisionPairs, BoxBoxEdgeEdge) {
  // a: ridge along y at z = a sqrt 2; b: ridge along x at its bottom; they cross at the z axis
  const double a = 0.05, e = a * std::sqrt(2.0);
  const auto cs = contacts(box(a, a, a), pose(Vector3::Zero(), rot(M_PI / 4, Vector3::UnitY())), box(a, a, a),
                           pose(Vector3(0, 0, 2 * e - 0.002), rot(M_PI / 4, Vector3::UnitX())));
  ASSERT_EQ(cs.size(), 1u);
  EXPECT_NEAR(cs[0].depth, 0.002, 1e-12);
  expect_vec(cs[0].normal, Vector3::UnitZ(), 1e-12);
  expect_vec(cs[0].position, Vector3(0, 0, e - 0.001), 1e-12);
}

TEST(CollisionPairs, SeparatedShapesGiveNoContactOrAGapWithinMargin) {
  EXPECT_TRUE(contacts(box(0.05, 0.05, 0.05), pose(Vector3::Zero()), box(0.05, 0.05, 0.05), pose(Vector3(0, 0, 0.1001))).empty());
  EXPECT_TRUE(contacts(capsule(0.05, 0.1), pose(Vector3::Zero()), capsule(0.05, 0.1), pose(Vector3(0.1001, 0, 0))).empty());
  EXPECT_TRUE(contacts(sphere(0.05), pose(Vector3(0, 0, 0.1001)), box(0.05, 0.05, 0.05), pose(Vector3::Zero())).empty());
  Geom a = box(0.05, 0.05, 0.05), b = box(0.05, 0.05, 0.05);
  b.margin = 0.01;
  const auto cs = contacts(a, pose(Vector3::Zero()), b, pose(Vector3(0, 0, 0.105)));
  ASSERT_EQ(cs.size(), 4u);
  for (const auto& c : cs) EXPECT_NEAR(c.depth, -0.005, 1e-12);
  Geom p = plane();
  p.margin = 0.01;
  const auto ps = contacts(p, pose(Vector3::Zero()), sphere(0.1), pose(Vector3(0, 0, 0.104)));
  ASSERT_EQ(ps.size(), 1u);
  EXPECT_NEAR(ps[0].depth, -0.004, 1e-14);
}
