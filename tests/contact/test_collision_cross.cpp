// SPDX-License-Identifier: BSD-3-Clause
// The analytic pair routines against the generic GJK / EPA route on random poses: the same depth
// (to 1e-6) and normal for sphere-sphere, sphere-capsule, sphere-box, capsule-capsule and box-box,
// penetrating or separated within the margin. Uses the collision layer's internal narrow-phase
// header (src/contact/narrow.hpp) to call both routes on the same pair.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "../../src/contact/narrow.hpp"

using namespace sinew;
using namespace sinew::contact;
using namespace sinew::contact::detail;

namespace {

Posed posed(Shape s, const Vector3& size, const SE3& X) {
  Posed p;
  p.shape = s, p.size = size, p.R = X.rotation, p.p = X.translation;
  return p;
}

double deepest(const Manifold& m) {
  double d = -1e300;
  for (int k = 0; k < m.n; ++k) d = std::max(d, m.depth[k]);
  return d;
}

}  // namespace

TEST(CollisionCross, AnalyticPairsAgreeWithGjkEpaOnRandomPoses) {
  struct Kind {
    const char* name;
    Shape a, b;
    Vector3 sa, sb;
  };
  const Kind kinds[] = {
      {"sphere-sphere", Shape::Sphere, Shape::Sphere, {0.1, 0, 0}, {0.07, 0, 0}},
      {"sphere-capsule", Shape::Sphere, Shape::Capsule, {0.1, 0, 0}, {0.05, 0.1, 0}},
      {"sphere-box", Shape::Sphere, Shape::Box, {0.08, 0, 0}, {0.1, 0.06, 0.04}},
      {"capsule-capsule", Shape::Capsule, Shape::Capsule, {0.05, 0.12, 0}, {0.04, 0.08, 0}},
      {"box-box", Shape::Box, Shape::Box, {0.1, 0.07, 0.05}, {0.06, 0.09, 0.04}},
  };
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double margin = 0.02;
  for (const Kind& k : kinds) {
    int compared = 0;
    for (int t = 0; t < 500; ++t) {
      const SE3 Xa(SE3::Random(rng).rotation, Vector3::Zero());
      const SE3 Xb(SE3::Random(rng).rotation, 0.2 * Vector3(u(rng), u(rng), u(rng)));
      const Posed a = posed(k.a, k.sa, Xa), b = posed(k.b, k.sb, Xb);
      Manifold ma, mg;
      collide(a, b, margin, ma);
      gjk_epa_pair(a, b, margin, mg);
      // near the margin one route may report a gap the other just misses
      if ((ma.n == 0) != (mg.n == 0)) {
        EXPECT_NEAR(ma.n ? deepest(ma) : deepest(mg), -margin, 1e-6) << k.name << " " << t;
        continue;
      }
      if (ma.n == 0) continue;
      ++compared;
      EXPECT_NEAR(deepest(ma), deepest(mg), 1e-6) << k.name << " " << t;
      EXPECT_GT(ma.normal.dot(mg.normal), 1.0 - 1e-6) << k.name << " " << t;
      // swapping the pair flips the normal
      Manifold ms;
      collide(b, a, margin, ms);
      EXPECT_NEAR(deepest(ms), deepest(ma), 1e-12) << k.name;
      EXPECT_LT((ms.normal + ma.normal).norm(), 1e-9) << k.name;
    }
    EXPECT_GT(compared, 100) << k.name;
  }
}

TEST(CollisionCross, EveryPairIsFiniteOnHardPoses) {
  // coincident centres, aligned and deeply overlapping shapes, random poses: every reported point
  // is finite, its normal unit, at most kMaxManifold before reduction
  const std::vector<Vector3> hull = {{0.05, 0, 0}, {-0.05, 0, 0}, {0, 0.05, 0}, {0, -0.05, 0}, {0, 0, 0.05}, {0, 0, -0.05}};
  const std::pair<Shape, Vector3> shapes[] = {{Shape::Sphere, {0.05, 0, 0}},  {Shape::Box, {0.05, 0.05, 0.05}},
                                              {Shape::Capsule, {0.03, 0.05, 0}}, {Shape::Cylinder, {0.04, 0.05, 0}},
                                              {Shape::Convex, {0, 0, 0}},        {Shape::Plane, {0, 0, 0}}};
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int reported = 0;
  for (const auto& [sa, za] : shapes)
    for (const auto& [sb, zb] : shapes) {
      if (sa == Shape::Plane && sb == Shape::Plane) continue;
      for (int t = 0; t < 60; ++t) {
        const bool aligned = t % 3 == 0;
        const SE3 Xa(aligned ? Matrix3(Matrix3::Identity()) : SE3::Random(rng).rotation, Vector3::Zero());
        const SE3 Xb(aligned ? Matrix3(Matrix3::Identity()) : SE3::Random(rng).rotation, t < 6 ? Vector3(Vector3::Zero()) : Vector3(0.06 * Vector3(u(rng), u(rng), u(rng))));
        Posed a = posed(sa, za, Xa), b = posed(sb, zb, Xb);
        a.vertices = b.vertices = &hull;
        Manifold m;
        collide(a, b, 0.01, m);
        reported += m.n > 0 ? 1 : 0;
        EXPECT_LE(m.n, kMaxManifold);
        if (m.n > 0) {
          EXPECT_NEAR(m.normal.norm(), 1.0, 1e-9) << shape_name(sa) << "-" << shape_name(sb) << " " << t;
        }
        for (int k = 0; k < m.n; ++k) {
          EXPECT_TRUE(m.pos[k].allFinite()) << shape_name(sa) << "-" << shape_name(sb) << " " << t;
          EXPECT_TRUE(std::isfinite(m.depth[k])) << shape_name(sa) << "-" << shape_name(sb) << " " << t;
        }
      }
    }
  EXPECT_GT(reported, 1000);
}
