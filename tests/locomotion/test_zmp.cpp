// SPDX-License-Identifier: BSD-3-Clause
// The ZMP three ways on TALOS (from the motion through the centroidal dynamics, from the contact
// wrenches the whole-body controller computes for that motion, and the controller's own centre of
// pressure), the cart-table closed form, and the support polygon against hand-computed figures.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "alloc_counter.hpp"
#include "sinew/kinematics/center_of_mass.hpp"
#include "sinew/kinematics/forward.hpp"
#include "sinew/locomotion/zmp.hpp"
#include "sinew/model/configuration.hpp"
#include "sinew/model/srdf.hpp"
#include "sinew/model/urdf.hpp"
#include "sinew/wbc/controller.hpp"

namespace sinew::locomotion {
namespace {

const std::string kTalos = std::string(SINEW_MODELS_DIR) + "/talos_reduced.urdf";
const std::string kTalosSrdf = std::string(SINEW_MODELS_DIR) + "/talos_reduced.srdf";
using Vector2 = Eigen::Vector2d;

Model talos() {
  UrdfOptions o;
  o.free_flyer = true;
  return load_urdf(kTalos, o);
}

TEST(Zmp, StaticRobotHasItsZmpUnderTheCom) {
  const Model m = talos();
  Data d(m);
  const VectorX q = srdf_configuration(m, kTalosSrdf, "half_sitting");
  const VectorX z = VectorX::Zero(m.nv);
  Vector3 p;
  ASSERT_TRUE(multibody_zmp(m, d, q, z, z, 0.0, p));
  const Vector3 c = center_of_mass(m, d, q);
  EXPECT_NEAR(p.x(), c.x(), 1e-12);
  EXPECT_NEAR(p.y(), c.y(), 1e-12);
  EXPECT_EQ(p.z(), 0.0);
}

TEST(Zmp, CartTableClosedForm) {
  // a point mass: p = c - (c_z - z0) c'' / (c_z'' + g)
  const Vector3 c(0.1, -0.2, 0.8), a(1.5, -0.7, 0.4);
  Vector3 p;
  ASSERT_TRUE(zmp_from_momentum_rate(c, 30.0 * a, Vector3::Zero(), 30.0, Vector3(0, 0, -9.81), 0.05, p));
  EXPECT_NEAR(p.x(), c.x() - 0.75 * a.x() / (a.z() + 9.81), 1e-14);
  EXPECT_NEAR(p.y(), c.y() - 0.75 * a.y() / (a.z() + 9.81), 1e-14);
  // falling freely: no ZMP
  EXPECT_FALSE(zmp_from_momentum_rate(c, 30.0 * Vector3(0, 0, -9.81), Vector3::Zero(), 30.0, Vector3(0, 0, -9.81), 0.0, p));
}

TEST(Zmp, MotionZmpEqualsTheContactWrenchesZmp) {
  // The controller returns a motion qdd and the contact wrenches that produce it: the ZMP of the
  // motion (centroidal dynamics) and the ZMP of the wrenches must be the same point.
  const Model m = talos();
  const VectorX q = srdf_configuration(m, kTalosSrdf, "half_sitting");
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 5; ++trial) {
    wbc::Controller c(m);
    int k[2];
    const char* soles[2] = {"left_sole_link", "right_sole_link"};
    for (int i = 0; i < 2; ++i) {
      k[i] = c.add_contact(wbc::surface_contact(m, soles[i], 0.1, 0.065, 0.3, 5.0));
      c.activate_contact(k[i], q);
    }
    Data d(m);
    wbc::Task com = wbc::com_task(30.0, 11.0, 1.0);
    com.com_ref = center_of_mass(m, d, q) + 0.02 * Vector3(u(rng), u(rng), 0.5 * u(rng));
    c.add_task(com);
    wbc::Task post = wbc::posture_task(m, 30.0, 11.0, 1e-2);
    post.q_ref = q;
    c.add_task(post);
    VectorX v = VectorX::Zero(m.nv);
    for (int i = 6; i < m.nv; ++i) v[i] = 0.1 * u(rng);
    ASSERT_EQ(c.compute(q, v), wbc::Status::Optimal);
    Vector3 p_motion, p_wrench, p_ctrl;
    ASSERT_TRUE(multibody_zmp(m, d, q, v, c.qdd(), 0.0, p_motion));
    Vector3 origin[2];
    Vector6 w[2];
    forward_kinematics(m, d, q);
    for (int i = 0; i < 2; ++i) {
      origin[i] = update_frame_placement(m, d, m.frame_id(soles[i])).translation;
      w[i] = c.world_wrench(k[i]);
    }
    ASSERT_TRUE(zmp_from_wrenches(origin, w, 2, 0.0, p_wrench));
    ASSERT_TRUE(c.zmp(p_ctrl));
    EXPECT_LT((p_motion - p_wrench).head<2>().norm(), 1e-6) << trial;
    EXPECT_LT((p_ctrl - p_wrench).head<2>().norm(), 1e-6) << trial;
    EXPECT_GT((p_motion.head<2>() - center_of_mass(m, d, q).head<2>()).norm(), 1e-4) << "the motion must move the ZMP";
  }
}

TEST(Zmp, PointForcesAboveThePlaneUseTheirMoments) {
  // one vertical force at (0.1, 0.2, 0.3): ZMP right under it; add a horizontal force at height
  // 0.3 and the ZMP moves by -0.3 f_x / f_z.
  const Vector3 r[2] = {Vector3(0.1, 0.2, 0.3), Vector3(0.1, 0.2, 0.3)};
  const Vector3 f[2] = {Vector3(0, 0, 100), Vector3(10, -5, 0)};
  Vector3 p;
  ASSERT_TRUE(zmp_from_contact_forces(r, f, 1, 0.0, p));
  EXPECT_NEAR(p.x(), 0.1, 1e-15);
  EXPECT_NEAR(p.y(), 0.2, 1e-15);
  ASSERT_TRUE(zmp_from_contact_forces(r, f, 2, 0.0, p));
  EXPECT_NEAR(p.x(), 0.1 - 0.3 * 10 / 100.0, 1e-15);
  EXPECT_NEAR(p.y(), 0.2 + 0.3 * 5 / 100.0, 1e-15);
  // the same as a wrench at the origin
  const Vector3 o(0, 0, 0);
  Vector6 w;
  w << f[0] + f[1], r[0].cross(f[0] + f[1]);
  Vector3 p2;
  ASSERT_TRUE(zmp_from_wrenches(&o, &w, 1, 0.0, p2));
  EXPECT_LT((p - p2).norm(), 1e-14);
  EXPECT_FALSE(zmp_from_contact_forces(r, f + 1, 1, 0.0, p));  // no vertical force
}

TEST(SupportPolygon, TwoSolesHullMarginAndProjection) {
  SupportPolygon s;
  // two 0.2 x 0.1 soles at y = +-0.1, the left one 0.1 ahead
  s.add_sole(SE3(Matrix3::Identity(), Vector3(0.1, 0.1, 0)), 0.1, 0.05);
  s.add_sole(SE3(Matrix3::Identity(), Vector3(0.0, -0.1, 0)), 0.1, 0.05);
  s.hull();
  ASSERT_EQ(s.size(), 6);
  // area: the 0.3 x 0.3 bounding box minus two triangles of 0.1 x 0.2 / 2
  EXPECT_NEAR(s.area(), 0.09 - 0.02, 1e-14);
  EXPECT_NEAR(s.margin(Vector2(0.1, 0.1)), 0.05, 1e-14);   // left sole's centre: 5 cm from its sides
  // (0.05, 0) is nearest the two slanted edges, at 0.025 / |(0.1, 0.2)|
  EXPECT_NEAR(s.margin(Vector2(0.05, 0.0)), 0.025 / std::sqrt(0.05), 1e-14);
  EXPECT_NEAR(s.margin(Vector2(0.5, 0.1)), -0.3, 1e-14);   // 0.3 in front of the left sole's front edge
  EXPECT_TRUE((s.project(Vector2(0.5, 0.1)) - Vector2(0.2, 0.1)).norm() < 1e-14);
  EXPECT_TRUE((s.project(Vector2(0.05, 0.0)) - Vector2(0.05, 0.0)).norm() == 0.0);
  // a point, a segment
  const Vector2 pt[3] = {Vector2(1, 1), Vector2(1, 1), Vector2(2, 1)};
  s.set_hull(pt, 2);
  EXPECT_EQ(s.size(), 1);
  EXPECT_NEAR(s.margin(Vector2(1, 2)), -1.0, 1e-15);
  s.set_hull(pt, 3);
  EXPECT_EQ(s.size(), 2);
  EXPECT_NEAR(s.margin(Vector2(1.5, 1)), 0.0, 1e-15);
  EXPECT_NEAR(s.margin(Vector2(1.5, 1.5)), -0.5, 1e-15);
  s.clear();
  EXPECT_EQ(s.margin(Vector2(0, 0)), -std::numeric_limits<double>::infinity());
}

TEST(SupportPolygon, RotatedSoleAndNoAllocation) {
  SupportPolygon s;
  const double a = 0.3;
  const Matrix3 R = Eigen::AngleAxisd(a, Vector3::UnitZ()).toRotationMatrix();
  test::Counter counter;
  s.clear();
  s.add_sole(SE3(R, Vector3(1, 2, 0)), 0.1, 0.05);
  s.hull();
  const double m = s.margin(Vector2(1, 2));
  const long allocs = counter.count();
  EXPECT_EQ(allocs, 0);
  EXPECT_EQ(s.size(), 4);
  EXPECT_NEAR(m, 0.05, 1e-14);
  EXPECT_NEAR(s.area(), 0.02, 1e-14);
  // a point 0.06 along the sole's y axis is 1 cm outside
  EXPECT_NEAR(s.margin(Vector2(1, 2) + 0.06 * R.col(1).head<2>()), -0.01, 1e-14);
}

}  // namespace
}  // namespace sinew::locomotion
