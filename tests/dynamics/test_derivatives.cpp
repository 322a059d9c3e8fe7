// SPDX-License-Identifier: BSD-3-Clause
// Analytic derivatives of RNEA and of forward dynamics against central finite differences on the
// configuration space (through integrate), on every bundled model, fixed base and free flyer.
#include <gtest/gtest.h>

#include "dyn_cases.hpp"
#include "sinew/dynamics/aba.hpp"
#include "sinew/dynamics/forward_dynamics_derivatives.hpp"
#include "sinew/dynamics/cholesky.hpp"
#include "sinew/dynamics/crba.hpp"
#include "sinew/dynamics/rnea.hpp"
#include "sinew/dynamics/rnea_derivatives.hpp"

using namespace sinew;
using namespace sinew::test;

namespace {

class Derivatives : public ::testing::TestWithParam<DynCase> {
 protected:
  void SetUp() override {
    model = load_case(GetParam());
    for (const JointModel& j : model.joints)
      if (j.nv == 1) model.armature[j.idx_v] = 0.02;
  }
  Model model;
};

// Central differences of f along the configuration space (q) and along a vector argument (x).
template <class F>
MatrixX fd_q(const Model& m, const VectorX& q, F&& f, double eps = 1e-6) {
  MatrixX out(f(q).size(), m.nv);
  VectorX qp(m.nq), qm(m.nq), e = VectorX::Zero(m.nv);
  for (int k = 0; k < m.nv; ++k) {
    e.setZero();
    e[k] = eps;
    integrate(m, q, e, qp);
    integrate(m, q, -e, qm);
    out.col(k) = (f(qp) - f(qm)) / (2 * eps);
  }
  return out;
}
template <class F>
MatrixX fd_x(const VectorX& x, F&& f, double eps = 1e-6) {
  MatrixX out(f(x).size(), x.size());
  for (int k = 0; k < x.size(); ++k) {
    VectorX xp = x, xm = x;
    xp[k] += eps;
    xm[k] -= eps;
    out.col(k) = (f(xp) - f(xm)) / (2 * eps);
  }
  return out;
}
double rel(const MatrixX& a, const MatrixX& b) { return (a - b).cwiseAbs().maxCoeff() / (1.0 + b.cwiseAbs().maxCoeff()); }

TEST_P(Derivatives, RneaAgainstFiniteDifferences) {
  Data d(model), dfd(model);
  std::uint64_t seed = 21;
  for (int s = 0; s < 3; ++s) {
    const VectorX q = random_configuration(model, seed + 7 * s);
    const VectorX v = random_vector(model.nv, seed), a = random_vector(model.nv, seed);
    rnea_derivatives(model, d, q, v, a);
    EXPECT_LT(rel(d.tau, rnea(model, dfd, q, v, a)), 1e-13);
    const MatrixX dq = fd_q(model, q, [&](const VectorX& x) { return VectorX(rnea(model, dfd, x, v, a)); });
    const MatrixX dv = fd_x(v, [&](const VectorX& x) { return VectorX(rnea(model, dfd, q, x, a)); });
    EXPECT_LT(rel(d.derivatives->dtau_dq, dq), 1e-6) << "sample " << s << "\nanalytic\n" << d.derivatives->dtau_dq << "\nfd\n" << dq;
    EXPECT_LT(rel(d.derivatives->dtau_dv, dv), 1e-6) << "sample " << s;
  }
}

TEST_P(Derivatives, ForwardDynamicsAgainstFiniteDifferences) {
  Data d(model), dfd(model);
  std::uint64_t seed = 22;
  for (int s = 0; s < 3; ++s) {
    const VectorX q = random_configuration(model, seed + 5 * s);
    const VectorX v = random_vector(model.nv, seed), tau = random_vector(model.nv, seed, 5.0);
    ASSERT_TRUE(forward_dynamics_derivatives(model, d, q, v, tau));
    EXPECT_LT(rel(d.ddq, aba(model, dfd, q, v, tau)), 1e-12);
    const MatrixX dq = fd_q(model, q, [&](const VectorX& x) { return VectorX(aba(model, dfd, x, v, tau)); });
    const MatrixX dv = fd_x(v, [&](const VectorX& x) { return VectorX(aba(model, dfd, q, x, tau)); });
    const MatrixX dtau = fd_x(tau, [&](const VectorX& x) { return VectorX(aba(model, dfd, q, v, x)); });
    EXPECT_LT(rel(d.derivatives->ddq_dq, dq), 1e-6) << "sample " << s;
    EXPECT_LT(rel(d.derivatives->ddq_dv, dv), 1e-6) << "sample " << s;
    EXPECT_LT(rel(d.Minv, dtau), 1e-6) << "sample " << s;
  }
}

INSTANTIATE_TEST_SUITE_P(AllModels, Derivatives, ::testing::ValuesIn(dyn_cases()),
                         [](const auto& info) { return info.param.name(); });

}  // namespace
