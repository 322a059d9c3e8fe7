// SPDX-License-Identifier: BSD-3-Clause
// Friction cones: pyramid generators and facets, inscribed and circumscribed fits against the exact
// cone, the cone projection against its defining properties, and the contact wrench cone against
// wrenches of forces applied at points of the rectangle.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sinew/contact/friction_cone.hpp"
#include "sinew/error.hpp"

using namespace sinew;
using namespace sinew::contact;

TEST(contact_friction_cone, FacetsAreUnitAndOrthogonalToTheirGenerators) {
  for (const int k : {4, 8, 16})
    for (const PyramidFit fit : {PyramidFit::Inscribed, PyramidFit::Circumscribed}) {
      const double mu = 0.7;
      const FrictionPyramid p = friction_pyramid(mu, k, fit);
      for (int i = 0; i < k; ++i) {
        const Vector3& a = p.facet_normals[static_cast<std::size_t>(i)];
        EXPECT_NEAR(a.norm(), 1.0, 1e-14);
        EXPECT_NEAR(a.dot(p.generators[static_cast<std::size_t>(i)]), 0.0, 1e-14);
        EXPECT_NEAR(a.dot(p.generators[static_cast<std::size_t>((i + 1) % k)]), 0.0, 1e-14);
        EXPECT_GT(a.dot(Vector3::UnitX()), 0.0);  // inward: the normal axis is inside
        // every generator is on every facet's inner side
        for (int j = 0; j < k; ++j) EXPECT_GE(a.dot(p.generators[static_cast<std::size_t>(j)]), -1e-14);
        const Vector3& g = p.generators[static_cast<std::size_t>(i)];
        const double slope = std::hypot(g.y(), g.z()) / g.x();
        EXPECT_NEAR(slope, fit == PyramidFit::Inscribed ? mu : mu / std::cos(M_PI / k), 1e-14);
      }
      EXPECT_NEAR(p.inscribed_mu, fit == PyramidFit::Inscribed ? mu * std::cos(M_PI / k) : mu, 1e-14);
    }
  EXPECT_NEAR(inscribed_friction(1.0, 4), 1.0 / std::sqrt(2.0), 1e-15);
  // MuJoCo's 4-sided pyramid: edges along +-t1, +-t2
  const FrictionPyramid p4 = friction_pyramid(0.5, 4);
  EXPECT_LT((p4.generators[0] - Vector3(1, 0.5, 0)).norm(), 1e-15);
  EXPECT_LT((p4.generators[1] - Vector3(1, 0, 0.5)).norm(), 1e-15);
  EXPECT_THROW(friction_pyramid(0.5, 6), ArgumentError);
  EXPECT_THROW(friction_pyramid(-0.1, 4), ArgumentError);
}

TEST(contact_friction_cone, InscribedInsideTheConeCircumscribedAroundIt) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double mu = 0.6;
  for (const int k : {4, 8, 16}) {
    const FrictionPyramid in = friction_pyramid(mu, k, PyramidFit::Inscribed);
    const FrictionPyramid out = friction_pyramid(mu, k, PyramidFit::Circumscribed);
    int inside_in = 0, inside_cone = 0;
    for (int t = 0; t < 20000; ++t) {
      const Vector3 f(std::abs(u(rng)), u(rng), u(rng));
      if (in.contains(f)) {
        ++inside_in;
        EXPECT_TRUE(in_friction_cone(f, mu, 1e-12));
      }
      if (in_friction_cone(f, mu)) {
        ++inside_cone;
        EXPECT_TRUE(out.contains(f, 1e-12));
      }
      // the inscribed factor: the cone of mu cos(pi/k) is inside the inscribed pyramid
      if (in_friction_cone(f, inscribed_friction(mu, k))) {
        EXPECT_TRUE(in.contains(f, 1e-12));
      }
    }
    EXPECT_GT(inside_in, 1000);
    EXPECT_GT(inside_cone, inside_in);
    // tight: the middle of a facet of the inscribed pyramid is at slope mu cos(pi/k)
    const Vector3 mid = 0.5 * (in.generators[0] + in.generators[1]);
    EXPECT_NEAR(std::hypot(mid.y(), mid.z()) / mid.x(), inscribed_friction(mu, k), 1e-14);
    EXPECT_NEAR(in.facet_normals[0].dot(mid), 0.0, 1e-14);
  }
}

TEST(contact_friction_cone, ProjectionIsTheNearestPointOfTheCone) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double mu = 0.8;
  for (int t = 0; t < 2000; ++t) {
    const Vector3 f(u(rng), u(rng), u(rng));
    const Vector3 p = project_friction_cone(f, mu);
    EXPECT_TRUE(in_friction_cone(p, mu, 1e-12));
    // the projection of a closed convex cone: p . (f - p) = 0 and (f - p) in the polar cone
    // (its dot with every cone point is <= 0); sampled on cone points
    EXPECT_NEAR(p.dot(f - p), 0.0, 1e-12);
    for (int s = 0; s < 10; ++s) {
      const double th = u(rng) * M_PI;
      const Vector3 q(1.0, mu * std::cos(th), mu * std::sin(th));
      EXPECT_LE((f - p).dot(q), 1e-12);
    }
    if (in_friction_cone(f, mu)) {
      EXPECT_LT((p - f).norm(), 1e-15);
    }
  }
  EXPECT_LT(project_friction_cone(Vector3(-1, 0.1, 0), 0.5).norm(), 1e-15);  // polar cone: to 0
  EXPECT_LT((project_friction_cone(Vector3(0, 1, 0), 1.0) - Vector3(0.5, 0.5, 0)).norm(), 1e-15);
}

namespace {
// wrench [f; tau] at the rectangle centre of forces f_i at points p_i (z = 0)
Eigen::Matrix<double, 6, 1> wrench_of(const std::vector<std::pair<Vector3, Vector3>>& fp) {
  Eigen::Matrix<double, 6, 1> w = Eigen::Matrix<double, 6, 1>::Zero();
  for (const auto& [f, p] : fp) w.head<3>() += f, w.tail<3>() += p.cross(f);
  return w;
}
}  // namespace

TEST(contact_friction_cone, WrenchConeHoldsForForcesInsideTheRectangle) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double X = 0.1, Y = 0.05, mu = 0.7;
  const WrenchConeMatrix U = contact_wrench_cone(X, Y, mu);
  for (int t = 0; t < 5000; ++t) {
    std::vector<std::pair<Vector3, Vector3>> fp;
    for (int k = 0; k < 5; ++k) {  // forces in the friction box at points inside the rectangle
      const double fz = std::abs(u(rng));
      fp.push_back({Vector3(mu * fz * u(rng), mu * fz * u(rng), fz), Vector3(X * u(rng), Y * u(rng), 0)});
    }
    EXPECT_LE((U * wrench_of(fp)).maxCoeff(), 1e-12) << t;
  }
  // each bound is reached: forces at corners with the largest yaw torque, CoP on an edge
  const double fz = 1.0;
  std::vector<std::pair<Vector3, Vector3>> yaw;
  for (const double sx : {1.0, -1.0})
    for (const double sy : {1.0, -1.0})  // tangential force maximising x f_y - y f_x at each corner
      yaw.push_back({Vector3(-sy * mu * fz / 4, sx * mu * fz / 4, fz / 4), Vector3(sx * X, sy * Y, 0)});
  const auto wy = wrench_of(yaw);
  EXPECT_NEAR(wy[5], mu * (X + Y) * fz, 1e-15);
  EXPECT_NEAR((U * wy).maxCoeff(), 0.0, 1e-12);
  // a force at a point outside the rectangle (or with too much friction) violates the cone
  EXPECT_GT((U * wrench_of({{Vector3(0, 0, 1), Vector3(1.01 * X, 0, 0)}})).maxCoeff(), 0.0);
  EXPECT_GT((U * wrench_of({{Vector3(0, 0, 1), Vector3(0, -1.01 * Y, 0)}})).maxCoeff(), 0.0);
  EXPECT_LE((U * wrench_of({{Vector3(0, 0, 1), Vector3(0.99 * X, -0.99 * Y, 0)}})).maxCoeff(), 0.0);
  EXPECT_GT((U * wrench_of({{Vector3(1.01 * mu, 0, 1), Vector3::Zero()}})).maxCoeff(), 0.0);
  // a wrench with more yaw than the corners can give
  auto wmore = wy;
  wmore[5] *= 1.01;
  EXPECT_GT((U * wmore).maxCoeff(), 0.0);
  EXPECT_THROW(contact_wrench_cone(0.0, 0.1, 0.5), ArgumentError);
}

TEST(contact_friction_cone, WrenchConeRowsAreFacetsOfTheCornerForceCone) {
  // the cone of corner forces is generated by the 16 wrenches (4 corners x 4 edges of the friction
  // box); every row of U holds on all of them and is tight on at least 3: a supporting facet, so
  // U is not looser than the set it describes
  const double X = 0.08, Y = 0.12, mu = 0.4;
  const WrenchConeMatrix U = contact_wrench_cone(X, Y, mu);
  int tight = 0;
  for (int r = 0; r < 16; ++r) {  // every row is tight (= 0) on at least 3 generators: a true facet
    int on = 0;
    for (const double sx : {1.0, -1.0})
      for (const double sy : {1.0, -1.0})
        for (const double gx : {1.0, -1.0})
          for (const double gy : {1.0, -1.0}) {
            const auto w = wrench_of({{Vector3(gx * mu, gy * mu, 1), Vector3(sx * X, sy * Y, 0)}});
            const double v = U.row(r).dot(w);
            EXPECT_LE(v, 1e-12);
            on += std::abs(v) < 1e-12 ? 1 : 0;
          }
    tight += on >= 3 ? 1 : 0;
  }
  EXPECT_EQ(tight, 16);
}
