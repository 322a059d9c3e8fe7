// SPDX-License-Identifier: BSD-3-Clause
// Identities between the dynamics algorithms on every bundled model, fixed base and free flyer:
// ABA inverts RNEA, CRBA + L^T D L agrees with ABA, CRBA equals RNEA column by column, M^-1 M = I,
// RNEA(q, v, 0) = h, RNEA(q, 0, 0) = G, C v = h - G, C + C^T = Mdot by finite differences,
// external wrenches enter as -J^T f, power balance dE/dt = v^T tau, centroidal momentum rates.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "dyn_cases.hpp"
#include "sinew/dynamics/aba.hpp"
#include "sinew/dynamics/centroidal.hpp"
#include "sinew/dynamics/cholesky.hpp"
#include "sinew/dynamics/coriolis.hpp"
#include "sinew/dynamics/crba.hpp"
#include "sinew/dynamics/energy.hpp"
#include "sinew/dynamics/rnea.hpp"
#include "sinew/kinematics/center_of_mass.hpp"
#include "sinew/kinematics/jacobian.hpp"

using namespace sinew;
using namespace sinew::test;

namespace {

class Identities : public ::testing::TestWithParam<DynCase> {
 protected:
  void SetUp() override {
    model = load_case(GetParam());
    // A little armature on the 1-dof joints (where motors are), so that its treatment is exercised.
    for (const JointModel& j : model.joints)
      if (j.nv == 1) model.armature[j.idx_v] = 0.01 * (j.idx_v % 3);
  }
  Model model;
  static constexpr int kSamples = 20;
};

TEST_P(Identities, AbaInvertsRnea) {
  Data d(model);
  std::uint64_t seed = 11;
  for (int s = 0; s < kSamples; ++s) {
    const VectorX q = random_configuration(model, seed + 1000 * s);
    const VectorX v = random_vector(model.nv, seed), a = random_vector(model.nv, seed);
    const VectorX tau = rnea(model, d, q, v, a);
    const VectorX qdd = aba(model, d, q, v, tau);
    EXPECT_LT(rel_err(qdd, a), 1e-9) << "sample " << s;
    ASSERT_TRUE(forward_dynamics_crba(model, d, q, v, tau));
    EXPECT_LT(rel_err(d.ddq, a), 1e-9) << "sample " << s;
  }
}

TEST_P(Identities, CrbaEqualsRneaColumnsAndIsSymmetricPositiveDefinite) {
  Data d(model), d2(model);
  std::uint64_t seed = 12;
  for (int s = 0; s < kSamples; ++s) {
    const VectorX q = random_configuration(model, seed + 77 * s);
    const MatrixX M = crba(model, d, q);
    EXPECT_LT((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-14 * (1 + M.cwiseAbs().maxCoeff()));
    const VectorX g = generalized_gravity(model, d2, q);
    const VectorX zero = VectorX::Zero(model.nv);
    for (int k = 0; k < model.nv; ++k) {
      VectorX e = zero;
      e[k] = 1.0;
      const VectorX col = rnea(model, d2, q, zero, e) - g;
      EXPECT_LT(rel_err(M.col(k), col), 1e-12) << "column " << k;
    }
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<MatrixX>(M).eigenvalues().minCoeff(), 0.0);
  }
}

TEST_P(Identities, FactorSolveAndInverse) {
  Data d(model);
  std::uint64_t seed = 13;
  for (int s = 0; s < kSamples; ++s) {
    const VectorX q = random_configuration(model, seed + 5 * s);
    const MatrixX& Minv = compute_minverse(model, d, q);
    const MatrixX I = MatrixX::Identity(model.nv, model.nv);
    EXPECT_LT((Minv * d.M - I).cwiseAbs().maxCoeff(), 1e-8) << "sample " << s;
    EXPECT_LT((Minv - Minv.transpose()).cwiseAbs().maxCoeff(), 1e-10 * (1 + Minv.cwiseAbs().maxCoeff()));
    const VectorX b = random_vector(model.nv, seed);
    VectorX x = b;
    solve_mass_matrix(model, d, x);
    EXPECT_LT(rel_err(d.M * x, b), 1e-10);
    EXPECT_LT(rel_err(x, VectorX(d.M.ldlt().solve(b))), 1e-8);
  }
}

TEST_P(Identities, NonlinearEffectsGravityAndCoriolis) {
  Data d(model);
  std::uint64_t seed = 14;
  for (int s = 0; s < kSamples; ++s) {
    const VectorX q = random_configuration(model, seed + 3 * s);
    const VectorX v = random_vector(model.nv, seed), zero = VectorX::Zero(model.nv);
    const VectorX tau0 = rnea(model, d, q, v, zero);
    const VectorX h = nonlinear_effects(model, d, q, v);
    EXPECT_LT(rel_err(h, tau0), 1e-13);
    const VectorX tauG = rnea(model, d, q, zero, zero);
    const VectorX g = generalized_gravity(model, d, q);
    EXPECT_LT(rel_err(g, tauG), 1e-13);
    const MatrixX C = coriolis_matrix(model, d, q, v);
    EXPECT_LT(rel_err(VectorX(C * v), VectorX(h - g)), 1e-10) << "sample " << s;
  }
}

TEST_P(Identities, MdotByFiniteDifferencesAndSkewProperty) {
  Data d(model);
  std::uint64_t seed = 15;
  const double eps = 1e-6;
  for (int s = 0; s < 5; ++s) {
    const VectorX q = random_configuration(model, seed + 9 * s);
    const VectorX v = random_vector(model.nv, seed);
    VectorX qp(model.nq), qm(model.nq);
    integrate(model, q, eps * v, qp);
    integrate(model, q, -eps * v, qm);
    const MatrixX Mp = crba(model, d, qp), Mm = crba(model, d, qm);
    const MatrixX Mdot_fd = (Mp - Mm) / (2 * eps);
    MatrixX Mdot(model.nv, model.nv);
    mass_matrix_time_derivative(model, d, q, v, Mdot);
    EXPECT_LT((Mdot - Mdot_fd).cwiseAbs().maxCoeff(), 1e-6 * (1 + Mdot_fd.cwiseAbs().maxCoeff())) << "sample " << s;
    const MatrixX S = Mdot_fd - 2 * d.C;  // skew-symmetric against the independent Mdot
    EXPECT_LT((S + S.transpose()).cwiseAbs().maxCoeff(), 1e-6 * (1 + Mdot_fd.cwiseAbs().maxCoeff()));
  }
}

TEST_P(Identities, ExternalWrenchesEnterAsMinusJacobianTranspose) {
  Data d(model), dj(model);
  std::uint64_t seed = 16;
  const VectorX q = random_configuration(model, seed);
  const VectorX v = random_vector(model.nv, seed), a = random_vector(model.nv, seed);
  std::vector<Force> fext(model.njoints());
  for (int i = 1; i < model.njoints(); ++i) fext[i] = Force(random_vector(6, seed, 5.0));
  const VectorX tau = rnea(model, d, q, v, a, fext);
  VectorX expected = rnea(model, dj, q, v, a);
  compute_joint_jacobians(model, dj, q);
  MatrixX J(6, model.nv);
  for (int i = 1; i < model.njoints(); ++i) {
    J.setZero();
    joint_jacobian(model, dj, i, ReferenceFrame::Local, J);
    expected -= J.transpose() * fext[i].vector();
  }
  EXPECT_LT(rel_err(tau, expected), 1e-12);
  // ABA with the same wrenches inverts it, and static torque is G - sum J^T f.
  EXPECT_LT(rel_err(aba(model, d, q, v, tau, fext), a), 1e-9);
  const VectorX ts = static_torque(model, d, q, fext);
  const VectorX zero = VectorX::Zero(model.nv);
  EXPECT_LT(rel_err(ts, VectorX(rnea(model, dj, q, zero, zero, fext))), 1e-14);
}

TEST_P(Identities, PowerBalance) {
  // Along the motion qdd = ABA(q, v, tau): dE/dt = v^T tau (no friction in these algorithms).
  Data d(model);
  std::uint64_t seed = 17;
  const double h = 1e-4;
  for (int s = 0; s < 5; ++s) {
    const VectorX q = random_configuration(model, seed + 31 * s);
    const VectorX v = random_vector(model.nv, seed), tau = random_vector(model.nv, seed, 3.0);
    const VectorX a = aba(model, d, q, v, tau);
    auto energy = [&](double t) {
      VectorX qt(model.nq);
      integrate(model, q, t * v + 0.5 * t * t * a, qt);
      const VectorX vt = v + t * a;
      return kinetic_energy(model, d, qt, vt) + potential_energy(model, d, qt);
    };
    // central differences at h and h/2, Richardson-extrapolated (the h^2 term is large on free flyers)
    const double d1 = (energy(h) - energy(-h)) / (2 * h), d2 = (energy(h / 2) - energy(-h / 2)) / h;
    const double dE = (4 * d2 - d1) / 3;
    const double power = v.dot(tau);
    EXPECT_NEAR(dE, power, 1e-6 * (1 + std::abs(power))) << "sample " << s;
    // kinetic energy is 1/2 v^T M v
    EXPECT_NEAR(kinetic_energy(model, d, q, v), 0.5 * v.dot(crba(model, d, q) * v), 1e-12 * (1 + v.squaredNorm()));
  }
}

TEST_P(Identities, CentroidalMomentum) {
  Data d(model), dc(model);
  std::uint64_t seed = 18;
  const double h = 1e-6;
  for (int s = 0; s < 5; ++s) {
    const VectorX q = random_configuration(model, seed + 13 * s);
    const VectorX v = random_vector(model.nv, seed), a = random_vector(model.nv, seed);
    centroidal_momentum_time_variation(model, d, q, v);
    // linear momentum = m vcom (same mass and centre of mass as center_of_mass())
    center_of_mass(model, dc, q, v);
    EXPECT_LT(rel_err(d.hg.linear, Vector3(dc.mass[0] * dc.vcom)), 1e-12);
    EXPECT_LT((d.com[0] - dc.com[0]).norm(), 1e-12);
    // dh_G/dt = A_G qdd + Adot_G v, against central differences along (q, v, a)
    auto hg = [&](double t) {
      VectorX qt(model.nq);
      integrate(model, q, t * v + 0.5 * t * t * a, qt);
      centroidal_momentum_matrix(model, dc, qt, v + t * a);
      return dc.hg.vector();
    };
    const Vector6 dh_fd = (hg(h) - hg(-h)) / (2 * h);
    const Vector6 dh = d.Ag * a + d.dAg_v.vector();
    EXPECT_LT(rel_err(dh, dh_fd), 1e-6) << "sample " << s;
  }
}

TEST_P(Identities, FreeFallMomentumRateIsGravity) {
  if (!GetParam().free_flyer) GTEST_SKIP() << "needs a floating base";
  Data d(model);
  std::uint64_t seed = 19;
  const VectorX q = random_configuration(model, seed);
  const VectorX v = random_vector(model.nv, seed);
  VectorX tau = random_vector(model.nv, seed, 2.0);
  tau.head<6>().setZero();  // joint torques are internal: only gravity acts on the whole robot
  const VectorX a = aba(model, d, q, v, tau);
  centroidal_momentum_time_variation(model, d, q, v);
  const Vector6 dh = d.Ag * a + d.dAg_v.vector();
  Vector6 expected = Vector6::Zero();
  expected.head<3>() = d.mass[0] * model.gravity.linear;
  EXPECT_LT((dh - expected).cwiseAbs().maxCoeff(), 1e-9 * d.mass[0] * 9.81);
  // locked inertia: moving the base alone, h_G = I_G (velocity of the frame at G, world axes)
  VectorX vb = VectorX::Zero(model.nv);
  vb.head<6>() = v.head<6>();
  centroidal_momentum_matrix(model, d, q, vb);
  const SE3& oMb = d.oMi[1];
  const Motion vb_world = oMb.act(Motion(Vector6(vb.head<6>())));
  const Motion vG(vb_world.linear - d.com[0].cross(vb_world.angular), vb_world.angular);
  EXPECT_LT(rel_err(d.hg.vector(), Vector6(d.Ig * vG.vector())), 1e-12);
}

INSTANTIATE_TEST_SUITE_P(AllModels, Identities, ::testing::ValuesIn(dyn_cases()),
                         [](const auto& info) { return info.param.name(); });

}  // namespace
