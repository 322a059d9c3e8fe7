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
