// SPDX-License-Identifier: BSD-3-Clause
// CollisionWorld: pair filters, overflow, the broad phase against brute force, symmetry of the
// pair order, invariance under a rigid motion of the whole scene, and no allocation in detect().
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "alloc_counter.hpp"
#include "collision_helpers.hpp"
#include "sinew/error.hpp"
#include "sinew/kinematics/forward.hpp"
#include "sinew/model/builder.hpp"
#include "sinew/model/configuration.hpp"

using namespace sinew;
using namespace sinew::contact;
using namespace sinew::contact::test;

namespace {

struct Case {
  const char* name;
  Geom a, b;
  SE3 Xa, Xb;
};

// one touching configuration per pair type (analytic and GJK/EPA routines)
std::vector<Case> pair_cases() {
  const Matrix3 tilt = rot(0.3, Vector3(1, 2, 0)), tilt2 = rot(0.5, Vector3(-1, 0.5, 2));
  const Geom mesh = make_geom(Shape::Convex, Vector3::Zero(), 0);
  return {
      {"plane-sphere", plane(), sphere(0.1), pose(Vector3::Zero(), tilt), pose(tilt * Vector3(0.1, 0, 0.09))},
      {"plane-box", plane(), box(0.1, 0.2, 0.05), pose(Vector3::Zero(), tilt), pose(tilt * Vector3(0, 0, 0.04), tilt)},
      {"plane-capsule", plane(), capsule(0.05, 0.1), pose(Vector3::Zero()), pose(Vector3(0, 0, 0.1), tilt)},
      {"plane-cylinder", plane(), cylinder(0.05, 0.1), pose(Vector3::Zero()), pose(Vector3(0, 0, 0.1), tilt)},
      {"plane-convex", plane(), mesh, pose(Vector3::Zero()), pose(Vector3(0, 0, 0.05), tilt)},
      {"sphere-sphere", sphere(0.1), sphere(0.05), pose(Vector3::Zero()), pose(Vector3(0.1, 0.05, 0.02))},
      {"sphere-box", sphere(0.1), box(0.1, 0.1, 0.1), pose(Vector3(0.15, 0.12, 0.05)), pose(Vector3::Zero(), tilt)},
      {"sphere-capsule", sphere(0.1), capsule(0.05, 0.2), pose(Vector3(0.12, 0.0, 0.1)), pose(Vector3::Zero(), tilt)},
      {"sphere-cylinder", sphere(0.1), cylinder(0.05, 0.2), pose(Vector3(0.12, 0.0, 0.1)), pose(Vector3::Zero(), tilt)},
      {"sphere-convex", sphere(0.1), mesh, pose(Vector3(0.1, 0.05, 0.05)), pose(Vector3::Zero(), tilt)},
      {"box-box", box(0.1, 0.1, 0.1), box(0.1, 0.05, 0.08), pose(Vector3::Zero(), tilt2), pose(Vector3(0.05, 0.1, 0.15), tilt)},
      {"box-capsule", box(0.1, 0.1, 0.1), capsule(0.05, 0.1), pose(Vector3::Zero(), tilt2), pose(Vector3(0.05, 0.1, 0.15), tilt)},
      {"box-cylinder", box(0.1, 0.1, 0.1), cylinder(0.05, 0.1), pose(Vector3::Zero(), tilt2), pose(Vector3(0.05, 0.1, 0.15), tilt)},
      {"box-convex", box(0.1, 0.1, 0.1), mesh, pose(Vector3::Zero(), tilt2), pose(Vector3(0.05, 0.05, 0.1), tilt)},
      {"capsule-capsule", capsule(0.05, 0.1), capsule(0.05, 0.2), pose(Vector3::Zero(), tilt2), pose(Vector3(0.05, 0.05, 0.06), tilt)},
      {"capsule-cylinder", capsule(0.05, 0.1), cylinder(0.05, 0.2), pose(Vector3::Zero(), tilt2), pose(Vector3(0.05, 0.05, 0.06), tilt)},
      {"cylinder-cylinder", cylinder(0.05, 0.1), cylinder(0.05, 0.2), pose(Vector3::Zero(), tilt2), pose(Vector3(0.05, 0.05, 0.06), tilt)},
      {"cylinder-convex", cylinder(0.05, 0.1), mesh, pose(Vector3::Zero(), tilt2), pose(Vector3(0.05, 0.05, 0.1), tilt)},
      {"convex-convex", mesh, mesh, pose(Vector3::Zero(), tilt2), pose(Vector3(0.03, 0.02, 0.06), tilt)},
  };
}

std::vector<ConvexMesh> case_meshes() {
  ConvexMesh m;  // an irregular octahedron-like hull
  m.vertices = {{0.08, 0, 0}, {-0.06, 0, 0}, {0, 0.07, 0}, {0, -0.05, 0}, {0, 0, 0.09}, {0, 0, -0.06}, {0.03, 0.03, 0.04}};
  return {m};
}

}  // namespace

TEST(CollisionWorld, EveryPairTypeTouchesAndSwappingFlipsTheNormal) {
  for (const Case& c : pair_cases()) {
    const auto ab = contacts(c.a, c.Xa, c.b, c.Xb, case_meshes());
    const auto ba = contacts(c.b, c.Xb, c.a, c.Xa, case_meshes());
    EXPECT_FALSE(ab.empty()) << c.name;
    EXPECT_EQ(ab.size(), ba.size()) << c.name;
    if (ab.empty() || ab.size() != ba.size()) continue;
    EXPECT_NEAR(max_depth(ab), max_depth(ba), 1e-9) << c.name;
    EXPECT_GT(max_depth(ab), 0.0) << c.name;
    EXPECT_LT((ab[0].normal + ba[0].normal).norm(), 1e-9) << c.name;
    for (const auto& p : ab) {  // the same points either way
      const bool found = std::any_of(ba.begin(), ba.end(), [&](const ContactPoint& q) {
        return (q.position - p.position).norm() < 1e-7 && std::abs(q.depth - p.depth) < 1e-9;
      });
      EXPECT_TRUE(found) << c.name << " " << p.position.transpose();
    }
  }
}

TEST(CollisionWorld, InvariantUnderARigidMotionOfTheScene) {
  std::mt19937 rng(3);
  for (const Case& c : pair_cases()) {
    const SE3 T = SE3::Random(rng);
    const auto ref = contacts(c.a, c.Xa, c.b, c.Xb, case_meshes());
    const auto moved = contacts(c.a, T * c.Xa, c.b, T * c.Xb, case_meshes());
    EXPECT_EQ(ref.size(), moved.size()) << c.name;
    EXPECT_FALSE(ref.empty()) << c.name;
    if (ref.empty() || ref.size() != moved.size()) continue;
    EXPECT_NEAR(max_depth(ref), max_depth(moved), 1e-9) << c.name;
    EXPECT_LT((T.rotation * ref[0].normal - moved[0].normal).norm(), 1e-7) << c.name;
    for (const auto& p : ref) {
      const Vector3 x = T.act(p.position);
      const bool found = std::any_of(moved.begin(), moved.end(), [&](const ContactPoint& q) { return (q.position - x).norm() < 1e-7; });
      EXPECT_TRUE(found) << c.name;
    }
  }
}

TEST(CollisionWorld, FilterRules) {
  Geom a = box(0.1, 0.1, 0.1), b = box(0.1, 0.1, 0.1), g = plane();
  a.body = 1, b.body = 1;
  const std::vector<SE3> oMi = {SE3(), pose(Vector3(0, 0, 0.05)), pose(Vector3(0, 0, 0.1))};
  std::vector<ContactPoint> out(32);
  {  // same body: never; the plane still touches the body
    CollisionWorld w({g, a, b}, {}, 32);
    EXPECT_FALSE(w.may_collide(1, 2));
    const int n = w.detect(oMi, out);
    EXPECT_EQ(n, 8);
    for (int k = 0; k < n; ++k) EXPECT_EQ(out[static_cast<std::size_t>(k)].geom_a, 0);
  }
  {  // static geoms never collide with each other
    Geom s1 = box(0.1, 0.1, 0.1), s2 = box(0.1, 0.1, 0.1);
    CollisionWorld w({g, s1, s2}, {}, 32);
    EXPECT_EQ(w.detect(oMi, out), 0);
  }
  b.body = 2;
  {  // contype / conaffinity
    Geom a2 = a, b2 = b;
    a2.contype = 2, a2.conaffinity = 0, b2.contype = 4, b2.conaffinity = 1;
    CollisionWorld w({a2, b2}, {}, 32);
    EXPECT_FALSE(w.may_collide(0, 1));
    b2.conaffinity = 2;  // a's type meets b's affinity
    CollisionWorld w2({a2, b2}, {}, 32);
    EXPECT_TRUE(w2.may_collide(0, 1));
    EXPECT_EQ(w2.detect(oMi, out), 4);
  }
  {  // excluded body pair
    CollisionWorld w({a, b}, {}, 32);
    EXPECT_EQ(w.detect(oMi, out), 4);
    w.exclude_body_pair(2, 1);
    EXPECT_EQ(w.detect(oMi, out), 0);
  }
}

TEST(CollisionWorld, ParentFilterSkipsJointsWithoutGeoms) {
  // world -> free "a" (joint 1) -> revolute "mid" (no geom) -> revolute "b": b's parent body is a
  ModelBuilder mb("chain");
  int f = mb.add_joint(0, JointType::FreeFlyer, "a", SE3());
  f = mb.add_joint(f, JointType::Revolute, "mid", SE3(), Vector3::UnitX());
  mb.add_joint(f, JointType::Revolute, "b", SE3(), Vector3::UnitY());
  const Model model = mb.build();
  ASSERT_EQ(model.njoints(), 4);
  Geom ga = box(0.1, 0.1, 0.1), gb = box(0.1, 0.1, 0.1), ground = plane();
  ga.body = 1, gb.body = 3;
  CollisionWorld w(model, {ground, ga, gb}, {}, 32);
  EXPECT_FALSE(w.may_collide(1, 2));
  EXPECT_TRUE(w.may_collide(0, 1));  // the world is never filtered as a parent
  w.set_model(model, false);
  EXPECT_TRUE(w.may_collide(1, 2));
  Geom bad = box(0.1, 0.1, 0.1);
  bad.body = 7;
  EXPECT_THROW(CollisionWorld(model, {bad}, {}, 8), ArgumentError);
  EXPECT_THROW(CollisionWorld({box(-1, 1, 1)}, {}, 8), ArgumentError);
  EXPECT_THROW(CollisionWorld({make_geom(Shape::Convex, Vector3::Zero(), 3)}, {}, 8), ArgumentError);
  Geom wide = box(0.1, 0.1, 0.1);
  wide.margin = 1e-3, wide.gap = 2e-3;  // gap beyond the margin
  EXPECT_THROW(CollisionWorld({wide}, {}, 8), ArgumentError);
  // detect through Data: the box of joint 1 at q's position sits on the plane
  Data data(model);
  VectorX q = neutral(model);
  q[2] = 0.099;
  forward_kinematics(model, data, q);
  std::vector<ContactPoint> out(32);
  w.set_model(model);
  const int n = w.detect(model, data, out);
  EXPECT_GE(n, 4);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(out[static_cast<std::size_t>(k)].depth, 0.001, 1e-12);
}

TEST(CollisionWorld, OverflowReturnsTheCapacityAndSetsTheFlag) {
  std::vector<Geom> geoms = {plane()};
  std::vector<SE3> oMi = {SE3()};
  for (int k = 0; k < 5; ++k) {  // five boxes side by side on the plane: 20 contacts
    Geom b = box(0.05, 0.05, 0.05);
    b.body = k + 1;
    geoms.push_back(b);
    oMi.push_back(pose(Vector3(0.2 * k, 0, 0.049)));
  }
  std::vector<ContactPoint> out(64);
  CollisionWorld small(geoms, {}, 10);
  EXPECT_EQ(small.detect(oMi, out), 10);
  EXPECT_TRUE(small.overflowed());
  CollisionWorld big(geoms, {}, 64);
  EXPECT_EQ(big.detect(oMi, out), 20);
  EXPECT_FALSE(big.overflowed());
  EXPECT_EQ(big.detect(oMi, std::span<ContactPoint>(out.data(), 7)), 7);  // the span's size caps too
  EXPECT_TRUE(big.overflowed());
}

TEST(CollisionWorld, BroadPhaseFindsWhatBruteForceFinds) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const std::vector<ConvexMesh> meshes = case_meshes();
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<Geom> geoms = {plane()};
    std::vector<SE3> oMi = {SE3()};
    for (int k = 0; k < 40; ++k) {
      Geom g;
      switch (k % 6) {
        case 0: g = sphere(0.05); break;
        case 1: g = box(0.05, 0.04, 0.06); break;
        case 2: g = capsule(0.03, 0.06); break;
        case 3: g = cylinder(0.04, 0.05); break;
        case 4: g = make_geom(Shape::Convex, Vector3::Zero(), 0); break;
        default: g = box(0.02, 0.08, 0.03); break;
      }
      g.body = k + 1;
      geoms.push_back(g);
      oMi.push_back(SE3(SE3::Random(rng).rotation, Vector3(0.5 * u(rng), 0.5 * u(rng), 0.3 + 0.3 * u(rng))));
    }
    CollisionWorld w(geoms, meshes, 2000);
    std::vector<ContactPoint> out(2000);
    int n = 0;
    for (int rep = 0; rep < 3; ++rep) n = w.detect(oMi, out);  // warm-started order
    int brute = 0, pairs = 0;
    for (std::size_t i = 0; i < geoms.size(); ++i)
      for (std::size_t j = i + 1; j < geoms.size(); ++j) {
        const auto cs = contacts(geoms[i], oMi[i], geoms[j], oMi[j], meshes);
        brute += static_cast<int>(cs.size()), pairs += cs.empty() ? 0 : 1;
      }
    EXPECT_EQ(n, brute) << trial;
    EXPECT_GT(pairs, 2) << trial;
    EXPECT_LT(w.narrow_pairs(), static_cast<int>(geoms.size() * (geoms.size() - 1) / 4)) << trial;
  }
}

TEST(CollisionWorld, DetectDoesNotAllocate) {
  std::vector<Geom> geoms = {plane()};
  std::vector<SE3> oMi = {SE3()};
  for (int k = 0; k < 12; ++k) {  // a leaning column of mixed shapes
    Geom g = k % 4 == 0 ? box(0.05, 0.05, 0.05) : k % 4 == 1 ? capsule(0.03, 0.05) : k % 4 == 2 ? cylinder(0.04, 0.04) : make_geom(Shape::Convex, Vector3::Zero(), 0);
    g.body = k + 1;
    geoms.push_back(g);
    oMi.push_back(SE3(rot(0.3 * k, Vector3(1, k, 2)), Vector3(0.01 * k, 0, 0.04 + 0.08 * k)));
  }
  CollisionWorld w(geoms, case_meshes(), 200);
  std::vector<ContactPoint> out(200);
  w.detect(oMi, out);
  int n = 0;
  sinew::test::Counter c;
  for (int rep = 0; rep < 10; ++rep) n = w.detect(oMi, out);
  EXPECT_EQ(c.count(), 0);
  EXPECT_GT(n, 10);
}

TEST(CollisionWorld, SphereInTheCornerOfAFloorAndTwoWalls) {
  // static floor plane and two static wall boxes (faces at x = 0 and y = 0); a sphere pressed into
  // the corner touches all three, each along its face normal, with its own depth
  Geom floor = plane(), wx = box(0.1, 1.0, 1.0), wy = box(1.0, 0.1, 1.0), ball = sphere(0.05);
  wx.placement = pose(Vector3(-0.1, 0, 1.0));
  wy.placement = pose(Vector3(0, -0.1, 1.0));
  ball.body = 1;
  CollisionWorld w({floor, wx, wy, ball}, {}, 16);
  std::vector<ContactPoint> out(16);
  const std::vector<SE3> oMi = {SE3(), pose(Vector3(0.049, 0.048, 0.047))};
  const int n = w.detect(oMi, out);
  ASSERT_EQ(n, 3);
  for (int k = 0; k < n; ++k) {
    const ContactPoint& c = out[static_cast<std::size_t>(k)];
    EXPECT_EQ(c.geom_b, 3);  // the sphere is b: normals point into it
    const double depth[3] = {0.003, 0.001, 0.002};  // floor, wall x, wall y
    ASSERT_GE(c.geom_a, 0);
    ASSERT_LT(c.geom_a, 3);
    EXPECT_NEAR(c.depth, depth[c.geom_a], 1e-12);
    EXPECT_LT((c.normal - Vector3::Unit((c.geom_a + 2) % 3)).norm(), 1e-12);  // z, x, y
  }
}

TEST(CollisionWorld, StackOfFiveBoxesGivesFourCornersPerInterface) {
  // five cubes, each sunk 0.1 mm into the one below (and the bottom one into the plane): every
  // interface is a face contact with the 4 corners, normal +z, the sink as depth
  std::vector<Geom> geoms = {plane()};
  std::vector<SE3> oMi = {SE3()};
  const double h = 0.05, sink = 1e-4;
  for (int k = 0; k < 5; ++k) {
    Geom b = box(h, h, h);
    b.body = k + 1;
    geoms.push_back(b);
    oMi.push_back(pose(Vector3(0, 0, h - sink + k * (2 * h - sink))));
  }
  CollisionWorld w(geoms, {}, 64);
  std::vector<ContactPoint> out(64);
  const int n = w.detect(oMi, out);
  ASSERT_EQ(n, 20);
  int per_interface[5] = {};
  for (int k = 0; k < n; ++k) {
    const ContactPoint& c = out[static_cast<std::size_t>(k)];
    EXPECT_EQ(c.geom_b, c.geom_a + 1);  // plane-box0, box0-box1, ...
    ++per_interface[c.geom_a];
    EXPECT_NEAR(c.depth, sink, 1e-12);
    EXPECT_LT((c.normal - Vector3::UnitZ()).norm(), 1e-12);
    EXPECT_NEAR(std::abs(c.position.x()), h, 1e-12);
    EXPECT_NEAR(std::abs(c.position.y()), h, 1e-12);
  }
  for (const int c : per_interface) EXPECT_EQ(c, 4);
}

TEST(CollisionWorld, TiltedPegTouchesOppositeWallsOfABoxHole) {
  // a square hole (half-width 21 mm, 100 mm deep) made of four static boxes; a 20 mm peg centred in
  // it, tilted by 0.03 rad about y, is caught between the top edge of the +x wall and the bottom edge
  // of the -x wall (0.02 + 0.05 tan 0.03 > 0.021: 0.5 mm deep)
  const double w = 0.021, t = 0.05;
  std::vector<Geom> geoms;
  for (const auto& [c, s] : {std::pair{Vector3(w + t, 0, 0), Vector3(t, w + 2 * t, 0.05)}, {Vector3(-w - t, 0, 0), Vector3(t, w + 2 * t, 0.05)},
                             {Vector3(0, w + t, 0), Vector3(w, t, 0.05)}, {Vector3(0, -w - t, 0), Vector3(w, t, 0.05)}}) {
    Geom g = box(s.x(), s.y(), s.z());
    g.placement = pose(c);
    geoms.push_back(g);
  }
  Geom peg = box(0.02, 0.02, 0.1);
  peg.body = 1;
  geoms.push_back(peg);
  CollisionWorld world(geoms, {}, 32);
  std::vector<ContactPoint> out(32);
  const std::vector<SE3> oMi = {SE3(), pose(Vector3::Zero(), rot(0.03, Vector3::UnitY()))};
  const int n = world.detect(oMi, out);
  ASSERT_GE(n, 2);
  bool plus = false, minus = false;
  for (int k = 0; k < n; ++k) {
    const ContactPoint& c = out[static_cast<std::size_t>(k)];
    ASSERT_EQ(c.geom_b, 4);
    // the wall's edge (x = +-0.021, z = +-0.05) under the peg's face n = (cos t, 0, -sin t)
    EXPECT_NEAR(c.depth, 0.02 - (0.021 * std::cos(0.03) - 0.05 * std::sin(0.03)), 1e-9);
    // the wall's normal points into the hole (towards the peg)
    ASSERT_TRUE(c.geom_a == 0 || c.geom_a == 1) << c.geom_a;
    const double side = c.geom_a == 0 ? 1.0 : -1.0;  // +x wall: its normal -x, contact at its top edge
    (c.geom_a == 0 ? plus : minus) = true;
    EXPECT_GT(c.normal.dot(-side * Vector3::UnitX()), 0.999);
    EXPECT_NEAR(c.position.z(), side * 0.05, 0.002);
  }
  EXPECT_TRUE(plus && minus);
}
