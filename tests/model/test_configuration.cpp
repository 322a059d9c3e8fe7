// SPDX-License-Identifier: BSD-3-Clause
// Configuration space: integrate / difference / interpolate are consistent on every joint type.
#include <gtest/gtest.h>

#include <numbers>

#include "sinew/model/builder.hpp"
#include "sinew/model/configuration.hpp"
#include "sinew/spatial/se3_lie.hpp"
#include "sinew/spatial/so3.hpp"

using namespace sinew;

namespace {
// One joint of every type in a chain.
Model all_joints() {
  ModelBuilder b("all");
  JointLimits lim;
  lim.lower = -2;
  lim.upper = 2;
  int f = b.add_joint(0, JointType::FreeFlyer, "ff", SE3::Identity());
  f = b.add_joint(f, JointType::Revolute, "rz", SE3(Matrix3::Identity(), Vector3(0, 0, 1)), Vector3::UnitZ(), lim);
  f = b.add_joint(f, JointType::Revolute, "cont", SE3::Identity(), Vector3(1, 1, 0), {}, true);
  f = b.add_joint(f, JointType::Prismatic, "px", SE3::Identity(), Vector3::UnitX(), lim);
  f = b.add_joint(f, JointType::Spherical, "ball", SE3::Identity());
  f = b.add_joint(f, JointType::Planar, "plane", SE3::Identity());
  return b.build();
}
}  // namespace

TEST(Configuration, SizesAndNeutral) {
  const Model m = all_joints();
  EXPECT_EQ(m.nq, 7 + 1 + 1 + 1 + 4 + 3);
  EXPECT_EQ(m.nv, 6 + 1 + 1 + 1 + 3 + 3);
  EXPECT_EQ(m.joints[2].type, JointType::RevoluteZ);
  EXPECT_EQ(m.joints[3].type, JointType::Revolute);
  EXPECT_EQ(m.joints[4].type, JointType::PrismaticX);
  const VectorX q0 = neutral(m);
  EXPECT_DOUBLE_EQ(q0[6], 1.0);  // free-flyer quaternion w
  EXPECT_DOUBLE_EQ(q0[m.joints[5].idx_q + 3], 1.0);
  EXPECT_TRUE(is_normalized(m, q0));
}

TEST(Configuration, DifferenceInvertsIntegrate) {
  const Model m = all_joints();
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const VectorX q = random_configuration(m, seed);
    ASSERT_TRUE(is_normalized(m, q));
    std::uint64_t s = seed * 7;
    VectorX v(m.nv);
    for (int i = 0; i < m.nv; ++i) v[i] = 2.0 * uniform01(s) - 1.0;
    const VectorX q1 = integrate(m, q, v);
    EXPECT_TRUE(is_normalized(m, q1));
    EXPECT_LT((difference(m, q, q1) - v).norm(), 1e-10) << seed;
    const VectorX q2 = random_configuration(m, seed + 1000);
    // q2 (+) (q (-) q2) lands on q
    EXPECT_LT(difference(m, q, integrate(m, q2, difference(m, q2, q))).norm(), 1e-9);
  }
}

TEST(Configuration, FreeFlyerIntegrateIsBodyFrameExponential) {
  const Model m = all_joints();
  VectorX q = random_configuration(m, 5);
  VectorX v = VectorX::Zero(m.nv);
  v.head<6>() << 0.1, -0.2, 0.3, 0.4, -0.5, 0.6;
  const VectorX q1 = integrate(m, q, v);
  const SE3 M0(from_xyzw(q.segment<4>(3)).toRotationMatrix(), q.head<3>());
  const SE3 M1 = M0 * exp6(Motion(v.head<6>()));
  EXPECT_LT((q1.head<3>() - M1.translation).norm(), 1e-14);
  EXPECT_LT((from_xyzw(q1.segment<4>(3)).toRotationMatrix() - M1.rotation).norm(), 1e-14);
}

TEST(Configuration, ContinuousDifferenceWraps) {
  const Model m = all_joints();
  VectorX q0 = neutral(m), q1 = neutral(m);
  const int i = m.joints[3].idx_q;
  q0[i] = std::numbers::pi - 0.1;
  q1[i] = -std::numbers::pi + 0.1;
  EXPECT_NEAR(difference(m, q0, q1)[m.joints[3].idx_v], 0.2, 1e-12);
  // a bounded revolute does not wrap
  q0[m.joints[2].idx_q] = 1.5;
  q1[m.joints[2].idx_q] = -1.5;
  EXPECT_NEAR(difference(m, q0, q1)[m.joints[2].idx_v], -3.0, 1e-15);
}

TEST(Configuration, InterpolateEndsAndMidpoint) {
  const Model m = all_joints();
  const VectorX a = random_configuration(m, 11), b = random_configuration(m, 12);
  EXPECT_LT(difference(m, a, interpolate(m, a, b, 0.0)).norm(), 1e-12);
  EXPECT_LT(difference(m, b, interpolate(m, a, b, 1.0)).norm(), 1e-9);
  const VectorX mid = interpolate(m, a, b, 0.5);
  EXPECT_LT((difference(m, a, mid) - 0.5 * difference(m, a, b)).norm(), 1e-9);
}

TEST(Configuration, RandomRespectsLimits) {
  const Model m = all_joints();
  for (std::uint64_t seed = 0; seed < 100; ++seed) {
    const VectorX q = random_configuration(m, seed);
    for (int i = 0; i < m.nq; ++i) {
      EXPECT_GE(q[i], std::max(m.lower_position_limit[i], -std::numbers::pi) - 1e-12);
      EXPECT_LE(q[i], std::min(m.upper_position_limit[i], std::numbers::pi) + 1e-12);
    }
  }
  // same seed, same configuration
  EXPECT_EQ(random_configuration(m, 3), random_configuration(m, 3));
  EXPECT_NE(random_configuration(m, 3), random_configuration(m, 4));
}

TEST(Configuration, NormalizeAndMimic) {
  const Model m = all_joints();
  VectorX q = neutral(m);
  q.segment<4>(3) << 1, 2, 3, 4;
  EXPECT_FALSE(is_normalized(m, q));
  normalize(m, q);
  EXPECT_TRUE(is_normalized(m, q));
  EXPECT_NEAR(q[3], 1.0 / std::sqrt(30.0), 1e-15);

  ModelBuilder b("mimic");
  int f = b.add_joint(0, JointType::Revolute, "a", SE3::Identity());
  b.add_joint(f, JointType::Revolute, "b", SE3::Identity());
  b.add_mimic("b", "a", -2.0, 0.5);
  const Model mm = b.build();
  VectorX qm(2);
  qm << 0.3, 9.0;
  apply_mimic(mm, qm);
  EXPECT_DOUBLE_EQ(qm[1], -2.0 * 0.3 + 0.5);
}
