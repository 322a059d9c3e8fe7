// SPDX-License-Identifier: BSD-3-Clause
// Operational-space control on the exact model: the frame accelerates exactly as commanded (the
// task is decoupled), a null-space torque changes nothing of it, and a pure pose error along one
// axis asks for acceleration along that axis only.
#include <gtest/gtest.h>

#include "alloc_counter.hpp"
#include "sinew/control/operational_space.hpp"
#include "sinew/dynamics/aba.hpp"
#include "sinew/kinematics/forward.hpp"
#include "sinew/model/urdf.hpp"

using namespace sinew;
using control::OperationalSpaceController;

namespace {

// frame acceleration (LWA, classical) produced by tau
Vector6 frame_acceleration_of(const Model& m, const VectorX& q, const VectorX& v, const VectorX& tau, int f) {
  Data d(m);
  const VectorX qdd = aba(m, d, q, v, tau);
  forward_kinematics(m, d, q, v, qdd);
  update_frame_placement(m, d, f);
  return frame_classical_acceleration(m, d, f, ReferenceFrame::LocalWorldAligned).vector();
}

TEST(OperationalSpace, TaskIsDecoupledAndNullSpaceTorqueIsInvisible) {
  const Model m = load_urdf(std::string(SINEW_MODELS_DIR) + "/panda.urdf");
  const int ee = m.frame_id("panda_link8");
  OperationalSpaceController osc(m, ee, Vector6::Constant(100.0), Vector6::Constant(20.0));
  osc.set_torque_limits(false);  // exactness of the law; the random states ask beyond the panda's limits
  std::uint64_t seed = 4;
  for (int s = 0; s < 10; ++s) {
    const VectorX q = random_configuration(m, 60 + s);
    VectorX v(m.nv), tau0(m.nv), tau(m.nv), tau_b(m.nv);
    for (int k = 0; k < m.nv; ++k) {
      v[k] = 2 * uniform01(seed) - 1;
      tau0[k] = 20 * (2 * uniform01(seed) - 1);
    }
    Data d(m);
    forward_kinematics(m, d, q);
    SE3 goal = update_frame_placement(m, d, ee);
    goal.translation += Vector3(0.05, -0.02, 0.03);
    Vector6 xd_d, xdd_d;
    for (int k = 0; k < 6; ++k) {
      xd_d[k] = 2 * uniform01(seed) - 1;
      xdd_d[k] = 2 * uniform01(seed) - 1;
    }
    ASSERT_TRUE(osc.tick(q, v, goal, xd_d, xdd_d, VectorX::Zero(m.nv), tau));
    const Vector6 commanded = osc.commanded_acceleration();
    EXPECT_LT((frame_acceleration_of(m, q, v, tau, ee) - commanded).cwiseAbs().maxCoeff(), 1e-8 * (1 + commanded.norm())) << s;
    osc.tick(q, v, goal, xd_d, xdd_d, tau0, tau_b);
    EXPECT_GT((tau_b - tau).norm(), 1e-3);  // tau0 does change the joint torques ...
    EXPECT_LT((frame_acceleration_of(m, q, v, tau_b, ee) - commanded).cwiseAbs().maxCoeff(), 1e-8 * (1 + commanded.norm()));  // ... not the task
  }
}

TEST(OperationalSpace, AxisErrorAsksForThatAxisOnlyAndTickDoesNotAllocate) {
  const Model m = load_urdf(std::string(SINEW_MODELS_DIR) + "/ur5_robot.urdf");
  const int ee = m.frame_id("tool0");
  OperationalSpaceController osc(m, ee, Vector6::Constant(400.0), Vector6::Constant(40.0));
  VectorX q(6), tau(6);
  q << 0.1, -1.0, 1.2, -0.4, 1.0, 0.3;
  const VectorX z = VectorX::Zero(6);
  Data d(m);
  forward_kinematics(m, d, q);
  SE3 goal = update_frame_placement(m, d, ee);
  goal.translation.x() += 0.01;
  {
    test::Counter c;
    osc.tick(q, z, goal, Vector6::Zero(), Vector6::Zero(), z, tau);
    EXPECT_EQ(c.count(), 0);
  }
  const Vector6 a = frame_acceleration_of(m, q, z, tau, ee);
  EXPECT_NEAR(a[0], 400.0 * 0.01, 1e-8);
  EXPECT_LT(a.tail<5>().cwiseAbs().maxCoeff(), 1e-8);  // off-axis: nothing
}

TEST(OperationalSpace, SingularTaskWithoutDampingIsAStatus) {
  const Model m = load_urdf(std::string(SINEW_MODELS_DIR) + "/ur5_robot.urdf");
  const int ee = m.frame_id("tool0");
  VectorX q(6), tau(6);
  q << 0.1, -1.0, 0.0, -0.4, 1.0, 0.3;  // elbow straight: J loses rank
  const VectorX z = VectorX::Zero(6);
  Data d(m);
  forward_kinematics(m, d, q);
  const SE3 goal = update_frame_placement(m, d, ee);
  OperationalSpaceController exact(m, ee, Vector6::Constant(10.0), Vector6::Constant(1.0), 0.0);
  // undamped, the rank loss is reported (or, if rounding leaves Lambda barely definite, a finite tau)
  const bool ok = exact.tick(q, z, goal, Vector6::Zero(), Vector6::Zero(), z, tau);
  EXPECT_TRUE(ok ? tau.allFinite() : tau.array().isNaN().all());
  OperationalSpaceController damped(m, ee, Vector6::Constant(10.0), Vector6::Constant(1.0), 1e-2);
  EXPECT_TRUE(damped.tick(q, z, goal, Vector6::Zero(), Vector6::Zero(), z, tau));
  EXPECT_TRUE(tau.allFinite());
}

}  // namespace
