// SPDX-License-Identifier: BSD-3-Clause
// GJK / EPA pairs: the box as a convex mesh against the separating-axis routine on random poses,
// known configurations of cylinders, capsules and meshes, and manifolds of face contacts.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "collision_helpers.hpp"

using namespace sinew;
using namespace sinew::contact;
using namespace sinew::contact::test;

namespace {
Geom mesh_geom(int i) { return make_geom(Shape::Convex, Vector3::Zero(), i); }
}  // namespace

TEST(CollisionGjk, BoxHullAgainstSeparatingAxesOnRandomPoses) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Vector3 ha(0.1, 0.07, 0.05), hb(0.06, 0.09, 0.04);
  int compared = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const SE3 Xa(SE3::Random(rng).rotation, Vector3::Zero());
    const SE3 Xb(SE3::Random(rng).rotation, 0.15 * Vector3(u(rng), u(rng), u(rng)));
    const auto sat = contacts(box(ha.x(), ha.y(), ha.z()), Xa, box(hb.x(), hb.y(), hb.z()), Xb);
    const auto epa = contacts(mesh_geom(0), Xa, box(hb.x(), hb.y(), hb.z()), Xb, {box_mesh(ha)});
    const auto epa2 = contacts(mesh_geom(0), Xa, mesh_geom(1), Xb, {box_mesh(ha), box_mesh(hb)});
    ASSERT_EQ(sat.empty(), epa.empty()) << trial;
    ASSERT_EQ(sat.empty(), epa2.empty()) << trial;
    if (sat.empty()) continue;
    ++compared;
    EXPECT_NEAR(max_depth(sat), max_depth(epa), 1e-6) << trial;
    EXPECT_NEAR(max_depth(sat), max_depth(epa2), 1e-6) << trial;
    EXPECT_GT(sat[0].normal.dot(epa[0].normal), 1.0 - 1e-6) << trial;
  }
  EXPECT_GT(compared, 100);
}

TEST(CollisionGjk, SeparatedHullsGiveTheirDistanceWithinMargin) {
  Geom a = mesh_geom(0);
  a.margin = 0.05;
  // two unit-half cubes 0.03 apart along x, b rotated about x (its x extent unchanged)
  const auto cs = contacts(a, pose(Vector3::Zero()), mesh_geom(1), pose(Vector3(0.23, 0.02, 0), rot(0.3, Vector3::UnitX())),
                           {box_mesh(Vector3::Constant(0.1)), box_mesh(Vector3::Constant(0.1))});
  ASSERT_FALSE(cs.empty());
  for (const auto& c : cs) EXPECT_NEAR(c.depth, -0.03, 1e-9);
  EXPECT_LT((cs[0].normal - Vector3::UnitX()).norm(), 1e-9);
  EXPECT_TRUE(contacts(mesh_geom(0), pose(Vector3::Zero()), mesh_geom(1), pose(Vector3(0.23, 0, 0)),
                       {box_mesh(Vector3::Constant(0.1)), box_mesh(Vector3::Constant(0.1))}).empty());
}

TEST(CollisionGjk, MeshCubeOnPlaneAndOnBoxGivesFourPoints) {
  const std::vector<ConvexMesh> meshes = {box_mesh(Vector3(0.05, 0.05, 0.05))};
  const auto onplane = contacts(plane(), pose(Vector3::Zero()), mesh_geom(0), pose(Vector3(0, 0, 0.049)), meshes);
  ASSERT_EQ(onplane.size(), 4u);
  for (const auto& c : onplane) EXPECT_NEAR(c.depth, 0.001, 1e-12);
  const auto onbox = contacts(box(0.2, 0.2, 0.05), pose(Vector3::Zero()), mesh_geom(0), pose(Vector3(0.01, 0.02, 0.099), rot(0.4, Vector3::UnitZ())), meshes);
  ASSERT_EQ(onbox.size(), 4u);
  for (const auto& c : onbox) {
    EXPECT_NEAR(c.depth, 0.001, 1e-9);
    EXPECT_LT((c.normal - Vector3::UnitZ()).norm(), 1e-9);
    EXPECT_NEAR(c.position.z(), 0.0495, 1e-9);
  }
}

TEST(CollisionGjk, CapsuleLyingOnABoxGivesTwoPoints) {
  const auto cs = contacts(box(0.2, 0.2, 0.05), pose(Vector3::Zero()), capsule(0.03, 0.1),
                           pose(Vector3(0.02, 0, 0.079), rot(M_PI / 2, Vector3::UnitY())));
  ASSERT_EQ(cs.size(), 2u);
  for (const auto& c : cs) {
    EXPECT_NEAR(c.depth, 0.001, 1e-9);
    EXPECT_LT((c.normal - Vector3::UnitZ()).norm(), 1e-9);
  }
  EXPECT_NEAR(std::abs(cs[0].position.x() - cs[1].position.x()), 0.2, 1e-9);
  // standing on its end: one point, the end sphere's depth
  const auto up = contacts(box(0.2, 0.2, 0.05), pose(Vector3::Zero()), capsule(0.03, 0.1), pose(Vector3(0, 0, 0.178)));
  ASSERT_EQ(up.size(), 1u);
  EXPECT_NEAR(up[0].depth, 0.002, 1e-9);
  // capsule core deep inside the box (EPA on the segment): depth to the nearest face + radius
  const auto deep = contacts(box(0.2, 0.2, 0.05), pose(Vector3::Zero()), capsule(0.03, 0.05), pose(Vector3(0, 0, 0.04), rot(M_PI / 2, Vector3::UnitX())));
  ASSERT_FALSE(deep.empty());
  EXPECT_NEAR(max_depth(deep), 0.01 + 0.03, 1e-9);
  EXPECT_LT((deep[0].normal - Vector3::UnitZ()).norm(), 1e-9);
}

TEST(CollisionGjk, CylinderOnBoxAndSphereOnCylinder) {
  // upright cylinder on a box: the cap, 4 of its 8 rim samples, all at the same depth
  const auto cyl = contacts(box(0.2, 0.2, 0.05), pose(Vector3::Zero()), cylinder(0.04, 0.1), pose(Vector3(0.05, 0, 0.149)));
  ASSERT_EQ(cyl.size(), 4u);
  for (const auto& c : cyl) {
    EXPECT_NEAR(c.depth, 0.001, 1e-9);
    EXPECT_NEAR(std::hypot(c.position.x() - 0.05, c.position.y()), 0.04, 1e-9);
  }
  // cylinder lying on a box: its side line, 2 points
  const auto side = contacts(box(0.2, 0.2, 0.05), pose(Vector3::Zero()), cylinder(0.04, 0.1), pose(Vector3(0, 0, 0.089), rot(M_PI / 2, Vector3::UnitX())));
  ASSERT_EQ(side.size(), 2u);
  for (const auto& c : side) EXPECT_NEAR(c.depth, 0.001, 1e-7);
  // sphere against the curved side of a cylinder (radial) and against its cap
  const auto s1 = contacts(sphere(0.05), pose(Vector3(0.3 * std::cos(0.4), 0.3 * std::sin(0.4), 0.02)), cylinder(0.26, 0.1), pose(Vector3::Zero()));
  ASSERT_EQ(s1.size(), 1u);
  EXPECT_NEAR(s1[0].depth, 0.01, 1e-6);
  EXPECT_LT((s1[0].normal + Vector3(std::cos(0.4), std::sin(0.4), 0)).norm(), 1e-5);
  const auto s2 = contacts(sphere(0.05), pose(Vector3(0.1, 0, 0.148)), cylinder(0.26, 0.1), pose(Vector3::Zero()));
  ASSERT_EQ(s2.size(), 1u);
  EXPECT_NEAR(s2[0].depth, 0.002, 1e-9);
}

TEST(CollisionGjk, ParallelCylindersAndCapsuleTouchAlongALine) {
  // two cylinders lying along x, side by side in y, overlapping over x in [0.05, 0.1]: 2 points
  const Matrix3 Rx = rot(M_PI / 2, Vector3::UnitY());
  const auto cc = contacts(cylinder(0.05, 0.1), pose(Vector3::Zero(), Rx), cylinder(0.04, 0.1), pose(Vector3(0.15, 0.089, 0), Rx));
  ASSERT_EQ(cc.size(), 2u);
  for (const auto& c : cc) {
    EXPECT_NEAR(c.depth, 0.001, 1e-7);
    // EPA stops when the support gains < 1e-10 m: on two curved sides the normal is then known to
    // about sqrt(2e-10 / r) ~ 5e-5 rad (the depth, second order in it, to 1e-9)
    EXPECT_LT((c.normal - Vector3::UnitY()).norm(), 1e-4);
  }
  EXPECT_NEAR(std::abs(cc[0].position.x() - cc[1].position.x()), 0.05, 1e-5);
  // a capsule lying on a lying cylinder (along y): 2 points over the full overlap
  const Matrix3 Ry = rot(M_PI / 2, Vector3::UnitX());
  const auto cap = contacts(cylinder(0.05, 0.2), pose(Vector3::Zero(), Ry), capsule(0.03, 0.1), pose(Vector3(0, 0.05, 0.078), Ry));
  ASSERT_EQ(cap.size(), 2u);
  for (const auto& c : cap) EXPECT_NEAR(c.depth, 0.002, 1e-7);
}

TEST(CollisionGjk, RepeatedMeshVerticesAreMergedOnce) {
  // a cube given as 12 triangles (36 vertices, as an STL lists them): 8 kept, same contacts
  ConvexMesh tri;
  const ConvexMesh cube = box_mesh(Vector3::Constant(0.05));
  for (int t = 0; t < 36; ++t) tri.vertices.push_back(cube.vertices[static_cast<std::size_t>((t * 5) % 8)]);
  Geom g = make_geom(Shape::Convex, Vector3::Zero(), 0);
  g.body = 1;
  CollisionWorld w({plane(), g}, {tri}, 8);
  EXPECT_EQ(w.meshes()[0].vertices.size(), 8u);
  std::vector<ContactPoint> out(8);
  const std::vector<SE3> oMi = {SE3(), pose(Vector3(0, 0, 0.049))};
  EXPECT_EQ(w.detect(oMi, out), 4);
}
