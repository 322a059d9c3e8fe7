// SPDX-License-Identifier: BSD-3-Clause
// DH (standard and modified), PoE and URDF descriptions of the same robot (UR5) agree.
#include <gtest/gtest.h>

#include <numbers>

#include "sinew/error.hpp"
#include "sinew/kinematics/forward.hpp"
#include "sinew/kinematics/screws.hpp"
#include "sinew/model/dh.hpp"
#include "sinew/model/urdf.hpp"
#include "sinew/spatial/se3_lie.hpp"

using namespace sinew;
constexpr double pi = std::numbers::pi;

namespace {
// UR5 standard DH table (Universal Robots' published parameters).
const double d[6] = {0.089159, 0, 0, 0.10915, 0.09465, 0.0823};
const double a[6] = {0, -0.425, -0.39225, 0, 0, 0};
const double alpha[6] = {pi / 2, 0, 0, pi / 2, -pi / 2, 0};

Model ur5_dh_standard() {
  std::vector<DHRow> rows(6);
  for (int i = 0; i < 6; ++i) {
    rows[i].a = a[i];
    rows[i].alpha = alpha[i];
    rows[i].d = d[i];
  }
  return build_dh(rows, DHConvention::Standard, "ur5_dh");
}

Model ur5_dh_modified() {
  // Craig's row i holds a_{i-1}, alpha_{i-1}, d_i, theta_i
  std::vector<DHRow> rows(6);
  for (int i = 0; i < 6; ++i) {
    rows[i].a = i ? a[i - 1] : 0.0;
    rows[i].alpha = i ? alpha[i - 1] : 0.0;
    rows[i].d = d[i];
  }
  return build_dh(rows, DHConvention::Modified, "ur5_mdh", SE3::Identity());
}

SE3 fk_frame(const Model& m, const VectorX& q, const std::string& frame) {
  Data data(m);
  forward_kinematics(m, data, q);
  return update_frame_placement(m, data, m.frame_id(frame));
}

VectorX random_q(int n, std::uint64_t seed) {
  VectorX q(n);
  for (int i = 0; i < n; ++i) q[i] = -pi + 2 * pi * uniform01(seed);
  return q;
}
}  // namespace

TEST(DH, StandardMatchesClosedFormProduct) {
  // the model reproduces prod_i Rz(q_i) Tz(d_i) Tx(a_i) Rx(alpha_i), multiplied out by hand here
  const Model m = ur5_dh_standard();
  for (std::uint64_t s = 0; s < 50; ++s) {
    const VectorX q = random_q(6, s);
    Matrix4 T = Matrix4::Identity();
    for (int i = 0; i < 6; ++i) {
      const double ct = std::cos(q[i]), st = std::sin(q[i]), ca = std::cos(alpha[i]), sa = std::sin(alpha[i]);
      Matrix4 A;
      A << ct, -st * ca, st * sa, a[i] * ct, st, ct * ca, -ct * sa, a[i] * st, 0, sa, ca, d[i], 0, 0, 0, 1;
      T = T * A;
    }
    EXPECT_LT((fk_frame(m, q, "flange").homogeneous() - T).norm(), 1e-13);
  }
}

TEST(DH, ModifiedAgreesWithStandard) {
  const Model s = ur5_dh_standard(), md = ur5_dh_modified();
  for (std::uint64_t k = 0; k < 100; ++k) {
    const VectorX q = random_q(6, k);
    EXPECT_TRUE(fk_frame(s, q, "flange").isApprox(fk_frame(md, q, "flange"), 1e-13));
  }
}

TEST(DH, AgreesWithUrdfUpToConstantBaseAndTool) {
  // ur_description's "base" frame is the DH base and "tool0" the DH flange, up to one constant tool
  // rotation; both are found at q = 0 and must then hold for every q.
  const Model urdf = load_urdf(std::string(SINEW_MODELS_DIR) + "/ur5_robot.urdf");
  const Model dh = ur5_dh_standard();
  auto urdf_pose = [&](const VectorX& q) { return fk_frame(urdf, q, "base").actInv(fk_frame(urdf, q, "tool0")); };
  const SE3 T = fk_frame(dh, VectorX::Zero(6), "flange").actInv(urdf_pose(VectorX::Zero(6)));
  // The URDF writes pi/2 as 1.570796325 (9 digits), so agreement is to ~1e-9, not to rounding.
  EXPECT_LT(T.translation.norm(), 1e-9);  // the tool offset is a pure rotation
  for (std::uint64_t k = 0; k < 200; ++k) {
    const VectorX q = random_q(6, k);
    EXPECT_TRUE(urdf_pose(q).isApprox(fk_frame(dh, q, "flange") * T, 1e-8)) << k;
  }
}

TEST(PoE, RoundTripThroughUrdfAndDh) {
  const Model urdf = load_urdf(std::string(SINEW_MODELS_DIR) + "/ur5_robot.urdf");
  const Model dh = ur5_dh_standard();
  for (const Model* src : {&urdf, &dh}) {
    const std::string frame = src == &urdf ? "tool0" : "flange";
    const PoEChain chain = poe_from_model(*src, src->frame_id(frame));
    ASSERT_EQ(chain.screws.size(), 6u);
    const Model poe = build_poe(chain);
    for (std::uint64_t k = 0; k < 100; ++k) {
      const VectorX q = random_q(6, k);
      // T(q) = exp(S1 q1) ... exp(S6 q6) M, multiplied directly
      SE3 T;
      for (int i = 0; i < 6; ++i) T = T * exp6(Motion(chain.screws[i]) * q[i]);
      T = T * chain.home;
      EXPECT_TRUE(T.isApprox(fk_frame(*src, q, frame), 1e-12));
      EXPECT_TRUE(fk_frame(poe, q, "ee").isApprox(T, 1e-12));
    }
  }
}

TEST(PoE, BodyScrews) {
  const Model dh = ur5_dh_standard();
  const PoEChain space = poe_from_model(dh, dh.frame_id("flange"));
  std::vector<Vector6> body;
  const Matrix6 AdInv = space.home.inverse().action_matrix();
  for (const Vector6& S : space.screws) body.push_back(AdInv * S);
  const PoEChain back = poe_from_body_screws(body, space.home);
  const VectorX q = random_q(6, 3);
  SE3 Tb = space.home;
  for (int i = 0; i < 6; ++i) Tb = Tb * exp6(Motion(body[i]) * q[i]);
  EXPECT_TRUE(Tb.isApprox(fk_frame(build_poe(back), q, "ee"), 1e-12));
}

TEST(PoE, BadScrewsAreRefused) {
  PoEChain c;
  c.screws.push_back((Vector6() << 0, 0, 0, 0, 0, 2).finished());  // not unit
  EXPECT_THROW(build_poe(c), ModelError);
  c.screws[0] << 1, 0, 0, 1, 0, 0;  // pitch
  EXPECT_THROW(build_poe(c), ModelError);
}

TEST(DH, BadRowsAreRefused) {
  std::vector<DHRow> rows(1);
  rows[0].a = std::nan("");
  EXPECT_THROW(build_dh(rows, DHConvention::Standard), ModelError);
}
