// SPDX-License-Identifier: BSD-3-Clause
// Admittance (exact virtual dynamics, commanded compliance on a simulated arm) and variable
// impedance (phase schedule blends, phase detection, the hand-guiding state machine, and an arm
// guided by hand that stays where it is left).
#include <gtest/gtest.h>

#include <cmath>

#include "alloc_counter.hpp"
#include "arm_fixtures.hpp"
#include "sinew/control/admittance.hpp"
#include "sinew/sim/arm_simulator.hpp"
#include "sinew/control/variable_impedance.hpp"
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

TEST(Admittance, FilterIsTheContinuousSystemAtTheSamples) {
  // step response of m x'' + d x' + k x = f (underdamped, zeta = 0.25) and of a pure damper
  AdmittanceParams p;
  p.M = Vector6::Constant(2.0);
  p.D = Vector6::Constant(10.0);
  p.K = Vector6::Constant(200.0);
  p.K[5] = 0.0;  // axis 5: damper only
  const double Ts = 2e-3;  // any sample time: the discretisation is exact
  Admittance a(p, Ts);
  const Vector6 F = Vector6::Constant(3.0);
  const double wn = 10.0, zeta = 0.25, wd = wn * std::sqrt(1 - zeta * zeta);
  for (int k = 1; k <= 500; ++k) {
    a.tick(F);
    const double t = k * Ts;
    const double x = 3.0 / 200.0 * (1 - std::exp(-zeta * wn * t) * (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t)));
    ASSERT_NEAR(a.offset()[0], x, 1e-12) << k;
    const double xdamp = 3.0 / 10.0 * (t - 2.0 / 10.0 * (1 - std::exp(-10.0 / 2.0 * t)));
    ASSERT_NEAR(a.offset()[5], xdamp, 1e-12) << k;
  }
  for (int k = 0; k < 5000; ++k) a.tick(F);
  EXPECT_NEAR(a.offset()[0], 3.0 / 200.0, 1e-9);  // rests at F / K
  EXPECT_EQ(a.saturated(), 0);
  a.reset();
  EXPECT_EQ(a.offset().norm(), 0.0);
  // a workspace bound on the offset holds it there and says so
  AdmittanceParams bounded = p;
  bounded.max_offset = Vector6::Constant(0.01);
  Admittance b(bounded, Ts);
  for (int k = 0; k < 2000; ++k) b.tick(F);
  EXPECT_DOUBLE_EQ(b.offset()[0], 0.01);
  EXPECT_EQ(b.velocity()[0], 0.0);
  EXPECT_EQ(b.saturated(), 6);
  b.tick(-F);
  EXPECT_LT(b.offset()[0], 0.01);  // it leaves the bound when pushed back
  p.M[0] = 0;
  EXPECT_THROW(Admittance(p, Ts), ArgumentError);
}

TEST(Admittance, ArmReachesTheCommandedCompliance) {
  // inner loop: stiff inertia-shaped operational-space position control of the admittance's
  // reference; outer: the measured wrench through Ma x'' + Da x' + Ka x = F
  const Model m = test::load_model("ur5_robot.urdf");
  const int ee = m.frame_id("tool0");
  Impedance stiff;
  stiff.K = Vector6::Constant(1e5);
  stiff.critical = true;
  TaskImpedanceController inner(m, ee, Form::OperationalSpace, stiff);
  inner.set_desired_inertia(Vector6::Ones());
  AdmittanceParams p;
  p.K << 100, 150, 200, 10, 10, 10;
  p.M << 2, 2, 2, 0.1, 0.1, 0.1;
  for (int i = 0; i < 6; ++i) p.D[i] = 2 * std::sqrt(p.M[i] * p.K[i]);
  Admittance adm(p, 1e-3);
  TaskReference nominal;
  nominal.pose = pose_of(m, ur5_q0(), ee);
  Vector6 F;
  F << 5, -3, 4, 0.2, -0.1, 0.15;
  ArmSimulator sim(m, 1e-3);
  sim.reset(ur5_q0(), VectorX::Zero(6));
  sim.set_external_wrench(ee, F);
  VectorX tau(6);
  const VectorX zero = VectorX::Zero(6);
  for (int k = 0; k < 4000; ++k) {
    adm.tick(F);  // the force sensor reads the wrench on the flange
    ASSERT_TRUE(inner.tick(sim.q(), sim.v(), adm.reference(nominal), Vector6::Zero(), zero, tau));
    ASSERT_TRUE(sim.step(tau));
  }
  const Vector6 x = displacement(pose_of(m, sim.q(), ee), nominal.pose);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(x[i], F[i] / p.K[i], 0.01 * std::abs(F[i] / p.K[i])) << i;
}

TEST(VariableImpedance, ScheduleBlendsWithoutSteps) {
  ImpedanceSchedule s = ImpedanceSchedule::peg_in_hole(0.2);
  const double dt = 1e-3;
  s.tick(dt);
  const Impedance free = s.gains(TaskPhase::FreeApproach), contact = s.gains(TaskPhase::SteadyContact);
  EXPECT_TRUE(s.current().critical);
  EXPECT_DOUBLE_EQ(s.current().K[0], free.K[0]);
  // the example's insertion gains
  EXPECT_EQ(contact.K, (Vector6() << 1500, 1500, 30, 5, 5, 5).finished());
  EXPECT_EQ(contact.D, (Vector6() << 30, 30, 50, 1, 1, 1).finished());
  EXPECT_EQ(s.gains(TaskPhase::MakingContact).K.head<3>(), contact.K.head<3>());
  EXPECT_GT(s.gains(TaskPhase::MakingContact).K[3], contact.K[3]);  // stiff rotations while searching
  s.set_phase(TaskPhase::SteadyContact);
  Vector6 prev = s.current().K;
  const double max_step = (free.K - contact.K).cwiseAbs().maxCoeff() * dt / 0.2;
  for (int k = 1; k <= 300; ++k) {
    const Impedance& g = s.tick(dt);
    EXPECT_LE((g.K - prev).cwiseAbs().maxCoeff(), max_step * (1 + 1e-9)) << k;
    prev = g.K;
    if (k == 100) {
      EXPECT_NEAR(g.K[2], 0.5 * (free.K[2] + contact.K[2]), 1e-9);
    }
  }
  EXPECT_EQ(s.current().K, contact.K);
  EXPECT_FALSE(s.current().critical);
  EXPECT_EQ(s.phase(), TaskPhase::SteadyContact);
  std::array<Impedance, 5> bad{};
  bad[2].D[0] = -1;
  EXPECT_THROW(ImpedanceSchedule(bad, 0.1), ArgumentError);
}

TEST(VariableImpedance, PhaseDetectorFollowsDistanceAndForce) {
  PhaseDetector p;  // near 2 cm, contact 2 N, steady 5 mm/s for 0.2 s
  const double dt = 1e-3;
  EXPECT_EQ(p.tick(0.10, 0.0, 0.1, dt), TaskPhase::FreeApproach);
  EXPECT_EQ(p.tick(0.015, 0.0, 0.1, dt), TaskPhase::NearSurface);
  EXPECT_EQ(p.tick(0.03, 0.0, 0.1, dt), TaskPhase::NearSurface);  // hysteresis up to 4 cm
  EXPECT_EQ(p.tick(0.0, 5.0, 0.1, dt), TaskPhase::MakingContact);
  for (int k = 0; k < 199; ++k) EXPECT_EQ(p.tick(0.0, 5.0, 0.001, dt), TaskPhase::MakingContact) << k;
  EXPECT_EQ(p.tick(0.0, 5.0, 0.001, dt), TaskPhase::SteadyContact);  // the 200th quiet tick
  p.leave();
  EXPECT_EQ(p.tick(0.0, 5.0, 0.0, dt), TaskPhase::Leaving);
  EXPECT_EQ(p.tick(0.05, 0.0, 0.0, dt), TaskPhase::FreeApproach);
}

TEST(HandGuiding, StateMachineFollowsTheThresholdsAndTimes) {
  HandGuiding h;  // 3 N in, 1 N for 0.5 s out, 800 N/m back over 1 s, 80 Ns/m
  const double dt = 1e-3;
  EXPECT_EQ(h.state(), HandGuiding::State::Holding);
  EXPECT_EQ(h.tick(2.9, dt).K[0], 800.0);
  EXPECT_EQ(h.tick(3.1, dt).K[0], 0.0);
  EXPECT_EQ(h.state(), HandGuiding::State::Guiding);
  EXPECT_EQ(h.gains().D[0], 80.0);
  for (int k = 0; k < 300; ++k) h.tick(0.5, dt);
  h.tick(1.5, dt);  // the 0.5 s must be continuous: this resets it
  int ticks = 0;
  while (h.state() == HandGuiding::State::Guiding && ticks < 10000) {
    h.tick(0.5, dt);
    ++ticks;
  }
  EXPECT_EQ(ticks, 500);
  EXPECT_TRUE(h.reanchor());
  EXPECT_EQ(h.state(), HandGuiding::State::Returning);
  h.tick(0.0, dt);
  EXPECT_FALSE(h.reanchor());
  for (int k = 1; k < 500; ++k) h.tick(0.0, dt);
  EXPECT_NEAR(h.gains().K[0], 400.0, 1e-6);  // half way through the ramp
  EXPECT_NEAR(h.gains().K[3], 20.0, 1e-6);
  for (int k = 0; k < 500; ++k) h.tick(0.0, dt);
  EXPECT_EQ(h.state(), HandGuiding::State::Holding);
  EXPECT_EQ(h.gains().K[0], 800.0);
  // a push during the ramp goes back to guiding
  h.tick(5.0, dt);
  for (int k = 0; k < 500; ++k) h.tick(0.0, dt);
  h.tick(0.0, dt);
  EXPECT_EQ(h.state(), HandGuiding::State::Returning);
  h.tick(4.0, dt);
  EXPECT_EQ(h.state(), HandGuiding::State::Guiding);
  EXPECT_EQ(h.gains().K[0], 0.0);
  HandGuidingParams bad;
  bad.exit_force = 5.0;
  EXPECT_THROW(HandGuiding{bad}, ArgumentError);
}

TEST(HandGuiding, ArmFollowsTheHandAndStaysWhereItIsLeft) {
  const Model m = test::load_model("ur5_robot.urdf");
  const int ee = m.frame_id("tool0");
  HandGuiding guide;
  TaskImpedanceController ctl(m, ee, Form::JacobianTranspose, guide.gains());
  ArmSimulator sim(m, 1e-3);
  sim.reset(ur5_q0(), VectorX::Zero(6));
  TaskReference ref;
  ref.pose = pose_of(m, ur5_q0(), ee);
  const SE3 start = ref.pose;
  VectorX tau(6);
  const VectorX zero = VectorX::Zero(6);
  SE3 released;
  for (int k = 0; k < 6000; ++k) {
    const double t = k * 1e-3;
    const Vector6 hand = t < 1.0 ? (Vector6() << 8, 0, 0, 0, 0, 0).finished() : Vector6::Zero();
    sim.set_external_wrench(ee, hand);
    ctl.set_gains(guide.tick(hand.head<3>().norm(), 1e-3));
    if (guide.reanchor()) ref.pose = ctl.pose();  // stay where the hand left the arm
    if (k == 1000) released = pose_of(m, sim.q(), ee);
    ASSERT_TRUE(ctl.tick(sim.q(), sim.v(), ref, Vector6::Zero(), zero, tau));
    ASSERT_TRUE(sim.step(tau));
  }
  EXPECT_EQ(guide.state(), HandGuiding::State::Holding);
  const SE3 end = pose_of(m, sim.q(), ee);
  EXPECT_GT((released.translation - start.translation).x(), 0.05);  // the hand moved it (8 N / 80 Ns/m ~ 0.1 m/s)
  // it coasts to a stop under the damping after release, then holds there: nowhere near the start
  EXPECT_GT((end.translation - start.translation).x(), 0.05);
  EXPECT_LT(sim.v().norm(), 1e-3);
  EXPECT_LT((end.translation - ref.pose.translation).norm(), 2e-3);
}

TEST(VariableImpedance, TicksDoNotAllocate) {
  ImpedanceSchedule s = ImpedanceSchedule::peg_in_hole();
  HandGuiding h;
  PhaseDetector p;
  Admittance a(AdmittanceParams{}, 1e-3);
  TaskReference nominal;
  test::Counter c;
  for (int k = 0; k < 10; ++k) {
    s.set_phase(k < 5 ? TaskPhase::NearSurface : TaskPhase::MakingContact);
    s.tick(1e-3);
    h.tick(k * 1.0, 1e-3);
    p.tick(0.01, k * 1.0, 0.0, 1e-3);
    a.tick(Vector6::Constant(k));
    nominal = a.reference(nominal);
  }
  EXPECT_EQ(c.count(), 0);
}

}  // namespace
