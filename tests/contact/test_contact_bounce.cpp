// SPDX-License-Identifier: BSD-3-Clause
// Bouncing ball (scenario 3 of docs/testing.md) on the fixed-step loop of solver_fixture.hpp: the convex
// solver's rebound for MuJoCo's solref rows against MuJoCo 2.2 run on the scenario's MJCF in the
// same test, and Newton restitution e of the LCP solvers.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "solver_fixture.hpp"

using namespace sinew;
using namespace sinew::contact;
using namespace sinew::contact::test;

namespace {

// Apex heights (of the lowest point) after the first three bounces, from 1 m, 6 s.
std::vector<double> sinew_apexes(const SolverOptions& o, const Softness& soft, double e) {
  Scene sc;
  sc.kind = Scene::Kind::Sphere;
  sc.material.softness = soft;
  sc.material.mu_static = sc.material.mu_kinetic = 1.0;  // the MJCF default friction
  sc.material.restitution = e;
  Sim sim(sc, o);
  sim.q[2] = 1.05;
  std::vector<double> h;
  double vz_prev = 0.0;
  for (int k = 0; k < 6000 && h.size() < 3; ++k) {
    const SolveStatus st = sim.step();
    EXPECT_TRUE(st == SolveStatus::Converged || st == SolveStatus::MaxIterations) << to_string(st);
    const double vz = sim.velocity(0).z();
    if (vz_prev > 0.0 && vz <= 0.0) h.push_back(sim.position(0).z() - 0.05);
    vz_prev = vz;
  }
  return h;
}

std::vector<double> mujoco_apexes(double solref0, double solref1) {
  char err[1000] = "";
  mjModel* m = mj_loadXML(SINEW_MODELS_DIR "/scenes/bouncing_ball.xml", nullptr, err, sizeof err);
  EXPECT_NE(m, nullptr) << err;
  if (!m) return {};
  for (int g = 0; g < m->ngeom; ++g) m->geom_solref[2 * g] = solref0, m->geom_solref[2 * g + 1] = solref1;
  mjData* d = mj_makeData(m);
  std::vector<double> h;
  double vz_prev = 0.0;
  for (int k = 0; k < 6000 && h.size() < 3; ++k) {
    mj_step(m, d);
    if (vz_prev > 0.0 && d->qvel[2] <= 0.0) h.push_back(d->qpos[2] - 0.05);
    vz_prev = d->qvel[2];
  }
  mj_deleteData(d);
  mj_deleteModel(m);
  return h;
}

double e1(const std::vector<double>& h) { return h.empty() || h[0] <= 0 ? 0.0 : std::sqrt(h[0] / 1.0); }

}  // namespace

class ConvexBounce : public ::testing::TestWithParam<std::pair<double, double>> {};

TEST_P(ConvexBounce, ReboundMatchesMuJoCo) {
  const auto [tc, dr] = GetParam();
  Softness soft;
  soft.time_constant = tc, soft.damping_ratio = dr;
  const std::vector<double> hs = sinew_apexes(SolverOptions{}, soft, 0.0), hm = mujoco_apexes(tc, dr);
  ASSERT_GE(hs.size(), 2u);
  ASSERT_GE(hm.size(), 2u);
  EXPECT_NEAR(e1(hs), e1(hm), 0.03);
  for (std::size_t i = 1; i < hs.size(); ++i) EXPECT_LE(hs[i], 1.01 * hs[i - 1]) << "energy gain at bounce " << i + 1;
  EXPECT_LE(hs[0], 1.01);
  std::printf("solref (%g, %g): sinew h %.4f %.4f e1 %.3f | MuJoCo h %.4f %.4f e1 %.3f\n", tc, dr, hs[0], hs[1], e1(hs),
              hm[0], hm[1], e1(hm));
}

// The rows of scenario 3 of docs/testing.md that MuJoCo runs stably (the default (0.02, 1) does not bounce).
INSTANTIATE_TEST_SUITE_P(Rows, ConvexBounce,
                         ::testing::Values(std::pair{0.02, 0.5}, std::pair{0.02, 0.2}, std::pair{0.02, 0.1},
                                           std::pair{0.02, 0.05}, std::pair{0.005, 0.5}, std::pair{0.002, 1.0},
                                           std::pair{-1e4, 0.0}, std::pair{-1e5, 0.0}, std::pair{-1e5, -63.25}));

TEST(ConvexBounce, DefaultSoftnessDoesNotBounce) {
  const std::vector<double> h = sinew_apexes(SolverOptions{}, Softness{}, 0.0);
  EXPECT_TRUE(h.empty() || h[0] < 1e-3);
}

class Restitution : public ::testing::TestWithParam<std::tuple<SolverType, double>> {};

TEST_P(Restitution, NewtonCoefficient) {
  const auto [type, e] = GetParam();
  SolverOptions o;
  o.type = type;
  if (type == SolverType::Lemke) o.cone = ConeType::Pyramid4;
  const std::vector<double> h = sinew_apexes(o, Softness{}, e);
  if (e == 0.0) {
    EXPECT_TRUE(h.empty() || h[0] < 1e-3) << h[0];
    return;
  }
  ASSERT_GE(h.size(), 2u);
  EXPECT_NEAR(std::sqrt(h[0]), e, 0.02);
  EXPECT_NEAR(std::sqrt(h[1] / h[0]), e, 0.02);
  std::printf("%s e = %.1f: h %.4f %.4f e1 %.4f e2 %.4f\n", solver_type_name(type), e, h[0], h[1], std::sqrt(h[0]),
              std::sqrt(h[1] / h[0]));
}

INSTANTIATE_TEST_SUITE_P(Solvers, Restitution,
                         ::testing::Combine(::testing::Values(SolverType::PGS, SolverType::Lemke),
                                            ::testing::Values(0.0, 0.5, 0.8)));
