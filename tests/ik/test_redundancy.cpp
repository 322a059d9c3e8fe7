// SPDX-License-Identifier: BSD-3-Clause
// Null-space redundancy resolution: the task velocity is met exactly whatever the secondary
// motion, the secondary motion lowers its objective, and the gradients match finite differences.
#include <gtest/gtest.h>

#include "alloc_counter.hpp"
#include "sinew/ik/redundancy.hpp"
#include "sinew/kinematics/analysis.hpp"
#include "sinew/kinematics/forward.hpp"
#include "sinew/kinematics/jacobian.hpp"
#include "sinew/model/urdf.hpp"

using namespace sinew;

namespace {

Model panda() { return load_urdf(std::string(SINEW_MODELS_DIR) + "/panda.urdf"); }

TEST(Redundancy, TaskIsUntouchedBySecondaryMotion) {
  const Model m = panda();
  Data d(m);
  const int tip = m.frame_id("panda_link8");
  std::uint64_t seed = 3;
  MatrixX J(6, m.nv);
  VectorX qd(m.nv), qd0(m.nv);
  for (int s = 0; s < 20; ++s) {
    const VectorX q = random_configuration(m, 40 + s);
    compute_frame_jacobian(m, d, q, tip, ReferenceFrame::LocalWorldAligned, J);
    // panda.urdf has two finger joints that do not move link8: 7 of the 9 columns are the arm
    const MatrixX Ja = J.leftCols(7);
    Vector6 xd;
    for (int k = 0; k < 6; ++k) xd[k] = 2 * uniform01(seed) - 1;
    for (int k = 0; k < m.nv; ++k) qd0[k] = 10 * (2 * uniform01(seed) - 1);
    VectorX qa(7);
    ASSERT_TRUE(redundancy_step(Ja, xd, qd0.head(7), 0.0, qa));
    EXPECT_LT((Ja * qa - xd).cwiseAbs().maxCoeff(), 1e-10 * (1 + qd0.norm()));
    // the secondary part is in the null space: same task velocity as without it
    VectorX q_task(7);
    ASSERT_TRUE(redundancy_step(Ja, xd, VectorX::Zero(7), 0.0, q_task));
    EXPECT_LT((Ja * (qa - q_task)).cwiseAbs().maxCoeff(), 1e-10 * (1 + qd0.norm()));
    EXPECT_GT((qa - q_task).norm(), 1e-3);  // and it does move the joints
  }
}

TEST(Redundancy, JointLimitAvoidanceKeepsTheHandStill) {
  const Model m = panda();
  Data d(m);
  const int tip = m.frame_id("panda_link8");
  VectorX q = random_configuration(m, 7);
  forward_kinematics(m, d, q);
  const SE3 start = update_frame_placement(m, d, tip);
  auto H = [&](const VectorX& x) {
    double h = 0;
    for (int k = 0; k < 7; ++k) {
      const double lo = m.lower_position_limit[k], hi = m.upper_position_limit[k];
      h += std::pow((x[k] - 0.5 * (lo + hi)) / (hi - lo), 2);
    }
    return h / (2 * m.nv);
  };
  MatrixX J(6, m.nv);
  VectorX grad(m.nv), qa(7), v = VectorX::Zero(m.nv), qn(m.nq);
  // N grad: the part of the gradient the self-motion can follow (one dimension for a 7-dof arm)
  auto projected_gradient = [&](const VectorX& x) {
    compute_frame_jacobian(m, d, x, tip, ReferenceFrame::LocalWorldAligned, J);
    joint_limit_gradient(m, x, grad);
    VectorX Ng(7);
    redundancy_step(J.leftCols(7), Vector6::Zero(), grad.head(7), 0.0, Ng);
    return Ng.norm();
  };
  const double H0 = H(q), G0 = projected_gradient(q), dt = 1e-3;
  for (int it = 0; it < 2000; ++it) {
    compute_frame_jacobian(m, d, q, tip, ReferenceFrame::LocalWorldAligned, J);
    joint_limit_gradient(m, q, grad);
    ASSERT_TRUE(redundancy_step(J.leftCols(7), Vector6::Zero(), -200.0 * grad.head(7), 0.0, qa));
    v.setZero();
    v.head(7) = qa;
    integrate(m, q, dt * v, qn);
    q = qn;
  }
  forward_kinematics(m, d, q);
  const SE3 end = update_frame_placement(m, d, tip);
  EXPECT_LT(H(q), H0);                          // moved away from the limits ...
  EXPECT_LT(projected_gradient(q), 0.05 * G0);  // ... to the best the self-motion can do
  EXPECT_LT((end.translation - start.translation).norm(), 1e-4);  // Euler drift only (first order)
}

TEST(Redundancy, GradientsAgainstFiniteDifferences) {
  const Model m = panda();
  Data d(m);
  const int tip = m.frame_id("panda_link8");
  RedundancyWorkspace ws(m);
  const VectorX q = random_configuration(m, 11);
  VectorX g(m.nv), gp(m.nv);
  joint_limit_gradient(m, q, g);
  const VectorX qref = random_configuration(m, 12), w = VectorX::LinSpaced(m.nv, 0.5, 2.0);
  posture_gradient(m, q, qref, w, gp);
  MatrixX J(6, m.nv);
  auto manip = [&](const VectorX& x) {
    compute_frame_jacobian(m, d, x, tip, ReferenceFrame::LocalWorldAligned, J);
    return manipulability(J);
  };
  VectorX gm(m.nv);
  manipulability_gradient(m, d, q, tip, ws, gm);
  for (int k = 0; k < m.nv; ++k) {
    VectorX qp = q, qm = q;
    qp[k] += 1e-5;
    qm[k] -= 1e-5;
    const double lo = m.lower_position_limit[k], hi = m.upper_position_limit[k];
    auto Hl = [&](const VectorX& x) { return std::pow((x[k] - 0.5 * (lo + hi)) / (hi - lo), 2) / (2 * m.nv); };
    EXPECT_NEAR(g[k], (Hl(qp) - Hl(qm)) / 2e-5, 1e-7);
    EXPECT_NEAR(gp[k], w[k] * (q[k] - qref[k]), 1e-14);
    EXPECT_NEAR(gm[k], (manip(qp) - manip(qm)) / 2e-5, 1e-6);
  }
  VectorX out(7), ones = VectorX::Ones(7);
  const Vector6 xd = Vector6::Ones();
  {
    test::Counter c;
    redundancy_step(J.leftCols(7), xd, ones, 0.01, out);
    EXPECT_EQ(c.count(), 0) << "redundancy_step";
  }
  {
    test::Counter c;
    joint_limit_gradient(m, q, g);
    manipulability_gradient(m, d, q, tip, ws, gm);
    EXPECT_EQ(c.count(), 0) << "gradients";
  }
}

}  // namespace
