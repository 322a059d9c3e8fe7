// SPDX-License-Identifier: BSD-3-Clause
// The simulator without contacts: closed-form discrete trajectories, the energy scenario of
// scenario 6 of docs/testing.md (with MuJoCo on the same file as the reference), actuators and effort
// limits, determinism, divergence statuses, and no allocation in step().
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <cstring>
#include <memory>

#include "alloc_counter.hpp"
#include "sinew/error.hpp"
#include "sinew/sim/mjcf.hpp"
#include "sinew/sim/simulator.hpp"

namespace sinew::sim {
namespace {

const std::string kScenes = std::string(SINEW_MODELS_DIR) + "/scenes/";
constexpr double kG = 9.81;

// One hinge about y at the origin, a point-like mass m at distance l along x.
std::string pendulum_xml(const std::string& joint_attrs, const std::string& extra = "",
                         const std::string& option = R"(gravity="0 0 -9.81")") {
  return R"(<mujoco><compiler angle="radian"/><option )" + option + R"(><flag contact="disable"/></option><worldbody>
    <body name="arm"><joint name="j" axis="0 1 0" )" + joint_attrs + R"(/>
      <inertial pos="0.5 0 0" mass="2" diaginertia="1e-3 1e-3 1e-3"/></body></worldbody>)" + extra + "</mujoco>";
}

// ---- scenario 6 of docs/testing.md: double pendulum energy ------------------------------------------

struct EnergyRun {
  double max_abs_dE = 0, dE_end = 0, dE_1s = 0;
};

EnergyRun sinew_energy(Integrator integrator) {
  Scene s = load_mjcf(kScenes + "double_pendulum.xml");
  s.options.integrator = integrator;
  Simulator sim(s);
  const double E0 = sim.energy();
  EXPECT_NEAR(E0, 39.24, 1e-12);  // sum m g z at q = 0
  EnergyRun r;
  for (int k = 1; k <= 10000; ++k) {
    EXPECT_EQ(sim.step(), StepStatus::Running);
    const double dE = sim.energy() - E0;
    r.max_abs_dE = std::max(r.max_abs_dE, std::abs(dE));
    if (k == 1000) r.dE_1s = dE;
    r.dE_end = dE;
  }
  return r;
}

EnergyRun mujoco_energy(int integrator) {
  char err[1000] = "";
  mjModel* m = mj_loadXML((kScenes + "double_pendulum.xml").c_str(), nullptr, err, sizeof(err));
  EXPECT_TRUE(m) << err;
  m->opt.integrator = integrator;
  mjData* d = mj_makeData(m);
  mj_forward(m, d);
  const double E0 = d->energy[0] + d->energy[1];
  EnergyRun r;
  for (int k = 1; k <= 10000; ++k) {
    mj_step(m, d);
    mj_forward(m, d);
    const double dE = d->energy[0] + d->energy[1] - E0;
    r.max_abs_dE = std::max(r.max_abs_dE, std::abs(dE));
    if (k == 1000) r.dE_1s = dE;
    r.dE_end = dE;
  }
  mj_deleteData(d);
  mj_deleteModel(m);
  return r;
}

constexpr double kEref = 14.715;  // m1 g l1 + m2 g (l1 + l2)

TEST(Energy, DoublePendulumEuler) {
  const EnergyRun s = sinew_energy(Integrator::Euler), mj = mujoco_energy(mjINT_EULER);
  std::printf("[ energy ] euler: sinew max |dE| %.3e J (%.2e E_ref), dE(10 s) %+.3e; MuJoCo max %.3e, dE(10 s) %+.3e\n",
              s.max_abs_dE, s.max_abs_dE / kEref, s.dE_end, mj.max_abs_dE, mj.dE_end);
  // MuJoCo's figures of the table (4.03e-1 J and +8.99e-2 J), to 1 %
  EXPECT_NEAR(mj.max_abs_dE, 4.03e-1, 4.03e-3);
  EXPECT_NEAR(mj.dE_end, 8.99e-2, 8.99e-4);
  // thresholds: bounded, no secular growth
  EXPECT_LE(s.max_abs_dE, 5e-2 * kEref);
  EXPECT_LE(std::abs(s.dE_end), 1e-2 * kEref);
}

TEST(Energy, DoublePendulumRK4) {
  const EnergyRun s = sinew_energy(Integrator::RK4), mj = mujoco_energy(mjINT_RK4);
  std::printf("[ energy ] rk4: sinew max |dE| %.3e J (%.2e E_ref), dE(10 s) %+.3e; MuJoCo max %.3e (%.2e E_ref)\n",
              s.max_abs_dE, s.max_abs_dE / kEref, s.dE_end, mj.max_abs_dE, mj.max_abs_dE / kEref);
  EXPECT_LE(mj.max_abs_dE, 1e-6 * kEref);  // the table: 6.49e-8 J
  EXPECT_LE(s.max_abs_dE, 1e-6 * kEref);
}

TEST(Energy, DoublePendulumImplicitIsBounded) {
  const EnergyRun s = sinew_energy(Integrator::Implicit), mj = mujoco_energy(mjINT_IMPLICIT);
  std::printf("[ energy ] implicit: sinew max |dE| %.3e J (%.2e E_ref); MuJoCo %.3e (%.2e E_ref)\n", s.max_abs_dE,
              s.max_abs_dE / kEref, mj.max_abs_dE, mj.max_abs_dE / kEref);
  EXPECT_LE(s.max_abs_dE, 0.1 * kEref);  // first order; a reference only
}

// ---- closed-form discrete trajectories -------------------------------------------------------

TEST(Simulator, FreeFallIsExactSemiImplicitEuler) {
  Scene s = load_mjcf_string(R"(<mujoco><option timestep="0.001"/><worldbody>
    <body name="box" pos="0 0 3"><freejoint/><geom type="box" size="0.1 0.1 0.1" mass="1"/></body>
    </worldbody></mujoco>)");
  s.options.contacts = false;
  s.set_body_velocity("box", Vector3(0.5, 0, 1.0), Vector3::Zero());
  Simulator sim(s);
  for (int n = 1; n <= 500; ++n) ASSERT_EQ(sim.step(), StepStatus::Running);
  // v_n = v0 - g n dt; z_n = z0 + v0 n dt - g dt^2 n (n + 1) / 2
  const double dt = 1e-3, n = 500;
  SE3 X;
  Vector3 lin, ang;
  sim.body_state(0, X, lin, ang);
  EXPECT_NEAR(X.translation.z(), 3.0 + 1.0 * n * dt - kG * dt * dt * n * (n + 1) / 2, 1e-12);
  EXPECT_NEAR(X.translation.x(), 0.5 * n * dt, 1e-12);
  EXPECT_NEAR(lin.z(), 1.0 - kG * n * dt, 1e-12);
  EXPECT_NEAR(sim.time(), 0.5, 1e-12);
}

TEST(Simulator, ImplicitJointDamping) {
  // no gravity: v_{n+1} = v_n / (1 + dt b / I), I = m l^2 + Iyy + armature (Euler, implicit damping)
  Scene s = load_mjcf_string(pendulum_xml(R"(damping="3" armature="0.05")", "", R"(gravity="0 0 0")"));
  s.v0[0] = 2.0;
  Simulator sim(s);
  const double dt = s.options.dt;  // MuJoCo's default, 2 ms
  const double I = 2 * 0.25 + 1e-3 + 0.05, r = 1.0 / (1.0 + dt * 3 / I);
  for (int n = 1; n <= 300; ++n) {
    sim.step();
    ASSERT_NEAR(sim.v()[0], 2.0 * std::pow(r, n), 1e-12);
  }
}

TEST(Simulator, SpringOscillatesAtItsFrequency) {
  // joint stiffness k about springref: omega = sqrt(k / I); RK4 against the closed form
  Scene s = load_mjcf_string(pendulum_xml(R"(stiffness="40" springref="0.3")", "", R"(gravity="0 0 0" integrator="RK4")"));
  Simulator sim(s);
  const double I = 2 * 0.25 + 1e-3, w = std::sqrt(40 / I);
  for (int n = 1; n <= 1000; ++n) sim.step();
  // RK4's phase error on an oscillator is (w dt)^5 / 120 per step: 1.5e-8 rad over 1000 steps,
  // times the amplitude 0.3
  const double wh = w * s.options.dt;
  EXPECT_NEAR(sim.q()[0], 0.3 - 0.3 * std::cos(w * 1000 * s.options.dt), 0.3 * 1000 * std::pow(wh, 5) / 120 * 2);
}

TEST(Simulator, SoftJointLimitHoldsAtItsStaticDeflection) {
  // the arm falls onto its upper limit 0.5 rad and rests where the limit's spring carries gravity:
  // M_ii k r = m g l cos(0.5 + r), k = 1 / (tau zeta)^2 (SimOptions), M_ii at q0
  Scene s = load_mjcf_string(pendulum_xml(R"(limited="true" range="-0.5 0.5" damping="0.5")"));
  Simulator sim(s);
  sim.run(4.0);
  const double I = 2 * 0.25 + 1e-3, k = 1.0 / (0.02 * 0.02), q = sim.q()[0];
  EXPECT_NEAR(I * k * (q - 0.5), 2 * kG * 0.5 * std::cos(q), 1e-6);
  EXPECT_GT(q, 0.5);
  EXPECT_LT(q - 0.5, 0.01);
  EXPECT_LT(std::abs(sim.v()[0]), 1e-6);
}

// ---- actuators -------------------------------------------------------------------------------

TEST(Actuators, PositionServoSettlesOnTheTargetAgainstGravity) {
  // PD to u: the steady state satisfies kp (u - q) = m g l cos q
  Scene s = load_mjcf_string(pendulum_xml(R"(damping="0")", R"(<actuator><position joint="j" kp="400"/></actuator>)"));
  s.actuators[0].kd = 20;
  Simulator sim(s);
  sim.controls()[0] = -0.5;  // hinge about +y: negative angles lift the arm
  sim.run(5.0);
  const double q = sim.q()[0];
  EXPECT_NEAR(400 * (-0.5 - q), -2 * kG * 0.5 * std::cos(q), 1e-6);  // gravity torque about +y at angle q
  EXPECT_LT(std::abs(sim.v()[0]), 1e-6);
}

TEST(Actuators, VelocityServoAndEffortLimit) {
  Scene s = load_mjcf_string(pendulum_xml("", R"(<actuator><velocity joint="j" kv="5"/>
      <motor joint="j" gear="2" forcerange="-1 1" forcelimited="true"/></actuator>)", R"(gravity="0 0 0")"));
  Simulator sim(s);
  sim.controls() << 1.5, 0.0;
  sim.run(3.0);
  EXPECT_NEAR(sim.v()[0], 1.5, 1e-9);  // no load: the servo reaches its speed
  // the motor saturates at 1 (force) * gear 2 = 2 N m; the servo's kv is implicit:
  // (I + dt kv) v1 = dt 2
  Simulator sim2(s);
  sim2.controls() << 0.0, 100.0;
  sim2.step();
  const double dt = s.options.dt;
  EXPECT_NEAR(sim2.v()[0], dt * 2.0 / (2 * 0.25 + 1e-3 + dt * 5), 1e-12);
}

// ---- determinism, divergence, allocation -----------------------------------------------------

TEST(Simulator, BitIdenticalReruns) {
  for (Integrator i : {Integrator::Euler, Integrator::RK4, Integrator::Implicit}) {
    Scene s = load_mjcf(kScenes + "double_pendulum.xml");
    s.options.integrator = i;
    Simulator a(s), b(s);
    a.run(2.0);
    b.run(2.0);
    a.reset();
    a.run(2.0);  // and after a reset
    ASSERT_EQ(a.steps(), 2000);
    EXPECT_EQ(std::memcmp(a.q().data(), b.q().data(), sizeof(double) * 2), 0) << integrator_name(i);
    EXPECT_EQ(std::memcmp(a.v().data(), b.v().data(), sizeof(double) * 2), 0) << integrator_name(i);
  }
}

TEST(Simulator, NonFiniteTorqueStopsTheRunNamingTheStep) {
  Simulator sim(load_mjcf(kScenes + "double_pendulum.xml"));
  sim.run(0.1);
  sim.joint_torque()[1] = std::nan("");
  EXPECT_EQ(sim.step(), StepStatus::NonFinite);
  EXPECT_EQ(sim.status(), StepStatus::NonFinite);
  EXPECT_NE(sim.status_message().find("step 101"), std::string::npos) << sim.status_message();
  const VectorX q = sim.q();
  EXPECT_EQ(sim.step(), StepStatus::NonFinite);  // stays stopped, state kept
  EXPECT_EQ(sim.q(), q);
  EXPECT_TRUE(q.allFinite());
}

TEST(Simulator, EnergyGrowthOfAPassiveSceneStopsTheRun) {
  Scene s = load_mjcf(kScenes + "double_pendulum.xml");
  s.model.damping.setConstant(-0.5);  // negative damping pumps energy in
  Simulator sim(s);
  EXPECT_EQ(sim.run(60.0), StepStatus::EnergyGrowth);
  EXPECT_NE(sim.status_message().find("energy"), std::string::npos);
  EXPECT_LT(sim.time(), 60.0);
  std::printf("[ divergence ] %s\n", sim.status_message().c_str());
}

TEST(Simulator, RefusesRK4WithContacts) {
  Scene s = load_mjcf(kScenes + "sliding_box.xml");
  s.options.integrator = Integrator::RK4;
  EXPECT_THROW(Simulator{s}, ModelError);
}

TEST(Simulator, StepDoesNotAllocate) {
  for (Integrator i : {Integrator::Euler, Integrator::RK4, Integrator::Implicit}) {
    Scene s = load_mjcf(kScenes + "go2_collision.xml", MjcfOptions{"home"});
    s.options.contacts = false;
    s.options.integrator = i;
    for (Actuator& a : s.actuators) a.type = Actuator::Type::Position, a.kp = 100, a.kd = 1;
    Simulator sim(s);
    const VectorX u = sim.controls();
    sim.step();
    long count = 0;
    {
      test::Counter c;
      for (int k = 0; k < 200; ++k) sim.step(u);
      sim.run(0.05);
      count = c.count();
    }
    EXPECT_EQ(count, 0) << integrator_name(i);
    EXPECT_EQ(sim.status(), StepStatus::Running);
  }
}

}  // namespace
}  // namespace sinew::sim

namespace sinew::sim {
namespace {

// With contacts (collision, assembly, each solver): bit-identical reruns and no allocation.
class WithContacts : public testing::TestWithParam<contact::SolverType> {};

TEST_P(WithContacts, BitIdenticalAndAllocationFree) {
  Scene s = load_mjcf(kScenes + "pile10.xml");
  s.options.solver.type = GetParam();
  Simulator a(s), b(s);
  a.run(0.3);  // boxes land and tumble
  b.run(0.3);
  EXPECT_GT(a.total_contacts(), 0);
  EXPECT_EQ(a.steps(), b.steps());
  EXPECT_EQ(std::memcmp(a.q().data(), b.q().data(), sizeof(double) * static_cast<std::size_t>(a.q().size())), 0);
  EXPECT_EQ(std::memcmp(a.v().data(), b.v().data(), sizeof(double) * static_cast<std::size_t>(a.v().size())), 0);
  // allocation: the Go2 standing on its feet under PD (4 contacts every step)
  Scene g = load_mjcf(kScenes + "go2_collision.xml", MjcfOptions{"home"});
  g.options.solver.type = GetParam();
  for (Actuator& act : g.actuators) act.type = Actuator::Type::Position, act.kp = 100, act.kd = 1;
  Simulator sim(g);
  sim.controls() = Scene(g).apply_keyframe("home");
  sim.run(0.1);
  long count = 0;
  {
    test::Counter c;
    sim.run(0.2);
    count = c.count();
  }
  EXPECT_EQ(sim.status(), StepStatus::Running) << sim.status_message();
  EXPECT_EQ(sim.ncontacts(), 4);
  EXPECT_EQ(count, 0);
}
INSTANTIATE_TEST_SUITE_P(Solvers, WithContacts,
                         testing::Values(contact::SolverType::Convex, contact::SolverType::PGS, contact::SolverType::Lemke),
                         [](const auto& info) { return std::string(contact::solver_type_name(info.param)); });

TEST(WithContacts, TooManyContactsStopsTheRun) {
  Scene s = load_mjcf(kScenes + "resting_box.xml");
  s.options.max_contacts = 2;  // the box has 4 corners on the floor
  Simulator sim(s);
  EXPECT_EQ(sim.run(0.05), StepStatus::TooManyContacts);
  EXPECT_NE(sim.status_message().find("too many contacts at step"), std::string::npos) << sim.status_message();
}

}  // namespace
}  // namespace sinew::sim
