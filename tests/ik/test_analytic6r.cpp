// SPDX-License-Identifier: BSD-3-Clause
// Closed-form 6R IK (spherical wrist and UR family): detection from the geometry, every
// solution reproduces the target by FK, 8 solutions at generic poses without limits, the
// original configuration among them, limits filter, singular / unreachable / invalid targets
// give a status, no allocation.
//
// Test robots (synthetic, from published tables):
//  - PUMA 560: Craig 2005, "Introduction to Robotics", Table 3.4 (modified DH), with the lengths
//    of Corke's Robotics Toolbox mdl_puma560 (a2 = 0.4318, a3 = 0.0203, d3 = 0.15005, d4 = 0.4318 m).
//  - ABB IRB 120-like: standard DH from the dimensions of ABB's IRB 120 product specification
//    (290, 270, 70, 302, 72 mm), with the zero-pose offsets -pi/2 (joint 2) and pi (joint 6).
//  - KUKA KR 16-like: standard DH with a shoulder offset (675, 260, 680, 35, 670, 158 mm, the KR 16
//    data sheet), axis 3 antiparallel to axis 2 (alpha_2 = pi) to exercise the axis signs.
//  - UR10: Universal Robots' published DH parameters (d1 0.1273, a2 -0.612, a3 -0.5723,
//    d4 0.163941, d5 0.1157, d6 0.0922 m); UR5 from models/ur5_robot.urdf (base_link to tool0).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "alloc_counter.hpp"
#include "sinew/ik/analytic6r.hpp"
#include "sinew/ik/numerical.hpp"
#include "sinew/kinematics/forward.hpp"
#include "sinew/model/dh.hpp"
#include "sinew/model/urdf.hpp"
#include "sinew/spatial/so3.hpp"

using namespace sinew;

namespace {

DHRow dh(double a, double alpha, double d, double theta) {
  DHRow r;
  r.a = a;
  r.alpha = alpha;
  r.d = d;
  r.theta = theta;
  return r;
}

JointLimits limits(double lim) {
  JointLimits l;
  l.lower = -lim;
  l.upper = lim;
  return l;
}

Model puma560(double lim = INFINITY, double a4 = 0.0) {
  const SE3 tool(exp3(Vector3(0.1, -0.2, 0.3)), Vector3(0.01, 0.02, 0.06));
  std::vector<DHRow> rows = {dh(0, 0, 0, 0),        dh(0, -M_PI / 2, 0, 0),         dh(0.4318, 0, 0.15005, 0),
                             dh(0.0203, -M_PI / 2, 0.4318, 0), dh(a4, M_PI / 2, 0, 0), dh(0, -M_PI / 2, 0, 0)};
  for (auto& r : rows) r.limits = limits(lim);
  return build_dh(rows, DHConvention::Modified, "puma560", tool);
}

Model irb120() {
  std::vector<DHRow> rows = {dh(0, -M_PI / 2, 0.290, 0), dh(0.270, 0, 0, -M_PI / 2), dh(0.070, -M_PI / 2, 0, 0),
                             dh(0, M_PI / 2, 0.302, 0),  dh(0, -M_PI / 2, 0, 0),     dh(0, 0, 0.072, M_PI)};
  return build_dh(rows, DHConvention::Standard, "irb120_like");
}

Model kr16() {
  std::vector<DHRow> rows = {dh(0.260, -M_PI / 2, 0.675, 0), dh(0.680, M_PI, 0, -M_PI / 2), dh(0.035, M_PI / 2, 0, 0),
                             dh(0, M_PI / 2, 0.670, 0),      dh(0, -M_PI / 2, 0, 0),        dh(0, 0, 0.158, 0)};
  return build_dh(rows, DHConvention::Standard, "kr16_like");
}

Model ur10() {
  std::vector<DHRow> rows = {dh(0, M_PI / 2, 0.1273, 0), dh(-0.612, 0, 0, 0),       dh(-0.5723, 0, 0, 0),
                             dh(0, M_PI / 2, 0.163941, 0), dh(0, -M_PI / 2, 0.1157, 0), dh(0, 0, 0.0922, 0)};
  return build_dh(rows, DHConvention::Standard, "ur10");
}

std::string ur5_path() { return std::string(SINEW_MODELS_DIR) + "/ur5_robot.urdf"; }

SE3 fk(const Model& m, const VectorX& q, int f) {
  Data d(m);
  forward_kinematics(m, d, q);
  return update_frame_placement(m, d, f);
}

double pose_error(const SE3& a, const SE3& b) {
  return std::max((a.translation - b.translation).norm(), log3(a.rotation.transpose() * b.rotation).norm());
}

// At least one solution, and every one reaches the target (1e-9).
void expect_all_reach(const Model& m, const Analytic6RArm& arm, const Analytic6RSolutions& sol, const VectorX& seed, int tip,
                      const SE3& target) {
  ASSERT_GE(sol.count, 1);
  VectorX qs = seed;
  for (int i = 0; i < sol.count; ++i) {
    set_chain_configuration(arm, sol.q[i], qs);
    EXPECT_LT(pose_error(fk(m, qs, tip), target), 1e-9) << "solution " << i;
  }
}

bool same_angles(const Vector6& a, const Vector6& b, double tol) {
  for (int k = 0; k < 6; ++k)
    if (std::abs(std::remainder(a[k] - b[k], 2 * M_PI)) > tol) return false;
  return true;
}

// Numerical IK from many random seeds finds no solution that the closed form missed.
void complete(const Model& m, int tip, const Analytic6RArm& arm, const SE3& target, const Analytic6RSolutions& sol,
              std::uint64_t& rng) {
  IkOptions opt;
  opt.tolerance = 1e-10;
  opt.max_iterations = 300;
  opt.random_restarts = false;
  IkSolver solver(m, opt);
  IkTarget t;
  t.frame = tip;
  t.pose = target;
  int converged = 0;
  for (int s = 0; s < 60; ++s) {
    VectorX seed(m.nq);
    for (int k = 0; k < m.nq; ++k) seed[k] = M_PI * (2 * uniform01(rng) - 1);
    const IkResult& r = solver.solve(t, seed);
    if (r.status != IkStatus::Converged) continue;
    ++converged;
    Vector6 qn;
    for (int k = 0; k < 6; ++k) qn[k] = r.q[arm.idx_q[k]];
    bool found = false;
    for (int i = 0; i < sol.count; ++i) found = found || same_angles(sol.q[i], qn, 1e-6);
    EXPECT_TRUE(found) << "numerical IK found a solution the closed form does not list: " << qn.transpose();
  }
  EXPECT_GT(converged, 10);
}

// Random round trips: every solution reaches the target, the original is among them, and with
// `expect_eight` there are 8 (joints without limits, an arm whose both shoulder branches reach
// every point); otherwise some branches may be out of reach, and numerical IK from many seeds
// checks on the first poses that no solution is missing.
void round_trips(const Model& m, int tip, Analytic6RKind kind, bool expect_eight) {
  const auto arm = detect_analytic_6r(m, tip);
  ASSERT_TRUE(arm.has_value());
  EXPECT_EQ(arm->kind, kind);
  std::uint64_t rng = 11;
  Analytic6RSolutions sol;
  int eights = 0;
  for (int s = 0; s < 300; ++s) {
    VectorX q(m.nq);
    for (int k = 0; k < m.nq; ++k) q[k] = M_PI * (2 * uniform01(rng) - 1);
    const SE3 target = fk(m, q, tip);
    const VectorX seed = VectorX::Zero(m.nq);
    analytic_6r_ik(*arm, target, seed, sol);
    ASSERT_EQ(sol.status, Analytic6RStatus::Solved) << s;
    ASSERT_GE(sol.count, 1) << s;
    bool found = false;
    Vector6 q_chain;
    for (int k = 0; k < 6; ++k) q_chain[k] = q[arm->idx_q[k]];
    VectorX qs = seed;
    for (int i = 0; i < sol.count; ++i) {
      set_chain_configuration(*arm, sol.q[i], qs);
      EXPECT_LT(pose_error(fk(m, qs, tip), target), 1e-9) << "sample " << s << " solution " << i;
      if (i > 0) {
        EXPECT_LE(sol.distance[i - 1], sol.distance[i]);
      }
      found = found || same_angles(sol.q[i], q_chain, 1e-7);
    }
    EXPECT_TRUE(found) << "the original configuration is one of the solutions (sample " << s << ")";
    eights += sol.count == 8;
    if (s < 15) complete(m, tip, *arm, target, sol, rng);
  }
  if (expect_eight) {
    EXPECT_EQ(eights, 300);
  } else {
    EXPECT_GT(eights, 100);  // 8 at most poses
  }
}

TEST(Analytic6R, Puma560RoundTrips) {
  const Model m = puma560();
  round_trips(m, m.frame_id("tool"), Analytic6RKind::SphericalWrist, true);
}
TEST(Analytic6R, Irb120RoundTrips) {
  const Model m = irb120();
  round_trips(m, m.frame_id("flange"), Analytic6RKind::SphericalWrist, true);
}
TEST(Analytic6R, Kr16RoundTrips) {
  const Model m = kr16();
  round_trips(m, m.frame_id("tool"), Analytic6RKind::SphericalWrist, false);  // the shoulder offset breaks the symmetry
}
TEST(Analytic6R, Ur5RoundTrips) {
  const Model m = load_urdf(ur5_path());  // limits +-2 pi, elbow +-pi: every branch fits
  round_trips(m, m.frame_id("tool0"), Analytic6RKind::UniversalRobots, false);
}
TEST(Analytic6R, Ur10RoundTrips) {
  const Model m = ur10();
  round_trips(m, m.frame_id("flange"), Analytic6RKind::UniversalRobots, false);
}

TEST(Analytic6R, DetectionRefusesOtherGeometries) {
  const Model panda = load_urdf(std::string(SINEW_MODELS_DIR) + "/panda.urdf");
  EXPECT_FALSE(detect_analytic_6r(panda, panda.frame_id("panda_link8")).has_value());  // 7 dof
  const Model ur5 = load_urdf(ur5_path());
  EXPECT_FALSE(detect_spherical_wrist_arm(ur5, ur5.frame_id("tool0")).has_value());  // offset wrist
  const Model puma = puma560();
  EXPECT_FALSE(detect_ur_arm(puma, puma.frame_id("tool")).has_value());
  const Model offset_wrist = puma560(INFINITY, 0.01);  // axes 5 and 6 1 cm apart
  EXPECT_FALSE(detect_analytic_6r(offset_wrist, offset_wrist.frame_id("tool")).has_value());
  // a UR5 whose wrist 1 axis is tilted by 1 mrad is not a UR any more
  std::ifstream in(ur5_path());
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const std::string from = "<origin rpy=\"0.0 1.57079632679 0.0\" xyz=\"0.0 0.0 0.39225\"/>\n    <axis xyz=\"0 1 0\"/>";
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, from.size(), "<origin rpy=\"0.0 1.57079632679 0.0\" xyz=\"0.0 0.0 0.39225\"/>\n    <axis xyz=\"0 1 0.001\"/>");
  const Model tilted = load_urdf_string(text);
  EXPECT_FALSE(detect_analytic_6r(tilted, tilted.frame_id("tool0")).has_value());
}

TEST(Analytic6R, LimitsFilterAndSeedOrder) {
  const Model m = puma560(2.0);
  const int tip = m.frame_id("tool");
  const auto arm = detect_analytic_6r(m, tip);
  ASSERT_TRUE(arm.has_value());
  std::uint64_t rng = 3;
  Analytic6RSolutions sol, free_sol;
  const auto unlimited = detect_analytic_6r(puma560(), tip);
  int fewer = 0;
  for (int s = 0; s < 100; ++s) {
    VectorX q(6);
    for (int k = 0; k < 6; ++k) q[k] = 1.9 * (2 * uniform01(rng) - 1);
    const SE3 target = fk(m, q, tip);
    analytic_6r_ik(*arm, target, q, sol);  // seeded at the answer
    ASSERT_GE(sol.count, 1);
    EXPECT_LT((sol.q[0] - Vector6(q)).norm(), 1e-7) << "the seed itself comes first";
    for (int i = 0; i < sol.count; ++i) {
      EXPECT_LE(sol.q[i].cwiseAbs().maxCoeff(), 2.0 + 1e-12);
    }
    analytic_6r_ik(*unlimited, target, q, free_sol);
    int within = 0;  // unlimited solutions that have a representative within +-2
    for (int i = 0; i < free_sol.count; ++i) {
      bool ok = true;
      for (int k = 0; k < 6; ++k) {
        const double a = std::remainder(free_sol.q[i][k], 2 * M_PI);
        ok = ok && std::abs(a) <= 2.0;
      }
      within += ok;
    }
    EXPECT_EQ(sol.count, within) << s;
    fewer += sol.count < free_sol.count;
  }
  EXPECT_GT(fewer, 10);  // the limits did remove branches
  // a pose reachable only beyond the limits
  VectorX q(6);
  q << 0, 0, 0, 0, 0.5, 0;
  const Model tight = puma560(0.3);
  const auto tarm = detect_analytic_6r(tight, tip);
  analytic_6r_ik(*tarm, fk(tight, q, tip), VectorX::Zero(6), sol);
  EXPECT_EQ(sol.status, Analytic6RStatus::OutOfLimits);
  EXPECT_EQ(sol.count, 0);
}

TEST(Analytic6R, SingularUnreachableInvalid) {
  Analytic6RSolutions sol;
  {  // PUMA with q5 = 0: axes 4 and 6 aligned, q4 + q6 is all that matters
    const Model m = puma560();
    const int tip = m.frame_id("tool");
    const auto arm = detect_analytic_6r(m, tip);
    VectorX q(6);
    q << 0.3, -0.5, 0.4, 0.7, 0.0, -0.2;
    const SE3 target = fk(m, q, tip);
    VectorX seed = VectorX::Zero(6);
    seed[3] = 0.25;
    analytic_6r_ik(*arm, target, seed, sol);
    EXPECT_EQ(sol.status, Analytic6RStatus::Singular);
    expect_all_reach(m, *arm, sol, seed, tip, target);
  }
  {  // IRB 120 with the wrist centre on axis 1: q1 is free
    const Model m = irb120();
    const int tip = m.frame_id("flange");
    const auto arm = detect_analytic_6r(m, tip);
    ASSERT_TRUE(arm.has_value());
    const Matrix3 R = exp3(Vector3(0.4, 0.1, -0.3));
    const Vector3 wc = arm->point[0] + 0.4 * arm->axis[0];  // 0.4 m above the shoulder (reach 0.58 m)
    const SE3 target(R, wc - R * arm->centre_tip);
    VectorX seed = VectorX::Zero(6);
    seed[0] = 0.4;
    analytic_6r_ik(*arm, target, seed, sol);
    EXPECT_EQ(sol.status, Analytic6RStatus::Singular);
    expect_all_reach(m, *arm, sol, seed, tip, target);
    for (int i = 0; i < sol.count; ++i) EXPECT_NEAR(sol.q[i][0], 0.4, 1e-12);
  }
  {  // UR5 with q5 = 0: axes 6 and 2-4 parallel
    const Model m = load_urdf(ur5_path());
    const int tip = m.frame_id("tool0");
    const auto arm = detect_analytic_6r(m, tip);
    VectorX q(6);
    q << 0.3, -1.0, 1.2, -0.4, 0.0, 0.6;
    const SE3 target = fk(m, q, tip);
    analytic_6r_ik(*arm, target, VectorX::Zero(6), sol);
    EXPECT_EQ(sol.status, Analytic6RStatus::Singular);
    expect_all_reach(m, *arm, sol, VectorX::Zero(6), tip, target);
    SE3 far = target;
    far.translation = Vector3(3, 0, 0);
    analytic_6r_ik(*arm, far, VectorX::Zero(6), sol);
    EXPECT_EQ(sol.status, Analytic6RStatus::Unreachable);
    EXPECT_EQ(sol.count, 0);
    SE3 bad = target;
    bad.translation.x() = NAN;
    analytic_6r_ik(*arm, bad, VectorX::Zero(6), sol);
    EXPECT_EQ(sol.status, Analytic6RStatus::InvalidTarget);
    analytic_6r_ik(*arm, target, VectorX::Zero(5), sol);
    EXPECT_EQ(sol.status, Analytic6RStatus::InvalidTarget);
  }
}

TEST(Analytic6R, SolveDoesNotAllocate) {
  const Model m = load_urdf(ur5_path());
  const int tip = m.frame_id("tool0");
  const auto ur = detect_analytic_6r(m, tip);
  const Model p = puma560();
  const auto pu = detect_analytic_6r(p, p.frame_id("tool"));
  VectorX q(6);
  q << 0.3, -1.0, 1.2, -0.4, 0.9, 0.6;
  const SE3 t1 = fk(m, q, tip), t2 = fk(p, q, p.frame_id("tool"));
  const VectorX seed = VectorX::Zero(6);
  Analytic6RSolutions sol;
  sinew::test::Counter counter;
  analytic_6r_ik(*ur, t1, seed, sol);
  analytic_6r_ik(*pu, t2, seed, sol);
  EXPECT_EQ(counter.count(), 0);
}

}  // namespace
