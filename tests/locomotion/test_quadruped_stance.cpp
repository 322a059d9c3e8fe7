// SPDX-License-Identifier: BSD-3-Clause
// The quadruped's stance from its URDF alone (feet under the hips at the standing height, knees
// back, in the limits; checked by forward kinematics), the torque validator against the static
// torques computed independently (J^T f of a fourth of the weight per foot, against RNEA), and the
// controller's setup: its rigid body (mass, composite inertia against the CRBA of the locked
// joints) and its refusals.
#include <gtest/gtest.h>

#include <cmath>

#include "alloc_counter.hpp"
#include "sinew/dynamics/crba.hpp"
#include "sinew/error.hpp"
#include "sinew/kinematics/center_of_mass.hpp"
#include "sinew/kinematics/forward.hpp"
#include "sinew/locomotion/quadruped_controller.hpp"
#include "sinew/model/urdf.hpp"

namespace sinew::locomotion {
namespace {

Model load(const char* name) {
  UrdfOptions uo;
  uo.free_flyer = true;
  return load_urdf(std::string(SINEW_MODELS_DIR) + "/" + name, uo);
}
const std::array<std::string, kLegs> kGo2Feet = {"FL_foot", "FR_foot", "RL_foot", "RR_foot"};
const std::array<std::string, kLegs> kSoloFeet = {"FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"};

void expect_stance(const Model& m, const std::array<std::string, kLegs>& feet, double h, double r) {
  const VectorX q = quadruped_stance(m, feet, h, r);
  Data d(m);
  forward_kinematics(m, d, q);
  EXPECT_NEAR(q[2], h, 1e-12);
  EXPECT_NEAR(q.segment<4>(3).norm(), 1.0, 1e-12);
  for (int i = 0; i < kLegs; ++i) {
    const int f = m.frame_id(feet[static_cast<std::size_t>(i)]);
    const Vector3 p = update_frame_placement(m, d, f).translation;
    EXPECT_NEAR(p.z(), r, 1e-6) << feet[static_cast<std::size_t>(i)];
    // the knee (the leg's last joint) behind the thigh-foot line
    const int knee = m.frames[static_cast<std::size_t>(f)].parent_joint;
    const int thigh = m.supports[static_cast<std::size_t>(knee)][m.supports[static_cast<std::size_t>(knee)].size() - 2];
    EXPECT_LT(d.oMi[static_cast<std::size_t>(knee)].translation.x(),
              0.5 * (d.oMi[static_cast<std::size_t>(thigh)].translation.x() + p.x()) + 1e-9)
        << feet[static_cast<std::size_t>(i)];
  }
  for (int j = 7; j < m.nq; ++j) {
    EXPECT_GE(q[j], m.lower_position_limit[j] - 1e-12);
    EXPECT_LE(q[j], m.upper_position_limit[j] + 1e-12);
  }
  // the feet keep their neutral spacing, and the CoM is over their centre
  VectorX q0 = q;
  q0.tail(m.nq - 7).setZero();
  Data d0(m);
  forward_kinematics(m, d0, q0);
  const int f0 = m.frame_id(feet[0]);
  const Vector3 a = update_frame_placement(m, d, f0).translation, a0 = update_frame_placement(m, d0, f0).translation;
  Eigen::Vector2d mid = Eigen::Vector2d::Zero();
  for (const std::string& foot : feet) {
    const int f = m.frame_id(foot);
    const Vector3 p = update_frame_placement(m, d, f).translation, p0 = update_frame_placement(m, d0, f).translation;
    EXPECT_NEAR(((p - a) - (p0 - a0)).head<2>().norm(), 0.0, 1e-6) << foot;
    mid += 0.25 * p.head<2>();
  }
  EXPECT_NEAR((center_of_mass(m, d, q).head<2>() - mid).norm(), 0.0, 1e-6);
}

TEST(QuadrupedStance, Go2AndSolo12FromTheirUrdfs) {
  const Model go2 = load("go2.urdf");
  expect_stance(go2, kGo2Feet, 0.30, 0.022);
  expect_stance(go2, kGo2Feet, 0.22, 0.022);
  const Model solo = load("solo12.urdf");
  expect_stance(solo, kSoloFeet, 0.24, 0.0175);
}

TEST(QuadrupedStance, OutOfReachAndBadFeetAreRefusedByName) {
  const Model go2 = load("go2.urdf");
  try {
    quadruped_stance(go2, kGo2Feet, 0.8, 0.022);
    FAIL();
  } catch (const ArgumentError& e) {
    EXPECT_NE(std::string(e.what()).find("--height"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("FL_foot"), std::string::npos) << e.what();
  }
  std::array<std::string, kLegs> bad = kGo2Feet;
  bad[2] = "RL_paw";
  EXPECT_THROW(quadruped_stance(go2, bad, 0.3, 0.02), Error);
  bad = kGo2Feet;
  bad[3] = "FL_foot";
  EXPECT_THROW(quadruped_stance(go2, bad, 0.3, 0.02), ArgumentError);
  bad = kGo2Feet;
  bad[0] = "FL_hip";  // one joint below the base: not a leg
  EXPECT_THROW(quadruped_stance(go2, bad, 0.3, 0.02), ArgumentError);
  EXPECT_THROW(quadruped_stance(go2, kGo2Feet, -0.3, 0.02), ArgumentError);
}

TEST(QuadrupedStance, TorqueValidatorNamesTheWeakJoint) {
  Model go2 = load("go2.urdf");
  const VectorX q = quadruped_stance(go2, kGo2Feet, 0.3, 0.022);
  EXPECT_NO_THROW(check_quadruped_torques(go2, q, kGo2Feet));
  // the knees carry the most: limit them below a fourth of the static need and they are named
  const int knee = go2.joint_id("RR_calf_joint");
  go2.effort_limit[go2.joints[static_cast<std::size_t>(knee)].idx_v] = 0.5;
  try {
    check_quadruped_torques(go2, q, kGo2Feet);
    FAIL();
  } catch (const ArgumentError& e) {
    EXPECT_NE(std::string(e.what()).find("RR_calf_joint"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sinew::locomotion

namespace sinew::locomotion {
namespace {

TEST(QuadrupedController, BodyInertiaIsTheLockedRobotsCompositeInertia) {
  const Model go2 = load("go2.urdf");
  const VectorX q = quadruped_stance(go2, kGo2Feet, 0.3, 0.022);
  QuadrupedOptions o;
  o.feet = kGo2Feet, o.foot_radius = 0.022;
  QuadrupedController c(go2, q, 0.0, gait_by_name("trot"), o);
  EXPECT_NEAR(c.mass(), go2.total_mass(), 1e-12);
  // the CRBA's base block about the base origin in base axes, moved to the CoM
  Data d(go2);
  crba(go2, d, q);
  const Matrix6 Mb = d.M.topLeftCorner<6, 6>().selfadjointView<Eigen::Upper>();
  const double m = Mb(0, 0);
  const Vector3 mc(Mb(2, 4), Mb(0, 5), Mb(1, 3));  // m [c]x in the linear-angular block
  const Vector3 cb = mc / m;
  const Matrix3 Ic = Mb.bottomRightCorner<3, 3>() - m * (cb.squaredNorm() * Matrix3::Identity() - cb * cb.transpose());
  EXPECT_LT((c.body_inertia() - Ic).norm(), 1e-9 * Ic.norm()) << c.body_inertia() << "\n" << Ic;
  EXPECT_GT(c.reach(), 0.1);
  EXPECT_GT(c.max_speed(gait_by_name("trot")), 1.0);
  EXPECT_EQ(c.max_speed(gait_by_name("stand")), 0.0);
}

TEST(QuadrupedController, TicksWithoutAllocatingThroughSwingsAndTouchDowns) {
  const Model go2 = load("go2.urdf");
  const VectorX q = quadruped_stance(go2, kGo2Feet, 0.3, 0.022);
  QuadrupedOptions o;
  o.feet = kGo2Feet, o.foot_radius = 0.022;
  QuadrupedController c(go2, q, 0.0, gait_by_name("stand"), o);
  c.request_gait(gait_by_name("trot"));
  c.set_command(Vector3(0.5, 0.1, 0.2));
  const VectorX v = VectorX::Zero(go2.nv);
  const double share = go2.total_mass() * 9.81 / 4;
  std::array<double, kLegs> f{share, share, share, share};
  c.compute(q, v, f);
  long allocations = 0;
  int swings = 0;
  for (int k = 0; k < 1500; ++k) {
    for (int i = 0; i < kLegs; ++i) f[static_cast<std::size_t>(i)] = c.leg_state(i) == LegState::Stance || k % 7 ? share : 0.0;
    test::Counter counter;
    c.compute(q, v, f);
    allocations += counter.count();
    EXPECT_TRUE(c.tau().allFinite());
    for (int i = 0; i < kLegs; ++i) swings += c.leg_state(i) == LegState::Swing;
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_GT(swings, 500);
  EXPECT_GT(c.diagnostics().touchdowns, 10);
  EXPECT_GT(c.diagnostics().mpc_solves, 100);
  // a non-finite state: finite (zero) torques, never NaN
  VectorX bad = q;
  bad[8] = std::nan("");
  c.compute(bad, v, f);
  EXPECT_TRUE(c.tau().allFinite());
}

}  // namespace
}  // namespace sinew::locomotion
