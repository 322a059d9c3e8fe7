// SPDX-License-Identifier: BSD-3-Clause
// Joint-space model-based control of a UR5 simulated by ABA (the exact model): computed torque
// gives the designed second-order error, impedance deflects by K^-1 tau_ext, gravity compensation
// holds the arm still, and tick() does not allocate.
#include <gtest/gtest.h>

#include <cmath>

#include "alloc_counter.hpp"
#include "sinew/sim/arm_simulator.hpp"
#include "sinew/control/joint_space.hpp"
#include "sinew/dynamics/aba.hpp"
#include "sinew/error.hpp"
#include "sinew/model/urdf.hpp"

using namespace sinew;
using control::JointSpaceController;

namespace {

Model ur5() { return load_urdf(std::string(SINEW_MODELS_DIR) + "/ur5_robot.urdf"); }

// semi-implicit Euler on ABA (sim::ArmSimulator) with a joint-space external torque
struct Plant {
  sim::ArmSimulator sim;
  VectorX tau_ext;
  Plant(const Model& model, const VectorX& q0, double dt = 1e-3) : sim(model, dt), tau_ext(VectorX::Zero(model.nv)) {
    sim.reset(q0, VectorX::Zero(model.nv));
  }
  const VectorX& q() const { return sim.q(); }
  const VectorX& v() const { return sim.v(); }
  void step(const VectorX& tau) { sim.step(tau + tau_ext); }
};

TEST(JointSpace, ComputedTorqueGivesTheDesignedErrorDynamics) {
  const Model m = ur5();
  const double w = 10.0;
  JointSpaceController c(m, JointSpaceController::Law::ComputedTorque, VectorX::Constant(m.nv, w * w), VectorX::Constant(m.nv, 2 * w));
  VectorX q0(6), qd(6);
  q0 << 0.1, -1.0, 1.2, -0.4, 1.0, 0.3;
  qd << 0.4, -0.7, 0.9, 0.1, 1.3, -0.2;
  const double dt = 1e-4, T = 0.5;
  Plant p(m, q0, dt);
  const VectorX zero = VectorX::Zero(m.nv);
  VectorX tau(m.nv);
  for (int k = 0; k < static_cast<int>(T / dt); ++k) {
    c.tick(p.q(), p.v(), qd, zero, zero, tau);
    p.step(tau);
  }
  // critically damped: e(t) = e0 (1 + w t) exp(-w t), every joint independently
  const double expected = (1 + w * T) * std::exp(-w * T);
  for (int i = 0; i < m.nv; ++i) EXPECT_NEAR((qd[i] - p.q()[i]) / (qd[i] - q0[i]), expected, 0.02 * expected) << i;
}

TEST(JointSpace, ImpedanceDeflectsByTheComplianceAndGravityCompensationHolds) {
  const Model m = ur5();
  VectorX q0(6);
  q0 << 0.1, -1.0, 1.2, -0.4, 1.0, 0.3;
  const VectorX K = VectorX::Constant(m.nv, 100.0);
  JointSpaceController c(m, JointSpaceController::Law::Impedance, K, JointSpaceController::critical_damping(m, q0, K));
  Plant p(m, q0);
  p.tau_ext << 2.0, -3.0, 1.5, 0.5, -0.4, 0.2;
  const VectorX zero = VectorX::Zero(m.nv);
  VectorX tau(m.nv);
  for (int k = 0; k < 8000; ++k) {
    c.tick(p.q(), p.v(), q0, zero, zero, tau);
    p.step(tau);
  }
  for (int i = 0; i < m.nv; ++i) EXPECT_NEAR(p.q()[i] - q0[i], p.tau_ext[i] / K[i], 0.01 * std::abs(p.tau_ext[i] / K[i])) << i;
  JointSpaceController g(m, JointSpaceController::Law::GravityCompensation, zero, zero);
  Plant still(m, q0);
  for (int k = 0; k < 1000; ++k) {
    g.tick(still.q(), still.v(), q0, zero, zero, tau);
    still.step(tau);
  }
  EXPECT_LT((still.q() - q0).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(JointSpace, TickDoesNotAllocateAndBadGainsAreRefused) {
  const Model m = ur5();
  const VectorX q = VectorX::Constant(m.nv, 0.2), z = VectorX::Zero(m.nv), k = VectorX::Constant(m.nv, 10.0);
  JointSpaceController a(m, JointSpaceController::Law::ComputedTorque, k, k), b(m, JointSpaceController::Law::Impedance, k, k);
  VectorX tau(m.nv);
  {
    test::Counter c;
    a.tick(q, z, z, z, z, tau);
    b.tick(q, z, z, z, z, tau);
    EXPECT_EQ(c.count(), 0);
  }
  EXPECT_THROW(JointSpaceController(m, JointSpaceController::Law::Impedance, -k, k), ArgumentError);
  EXPECT_THROW(JointSpaceController(m, JointSpaceController::Law::Impedance, VectorX::Ones(2), k), ArgumentError);
}

}  // namespace
