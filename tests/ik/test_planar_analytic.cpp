// SPDX-License-Identifier: BSD-3-Clause
// Closed-form planar 2R / 3R IK: detection from the geometry, every solution reproduces the
// target by FK, the original configuration is among the solutions, limits filter, others refused.
#include <gtest/gtest.h>

#include <cmath>

#include "sinew/ik/planar_analytic.hpp"
#include "sinew/kinematics/forward.hpp"
#include "sinew/model/urdf.hpp"
#include "sinew/spatial/se3_lie.hpp"
#include "sinew/spatial/so3.hpp"

using namespace sinew;

namespace {

// Joints about -y and +y (mixed signs), links along x and z in the x-z plane, a tilted base.
std::string planar_urdf(int dof, double limit) {
  auto link = [](const std::string& n) {
    return "<link name=\"" + n + "\"><inertial><mass value=\"1\"/><inertia ixx=\"0.01\" iyy=\"0.01\" izz=\"0.01\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>";
  };
  auto joint = [&](int k, const std::string& parent, const std::string& child, const char* xyz, const char* axis) {
    return "<joint name=\"j" + std::to_string(k) + "\" type=\"revolute\"><parent link=\"" + parent + "\"/><child link=\"" + child +
           "\"/><origin xyz=\"" + xyz + "\"/><axis xyz=\"" + axis + "\"/><limit lower=\"" + std::to_string(-limit) +
           "\" upper=\"" + std::to_string(limit) + "\" effort=\"1\" velocity=\"1\"/></joint>";
  };
  std::string s = "<robot name=\"planar\"><link name=\"world\"/>" + link("base") + link("a") + link("b") + (dof == 3 ? link("c") : std::string()) + link("tip") +
                  "<joint name=\"fix\" type=\"fixed\"><parent link=\"world\"/><child link=\"base\"/><origin xyz=\"0.1 0.2 0.3\" rpy=\"0.3 0 0.5\"/></joint>" +
                  joint(1, "base", "a", "0 0 0.1", "0 -1 0") + joint(2, "a", "b", "0.4 0 0", "0 1 0");
  if (dof == 3) s += joint(3, "b", "c", "0.1 0 0.3", "0 1 0") + "<joint name=\"t\" type=\"fixed\"><parent link=\"c\"/><child link=\"tip\"/><origin xyz=\"0.15 0 0\"/></joint>";
  else s += "<joint name=\"t\" type=\"fixed\"><parent link=\"b\"/><child link=\"tip\"/><origin xyz=\"0.25 0 0.05\"/></joint>";
  return s + "</robot>";
}

SE3 fk(const Model& m, const VectorX& q, int f) {
  Data d(m);
  forward_kinematics(m, d, q);
  return update_frame_placement(m, d, f);
}

void round_trips(int dof) {
  const Model m = load_urdf_string(planar_urdf(dof, 2 * M_PI));
  const int tip = m.frame_id("tip");
  const auto arm = detect_planar_arm(m, tip);
  ASSERT_TRUE(arm.has_value());
  EXPECT_EQ(arm->dof, dof);
  std::uint64_t seed = 5;
  for (int s = 0; s < 200; ++s) {
    VectorX q(m.nq);
    for (int k = 0; k < m.nq; ++k) q[k] = M_PI * (2 * uniform01(seed) - 1);
    const SE3 target = fk(m, q, tip);
    const PlanarSolutions sol = planar_ik(m, *arm, target, VectorX::Zero(m.nq));
    ASSERT_GE(sol.count, 1) << s;
    bool found = false;
    for (int k = 0; k < sol.count; ++k) {
      const SE3 got = fk(m, sol.q[k], tip);
      EXPECT_LT((got.translation - target.translation).norm(), 1e-9) << s;
      if (dof == 3) {
        EXPECT_LT(log3(target.rotation.transpose() * got.rotation).norm(), 1e-9) << s;
      }
      VectorX dq(m.nv);
      difference(m, q, sol.q[k], dq);
      for (int j = 0; j < m.nq; ++j) dq[j] = std::remainder(dq[j], 2 * M_PI);
      found = found || dq.norm() < 1e-7;
    }
    EXPECT_TRUE(found) << "the original configuration is one of the solutions (sample " << s << ")";
  }
}

TEST(PlanarAnalytic, TwoR) { round_trips(2); }
TEST(PlanarAnalytic, ThreeR) { round_trips(3); }

TEST(PlanarAnalytic, LimitsUnreachableAndOtherArms) {
  const Model m = load_urdf_string(planar_urdf(2, 0.5));
  const int tip = m.frame_id("tip");
  const auto arm = detect_planar_arm(m, tip);
  ASSERT_TRUE(arm.has_value());
  VectorX q(2);
  q << 0.3, -0.4;
  const PlanarSolutions sol = planar_ik(m, *arm, fk(m, q, tip), VectorX::Zero(2));
  ASSERT_EQ(sol.count, 1);  // the mirrored elbow needs joint angles beyond 0.5 rad
  EXPECT_LT((sol.q[0] - q).norm(), 1e-9);
  SE3 far = fk(m, q, tip);
  far.translation = arm->plane.act(Vector3(5, 0, 0));
  EXPECT_EQ(planar_ik(m, *arm, far, VectorX::Zero(2)).count, 0);
  SE3 off = fk(m, q, tip);
  off.translation += arm->plane.rotation.col(2) * 0.01;  // off the plane
  EXPECT_EQ(planar_ik(m, *arm, off, VectorX::Zero(2)).count, 0);
  const Model ur5 = load_urdf(std::string(SINEW_MODELS_DIR) + "/ur5_robot.urdf");
  EXPECT_FALSE(detect_planar_arm(ur5, ur5.frame_id("tool0")).has_value());
}

}  // namespace
