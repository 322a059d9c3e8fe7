// SPDX-License-Identifier: BSD-3-Clause
// A 2-link planar arm against the Lagrange-Euler equations written out by hand
// (Spong, Hutchinson, Vidyasagar, "Robot Modeling and Control", 2006, section 7.4.1):
//   M11 = I1 + I2 + m1 lc1^2 + m2 (l1^2 + lc2^2 + 2 l1 lc2 cos q2)
//   M12 = I2 + m2 (lc2^2 + l1 lc2 cos q2),   M22 = I2 + m2 lc2^2
//   C v = [hh (2 qd1 qd2 + qd2^2); -hh qd1^2],  hh = -m2 l1 lc2 sin q2
//   G   = dU/dq, U = m1 g z1 + m2 g z2 with the heights of the centres of mass z1, z2. The joints
//         turn about +y, which takes x to -z, so z1 = -lc1 sin q1 and z2 = -(l1 sin q1 + lc2 sin q12).
#include <gtest/gtest.h>

#include <cmath>

#include "sinew/dynamics/aba.hpp"
#include "sinew/dynamics/coriolis.hpp"
#include "sinew/dynamics/crba.hpp"
#include "sinew/dynamics/energy.hpp"
#include "sinew/dynamics/rnea.hpp"
#include "sinew/model/urdf.hpp"

using namespace sinew;

namespace {

constexpr double m1 = 1.7, m2 = 0.9, l1 = 0.6, lc1 = 0.25, lc2 = 0.3, I1 = 0.05, I2 = 0.02, g0 = 9.81;

std::string arm_urdf() {
  auto link = [](const char* name, double m, double lc, double I) {
    return std::string("<link name=\"") + name + "\"><inertial><origin xyz=\"" + std::to_string(lc) +
           " 0 0\"/><mass value=\"" + std::to_string(m) + "\"/><inertia ixx=\"0.001\" iyy=\"" + std::to_string(I) +
           "\" izz=\"" + std::to_string(I) + "\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>";
  };
  return std::string("<robot name=\"arm2\"><link name=\"base\"/>") + link("l1", m1, lc1, I1) + link("l2", m2, lc2, I2) +
         "<joint name=\"j1\" type=\"continuous\"><parent link=\"base\"/><child link=\"l1\"/><axis xyz=\"0 1 0\"/></joint>"
         "<joint name=\"j2\" type=\"continuous\"><parent link=\"l1\"/><child link=\"l2\"/><origin xyz=\"" +
         std::to_string(l1) + " 0 0\"/><axis xyz=\"0 1 0\"/></joint></robot>";
}

TEST(PlanarArm, MatchesLagrangeEuler) {
  const Model model = load_urdf_string(arm_urdf());
  Data d(model);
  ASSERT_EQ(model.nv, 2);
  for (double q1 : {-2.0, -0.3, 0.0, 0.7, 2.5}) {
    for (double q2 : {-1.2, 0.0, 0.4, 3.0}) {
      const Eigen::Vector2d q(q1, q2), v(0.8, -1.3), zero(0, 0);
      const double c2 = std::cos(q2), s2 = std::sin(q2);
      Eigen::Matrix2d M;
      M(0, 0) = I1 + I2 + m1 * lc1 * lc1 + m2 * (l1 * l1 + lc2 * lc2 + 2 * l1 * lc2 * c2);
      M(0, 1) = M(1, 0) = I2 + m2 * (lc2 * lc2 + l1 * lc2 * c2);
      M(1, 1) = I2 + m2 * lc2 * lc2;
      const double hh = -m2 * l1 * lc2 * s2;
      const Eigen::Vector2d Cv(hh * (2 * v[0] * v[1] + v[1] * v[1]), -hh * v[0] * v[0]);
      // Rotation about +y takes x to -z: link heights z1 = -lc1 sin q1, z2 = -(l1 sin q1 + lc2 sin q12),
      // U = m g z, so G = dU/dq.
      const double c1 = std::cos(q1), c12 = std::cos(q1 + q2);
      const Eigen::Vector2d G(-g0 * (m1 * lc1 * c1 + m2 * (l1 * c1 + lc2 * c12)), -g0 * m2 * lc2 * c12);
      EXPECT_TRUE(crba(model, d, q).isApprox(M, 1e-12)) << crba(model, d, q);
      EXPECT_TRUE(generalized_gravity(model, d, q).isApprox(G, 1e-12));
      EXPECT_LT((nonlinear_effects(model, d, q, v) - G - Cv).norm(), 1e-12);
      EXPECT_LT((coriolis_matrix(model, d, q, v) * v - Cv).norm(), 1e-12);
      // Christoffel C for this arm: [[hh qd2, hh (qd1 + qd2)], [-hh qd1, 0]]; ours satisfies the same skew property.
      const Eigen::Vector2d a(0.4, -0.9);
      const Eigen::Vector2d tau = M * a + Cv + G;
      EXPECT_TRUE(rnea(model, d, q, v, a).isApprox(tau, 1e-12));
      EXPECT_TRUE(aba(model, d, q, v, tau).isApprox(a, 1e-10));
      const double U = -g0 * (m1 * lc1 * std::sin(q1) + m2 * (l1 * std::sin(q1) + lc2 * std::sin(q1 + q2)));
      EXPECT_NEAR(potential_energy(model, d, q), U, 1e-12);
      EXPECT_NEAR(kinetic_energy(model, d, q, v), 0.5 * v.dot(M * v), 1e-12);
    }
  }
}

}  // namespace
