// SPDX-License-Identifier: BSD-3-Clause
// Task-space impedance on arms simulated by ABA (sim::ArmSimulator, the exact model):
// steady-state deflection K^-1 F in every form, the designed impedance dynamics with a measured
// force, decoupling with inertia shaping, a null-space torque that does not move the end
// effector, the matrix critical damping, and no allocation.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "alloc_counter.hpp"
#include "arm_fixtures.hpp"
#include "sinew/sim/arm_simulator.hpp"
#include "sinew/control/critical_damping.hpp"
#include "sinew/control/task_impedance.hpp"
#include "sinew/error.hpp"
#include "sinew/kinematics/forward.hpp"
#include "sinew/model/urdf.hpp"
#include "sinew/spatial/so3.hpp"

using namespace sinew;
using namespace sinew::control;
using sinew::sim::ArmSimulator;
using test::displacement;
using test::pose_of;
using test::ur5_q0;
using Form = TaskImpedanceController::Form;

namespace {

// Runs the controller against the simulator for `seconds` with the external wrench F on the
// robot, fed to the controller as the measured wrench when `sensed`.
void run(ArmSimulator& sim, TaskImpedanceController& ctl, const TaskReference& ref, const Vector6& F, bool sensed,
         double seconds, const VectorX& tau0) {
  VectorX tau(sim.v().size());
  const int steps = static_cast<int>(std::lround(seconds / sim.dt()));
  for (int k = 0; k < steps; ++k) {
    ASSERT_TRUE(ctl.tick(sim.q(), sim.v(), ref, sensed ? F : Vector6::Zero(), tau0, tau));
    ASSERT_TRUE(sim.step(tau));
  }
}

struct FormCase {
  Form form;
  bool shaped, sensed;
};

class DeflectionTest : public ::testing::TestWithParam<FormCase> {};

TEST_P(DeflectionTest, SteadyStateDeflectionIsForceOverStiffness) {
  const Model m = test::load_model("ur5_robot.urdf");
  const int ee = m.frame_id("tool0");
  const VectorX q0 = ur5_q0();
  Impedance g;
  g.K << 500, 800, 1000, 40, 50, 60;
  g.critical = true;
  TaskImpedanceController ctl(m, ee, GetParam().form, g);
  if (GetParam().shaped) ctl.set_desired_inertia((Vector6() << 3, 3, 3, 0.05, 0.05, 0.05).finished());
  TaskReference ref;
  ref.pose = pose_of(m, q0, ee);
  Vector6 F;
  F << 10, -5, 8, 0.5, -0.3, 0.2;
  ArmSimulator sim(m, 1e-3);
  sim.reset(q0, VectorX::Zero(6));
  sim.set_external_wrench(ee, F);
  run(sim, ctl, ref, F, GetParam().sensed, 4.0, VectorX::Zero(6));
  EXPECT_EQ(ctl.saturated(), 0);
  EXPECT_LT(sim.v().norm(), 1e-4);
  const Vector6 x = displacement(pose_of(m, sim.q(), ee), ref.pose);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(x[i], F[i] / g.K[i], 0.01 * std::abs(F[i] / g.K[i])) << "axis " << i;
}

INSTANTIATE_TEST_SUITE_P(Forms, DeflectionTest,
                         ::testing::Values(FormCase{Form::JacobianTranspose, false, false},
                                           FormCase{Form::OperationalSpace, false, false},
                                           FormCase{Form::OperationalSpace, true, true},
                                           FormCase{Form::JacobianInverse, true, true}));

// x(t) of m x'' + d x' + k x = f from rest, critically damped (d = 2 sqrt(m k))
double critical_step(double m, double k, double f, double t) {
  const double w = std::sqrt(k / m);
  return f / k * (1.0 - (1.0 + w * t) * std::exp(-w * t));
}

TEST(TaskImpedance, MeasuredForceGivesTheDesiredImpedanceDynamics) {
  // Md x'' + D x' + K x = F_ext on each axis, whatever the arm's own inertia
  const Model m = test::load_model("ur5_robot.urdf");
  const int ee = m.frame_id("tool0");
  Impedance g;
  g.K << 400, 600, 800, 20, 20, 20;
  g.critical = true;
  const Vector6 Md = (Vector6() << 2, 3, 4, 0.05, 0.05, 0.05).finished();
  Vector6 F;
  F << 6, -6, 8, 0.2, 0.1, -0.2;
  for (Form form : {Form::JacobianInverse, Form::OperationalSpace}) {
    TaskImpedanceController ctl(m, ee, form, g);
    ctl.set_desired_inertia(Md);
    TaskReference ref;
    ref.pose = pose_of(m, ur5_q0(), ee);
    ArmSimulator sim(m, 1e-4, sim::Integrator::RK4);
    sim.reset(ur5_q0(), VectorX::Zero(6));
    sim.set_external_wrench(ee, F);
    double t = 0;
    for (double check : {0.05, 0.1, 0.2, 0.4}) {
      run(sim, ctl, ref, F, true, check - t, VectorX::Zero(6));
      t = check;
      const Vector6 x = displacement(pose_of(m, sim.q(), ee), ref.pose);
      for (int i = 0; i < 3; ++i) {  // translation: exact ODE; rotation is the small-angle reading
        const double expect = critical_step(Md[i], g.K[i], F[i], t);
        EXPECT_NEAR(x[i], expect, 0.01 * std::abs(F[i] / g.K[i])) << "axis " << i << " t " << t;
      }
    }
  }
}

TEST(TaskImpedance, InertiaShapingDecouplesTheTask) {
  // a 5 cm step along x: the frame follows the designed critically damped response along x and
  // moves nowhere else (the arm's coupled inertia is cancelled)
  const Model m = test::load_model("ur5_robot.urdf");
  const int ee = m.frame_id("tool0");
  Impedance g;
  g.K = Vector6::Constant(400.0);
  g.critical = true;
  TaskImpedanceController ctl(m, ee, Form::OperationalSpace, g);
  ctl.set_desired_inertia(Vector6::Ones());
  const SE3 start = pose_of(m, ur5_q0(), ee);
  TaskReference ref;
  ref.pose = start;
  ref.pose.translation.x() += 0.05;
  ArmSimulator sim(m, 1e-4, sim::Integrator::RK4);
  sim.reset(ur5_q0(), VectorX::Zero(6));
  double worst_off_axis = 0, t = 0;
  for (int k = 1; k <= 10; ++k) {
    run(sim, ctl, ref, Vector6::Zero(), false, 0.05, VectorX::Zero(6));
    t += 0.05;
    const Vector6 x = displacement(pose_of(m, sim.q(), ee), start);
    EXPECT_NEAR(x[0], critical_step(1.0, 400.0, 400.0 * 0.05, t), 1e-4) << t;
    worst_off_axis = std::max(worst_off_axis, x.tail<5>().cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst_off_axis, 1e-5);
}

TEST(TaskImpedance, NullSpaceTorqueMovesTheJointsNotTheEndEffector) {
  const Model m = test::load_model("panda.urdf");
  const int ee = m.frame_id("panda_link8");
  VectorX q0(m.nq);
  q0 << 0.0, -0.4, 0.1, -2.0, 0.1, 1.6, 0.8, 0.0, 0.0;
  Impedance g;
  g.K << 2000, 2000, 2000, 100, 100, 100;
  g.critical = true;
  const SE3 goal = pose_of(m, q0, ee);
  TaskReference ref;
  ref.pose = goal;
  VectorX q_post = q0;
  q_post[0] += 0.4;
  q_post[2] -= 0.4;
  auto drive = [&](bool project, double& ee_drift, double& joint_motion) {
    TaskImpedanceController ctl(m, ee, Form::OperationalSpace, g);
    ArmSimulator sim(m, 1e-3);
    sim.reset(q0, VectorX::Zero(m.nv));
    VectorX tau(m.nv), tau0(m.nv), tau_post(m.nv);
    ee_drift = 0;
    for (int k = 0; k < 2000; ++k) {
      tau_post = 20.0 * (q_post - sim.q()).head(m.nv) - 5.0 * sim.v();  // posture pull
      if (project) {
        ASSERT_TRUE(ctl.tick(sim.q(), sim.v(), ref, Vector6::Zero(), tau_post, tau));
      } else {
        ASSERT_TRUE(ctl.tick(sim.q(), sim.v(), ref, Vector6::Zero(), VectorX::Zero(m.nv), tau));
        tau += tau_post;
      }
      ASSERT_TRUE(sim.step(tau));
      ee_drift = std::max(ee_drift, displacement(pose_of(m, sim.q(), ee), goal).cwiseAbs().maxCoeff());
    }
    joint_motion = (sim.q() - q0).cwiseAbs().maxCoeff();
  };
  double drift_projected, motion_projected, drift_raw, motion_raw;
  drive(true, drift_projected, motion_projected);
  drive(false, drift_raw, motion_raw);
  EXPECT_GT(motion_projected, 0.1);     // the posture torque does move the arm ...
  EXPECT_LT(drift_projected, 1e-4);     // ... through the null space only
  EXPECT_GT(drift_raw, 10 * drift_projected);  // unprojected, the same torque disturbs the task
}

TEST(TaskImpedance, TorqueLimitsClipAndAreReported) {
  const Model m = test::load_model("ur5_robot.urdf");
  const int ee = m.frame_id("tool0");
  Impedance g;
  g.K = Vector6::Constant(1e5);
  g.D = Vector6::Constant(10.0);
  TaskImpedanceController ctl(m, ee, Form::JacobianTranspose, g);
  TaskReference ref;
  ref.pose = pose_of(m, ur5_q0(), ee);
  ref.pose.translation.z() += 0.3;  // 30 kN asked
  VectorX tau(6);
  ASSERT_TRUE(ctl.tick(ur5_q0(), VectorX::Zero(6), ref, Vector6::Zero(), VectorX::Zero(6), tau));
  EXPECT_GT(ctl.saturated(), 0);
  EXPECT_TRUE((tau.cwiseAbs().array() <= m.effort_limit.array()).all());
  ctl.set_torque_limits(false);
  ASSERT_TRUE(ctl.tick(ur5_q0(), VectorX::Zero(6), ref, Vector6::Zero(), VectorX::Zero(6), tau));
  EXPECT_EQ(ctl.saturated(), 0);
  EXPECT_FALSE((tau.cwiseAbs().array() <= m.effort_limit.array()).all());
  Impedance bad = g;
  bad.K[2] = -1;
  EXPECT_FALSE(ctl.set_gains(bad));
  EXPECT_THROW(TaskImpedanceController(m, ee, Form::JacobianTranspose, bad), ArgumentError);
  EXPECT_THROW(ctl.set_desired_inertia(Vector6::Zero()), ArgumentError);
}

TEST(CriticalDamping, EveryModeGetsTheDampingRatio) {
  // independent check: the eigenvalues of the first-order system [0 I; -M^-1 K -M^-1 D] have
  // damping ratio -Re(s)/|s| = zeta and natural frequencies the generalised eigenvalues of (K, M)
  std::srand(3);
  const Matrix6 R = Matrix6::Random();
  const Matrix6 M = R * R.transpose() + 0.5 * Matrix6::Identity();
  Vector6 k;
  k << 100, 250, 400, 30, 60, 90;
  const Matrix6 K = k.asDiagonal();
  const Eigen::GeneralizedSelfAdjointEigenSolver<Matrix6> gen(K, M);
  for (double zeta : {0.3, 0.7}) {
    Matrix6 D;
    ASSERT_TRUE(critical_damping(M, K, zeta, D));
    EXPECT_LT((D - D.transpose()).norm(), 1e-9 * D.norm());
    Eigen::Matrix<double, 12, 12> A = Eigen::Matrix<double, 12, 12>::Zero();
    A.topRightCorner<6, 6>().setIdentity();
    A.bottomLeftCorner<6, 6>() = -M.llt().solve(K);
    A.bottomRightCorner<6, 6>() = -M.llt().solve(D);
    const Eigen::EigenSolver<Eigen::Matrix<double, 12, 12>> es(A);
    std::vector<double> w;
    for (int i = 0; i < 12; ++i) {
      const std::complex<double> s = es.eigenvalues()[i];
      EXPECT_NEAR(-s.real() / std::abs(s), zeta, 1e-8);
      w.push_back(std::abs(s));
    }
    std::sort(w.begin(), w.end());
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(w[2 * i], std::sqrt(gen.eigenvalues()[i]), 1e-8 * w[11]);
  }
  // scalar and commuting cases: 2 zeta sqrt(m k), 2 M^1/2 K^1/2
  const Vector6 md = (Vector6() << 1, 2, 3, 4, 5, 6).finished();
  Matrix6 D;
  ASSERT_TRUE(critical_damping(Matrix6(md.asDiagonal()), K, 1.0, D));
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(D(i, i), 2 * std::sqrt(md[i] * k[i]), 1e-12 * D(i, i));
  EXPECT_LT((D - Matrix6(D.diagonal().asDiagonal())).norm(), 1e-12);
  EXPECT_FALSE(critical_damping(-M, K, 1.0, D));
  EXPECT_THROW(critical_damping(MatrixX::Identity(3, 3), MatrixX::Identity(2, 2)), ArgumentError);
  const MatrixX Dx = critical_damping(MatrixX(M), MatrixX(K), 0.7);
  Matrix6 D7;
  critical_damping(M, K, 0.7, D7);
  EXPECT_LT((Dx - D7).norm(), 1e-12 * D7.norm());
}

TEST(TaskImpedance, TickAndSimulatorStepDoNotAllocate) {
  const Model m = test::load_model("panda.urdf");
  const int ee = m.frame_id("panda_link8");
  Impedance g;
  g.K = Vector6::Constant(300.0);
  g.critical = true;
  VectorX q(m.nq);
  q << 0.1, -1.0, 1.2, -2.0, 1.0, 1.3, 0.3, 0.01, 0.01;
  TaskReference ref;
  ref.pose = pose_of(m, q, ee);
  ref.pose.translation.x() += 0.01;
  const VectorX v = VectorX::Constant(m.nv, 0.1), tau0 = VectorX::Constant(m.nv, 0.5);
  VectorX tau(m.nv);
  ArmSimulator euler(m, 1e-3), rk4(m, 1e-3, sim::Integrator::RK4);
  euler.reset(q, v);
  rk4.reset(q, v);
  euler.set_external_wrench(ee, Vector6::Ones());
  rk4.set_external_wrench(ee, Vector6::Ones());
  for (Form form : {Form::JacobianTranspose, Form::JacobianInverse, Form::OperationalSpace}) {
    TaskImpedanceController ctl(m, ee, form, g, 1e-3);
    ctl.set_desired_inertia(Vector6::Ones());
    ctl.tick(q, v, ref, Vector6::Ones(), tau0, tau);
    test::Counter c;
    for (int k = 0; k < 3; ++k) {
      ctl.tick(q, v, ref, Vector6::Ones(), tau0, tau);
      euler.step(tau);
      rk4.step(tau);
    }
    EXPECT_EQ(c.count(), 0) << static_cast<int>(form);
  }
}

}  // namespace
