// SPDX-License-Identifier: BSD-3-Clause
// Unit tests of the contact problem and its solvers: the assembled Jacobian against the body's
// point velocity, A against a dense J M^-1 J^T, the optimality conditions of each solver's
// solution, Lemke against PGS on random LCPs, Lemke's ray, the softness mapping, no allocation.
#include <gtest/gtest.h>

#include <random>

#include "alloc_counter.hpp"
#include "sinew/contact/lcp.hpp"
#include "sinew/contact/softness.hpp"
#include "sinew/error.hpp"
#include "solver_fixture.hpp"

using namespace sinew;
using namespace sinew::contact;
using namespace sinew::contact::test;

namespace {

// Two cubes, the upper one tilted, sliding and spinning on the lower one, which slides on the
// ground: contacts on two trees, body-body and world-body, with a random velocity.
Sim tumbling(const SolverOptions& o, std::uint64_t seed = 7) {
  Scene sc;
  sc.n = 2;
  Sim sim(sc, o);
  std::mt19937 rng(static_cast<unsigned>(seed));
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Quaternion tilt(Eigen::AngleAxisd(0.02, Vector3(u(rng), u(rng), 0).normalized()));
  sim.q.segment<4>(10) = tilt.coeffs();
  sim.q[9] -= 1e-3;  // pressed into the lower cube
  sim.q[2] -= 1e-4;
  for (int i = 0; i < sim.model.nv; ++i) sim.v[i] = 0.5 * u(rng);
  sim.v[2] = -0.2, sim.v[8] = -0.3;  // approaching
  return sim;
}

// Runs the first half of a step (everything up to the solve) at the current state.
void prepare(Sim& sim) {
  forward_kinematics(sim.model, sim.data, sim.q);
  compute_joint_jacobians(sim.model, sim.data);
  crba(sim.model, sim.data, sim.q);
  factorize_mass_matrix(sim.model, sim.data);
  sim.tmp = -nonlinear_effects(sim.model, sim.data, sim.q, sim.v);
  solve_mass_matrix(sim.model, sim.data, sim.tmp);
  sim.v_free = sim.v + sim.dt * sim.tmp;
  const int nc = sim.detect();
  ASSERT_EQ(assemble(sim.model, sim.data, std::span<const ContactPoint>(sim.contacts.data(), nc), sim.v, sim.v_free,
                     sim.dt, sim.ws),
            SolveStatus::Converged);
}

}  // namespace

TEST(ContactProblem, JacobianGivesThePointVelocities) {
  Sim sim = tumbling(SolverOptions{});
  prepare(sim);
  SolverWorkspace& ws = sim.ws;
  ASSERT_GE(ws.nc, 5);
  const VectorX c = ws.J.topRows(3 * ws.nc) * sim.v;
  for (int k = 0; k < ws.nc; ++k) {
    const ContactPoint& cp = ws.contacts[k];
    auto point_velocity = [&](int body) -> Vector3 {
      if (body == 0) return Vector3::Zero();
      const int i = body - 1;
      const Matrix3 R = sim.rotation(i);
      return R * sim.v.segment<3>(6 * i) + (R * sim.v.segment<3>(6 * i + 3)).cross(cp.position - sim.position(i));
    };
    const Vector3 expected = cp.frame.transpose() * (point_velocity(cp.body_b) - point_velocity(cp.body_a));
    EXPECT_LT((c.segment<3>(3 * k) - expected).norm(), 1e-12) << "contact " << k;
    EXPECT_LT((ws.c.segment<3>(3 * k) - expected).norm(), 1e-12);
  }
  // A = J M^-1 J^T, dense (formed on demand: the convex solver does not need it), c_free = J v_free
  EXPECT_FALSE(ws.delassus_ready);
  compute_delassus(sim.model, sim.data, ws);
  const int m = 3 * ws.nc;
  const MatrixX Jd = ws.J.topRows(m);
  const MatrixX A = Jd * sim.data.M.inverse() * Jd.transpose();
  EXPECT_LT((ws.A.topLeftCorner(m, m) - A).norm(), 1e-10 * A.norm());
  EXPECT_LT((ws.c_free.head(m) - Jd * sim.v_free).norm(), 1e-12);
}

TEST(ContactProblem, TooManyContacts) {
  Sim sim(Scene{}, SolverOptions{});
  prepare(sim);
  ASSERT_EQ(sim.ws.nc, 4);  // four corners touch
  SolverWorkspace small(sim.model, 3);
  EXPECT_EQ(assemble(sim.model, sim.data, std::span<const ContactPoint>(sim.contacts.data(), 4), sim.v, sim.v, 1e-3, small),
            SolveStatus::TooManyContacts);
  EXPECT_EQ(small.nc, 0);
  EXPECT_STREQ(to_string(SolveStatus::TooManyContacts), "too many contacts");
  EXPECT_STREQ(solver_type_name(SolverType::Lemke), "lemke");
}

// Hard-contact conditions: lambda_n >= 0, c_n+ >= target, complementarity, friction in the cone
// and, for a sliding contact, opposite to the slip at the cone's limit.
void expect_lcp_solution(const SolverWorkspace& ws, const SolverOptions& o, double tol) {
  const int m = 3 * ws.nc;
  const VectorX c = ws.c_free.head(m) + ws.A.topLeftCorner(m, m) * ws.lambda.head(m);
  for (int k = 0; k < ws.nc; ++k) {
    const ContactPoint& cp = ws.contacts[k];
    const Vector3 l = ws.lambda.segment<3>(3 * k);
    double target = cp.depth > o.slop ? std::min(o.erp * (cp.depth - o.slop) / ws.dt, o.max_correction_velocity)
                                      : (cp.depth < 0 ? cp.depth / ws.dt : 0.0);
    if (cp.restitution > 0 && -ws.c[3 * k] > o.restitution_threshold) target = std::max(target, -cp.restitution * ws.c[3 * k]);
    EXPECT_GE(l[0], -tol);
    EXPECT_GE(c[3 * k] - target, -tol) << "contact " << k;
    EXPECT_LE(std::abs(l[0] * (c[3 * k] - target)), tol);
    const double mu = ws.c.segment<2>(3 * k + 1).norm() > 1e-3 ? cp.mu_kinetic : cp.mu_static;
    EXPECT_LE(l.tail<2>().norm(), mu * l[0] * (1 + 1e-9) + tol);
    const Eigen::Vector2d slip = c.segment<2>(3 * k + 1);
    if (slip.norm() > 1e-6 && l[0] > 1e-9 && o.type == SolverType::PGS) {  // elliptic: exactly opposite, at mu lambda_n
      EXPECT_NEAR(l.tail<2>().dot(slip) / slip.norm(), -mu * l[0], tol) << "contact " << k;
    }
    if (slip.norm() > 1e-6 && l[0] > 1e-9) {
      EXPECT_LT(l.tail<2>().dot(slip), 0.0);  // dissipates
    }
  }
}

TEST(ContactSolvers, PgsSolutionIsComplementary) {
  SolverOptions o;
  o.type = SolverType::PGS;
  o.max_sweeps = 100000;
  o.pgs_tolerance = 1e-13;
  Sim sim = tumbling(o);
  prepare(sim);
  ASSERT_EQ(solve(sim.model, sim.data, o, sim.ws), SolveStatus::Converged);
  expect_lcp_solution(sim.ws, o, 1e-8);
}

TEST(ContactSolvers, LemkeSolutionIsComplementary) {
  SolverOptions o;
  o.type = SolverType::Lemke, o.cone = ConeType::Pyramid8;
  Sim sim = tumbling(o);
  prepare(sim);
  ASSERT_EQ(solve(sim.model, sim.data, o, sim.ws), SolveStatus::Converged);
  expect_lcp_solution(sim.ws, o, 1e-8);
  EXPECT_LT(sim.ws.residual, 1e-8);
}

TEST(ContactSolvers, ConvexSolutionIsTheDualOptimum) {
  // min 1/2 l^T (A + R) l + l^T (c_free - c_ref) over the cones: l in K, g = (A + R) l +
  // c_free - c_ref in the dual cone K* (|g_t| <= g_n / mu), l . g = 0, per contact.
  SolverOptions o;
  Sim sim = tumbling(o);
  prepare(sim);
  ASSERT_EQ(solve(sim.model, sim.data, o, sim.ws), SolveStatus::Converged);
  SolverWorkspace& ws = sim.ws;
  const VectorX dv = ws.dv;  // M^-1 J^T lambda by a solve with M's factor
  compute_delassus(sim.model, sim.data, ws);
  const int m = 3 * ws.nc;
  const VectorX g = (ws.A.topLeftCorner(m, m) + MatrixX(convex_regularizer(ws).head(m).asDiagonal())) * ws.lambda.head(m) +
                    ws.c_free.head(m) - convex_reference_velocity(ws).head(m);
  int active = 0;
  for (int k = 0; k < ws.nc; ++k) {
    const Vector3 l = ws.lambda.segment<3>(3 * k), gk = g.segment<3>(3 * k);
    const double mu = convex_friction(ws)[k];
    EXPECT_GE(l[0], 0.0);
    EXPECT_LE(l.tail<2>().norm(), mu * l[0] * (1 + 1e-9) + 1e-12);
    EXPECT_GE(gk[0] / mu - gk.tail<2>().norm(), -1e-9);
    EXPECT_LE(std::abs(l.dot(gk)), 1e-12);
    active += l[0] > 0;
  }
  EXPECT_GT(active, 2);
  // and v+ = v_free + M^-1 J^T lambda
  const VectorX dv_dense = sim.data.M.ldlt().solve(ws.J.topRows(m).transpose() * ws.lambda.head(m));
  EXPECT_LT((dv - dv_dense).norm(), 1e-12 * (1.0 + dv_dense.norm()));
  EXPECT_LE(ws.iterations, 20);
}

TEST(ContactSolvers, CopiedWorkspaceIsIndependent) {
  // A copy carries the assembled problem and the solvers' scratch: solving the copy gives the
  // original's answer, and a copy made before a solve is not changed by the original's solve.
  SolverOptions o;
  Sim sim = tumbling(o);
  prepare(sim);
  const SolverWorkspace before = sim.ws;
  ASSERT_EQ(solve(sim.model, sim.data, o, sim.ws), SolveStatus::Converged);
  EXPECT_GT(sim.ws.lambda.head(3 * sim.ws.nc).norm(), 0.0);
  EXPECT_NE(convex_regularizer(before).head(3 * sim.ws.nc), convex_regularizer(sim.ws).head(3 * sim.ws.nc));
  SolverWorkspace copy = before;
  ASSERT_EQ(solve(sim.model, sim.data, o, copy), SolveStatus::Converged);
  EXPECT_EQ(copy.lambda, sim.ws.lambda);
  EXPECT_EQ(copy.dv, sim.ws.dv);
  EXPECT_EQ(convex_regularizer(copy), convex_regularizer(sim.ws));
  SolverWorkspace assigned(sim.model, 1);
  assigned = copy;
  EXPECT_EQ(assigned.max_contacts, copy.max_contacts);
  EXPECT_EQ(convex_regularizer(assigned), convex_regularizer(copy));
}

TEST(ContactSolvers, LemkeAndPgsAgreeOnRandomLcps) {
  // frictionless contacts with a random positive definite A: the LCP's solution is unique
  std::mt19937 rng(3);
  std::normal_distribution<double> n01;
  for (int trial = 0; trial < 20; ++trial) {
    const int nc = 1 + trial % 8;
    Model model = make_model(Scene{});
    Data data(model);
    SolverWorkspace a(model, nc), b(model, nc);
    for (SolverWorkspace* ws : {&a, &b}) {
      ws->nc = nc, ws->dt = 1e-3;
      for (int k = 0; k < nc; ++k) {
        ws->contacts[k] = ContactPoint{};
        ws->contacts[k].mu_static = ws->contacts[k].mu_kinetic = 0.0;
      }
    }
    MatrixX Jr(3 * nc, 3 * nc + 2);
    for (int i = 0; i < Jr.size(); ++i) Jr.data()[i] = n01(rng);
    const MatrixX A = Jr * Jr.transpose() / (3 * nc) + 0.05 * MatrixX::Identity(3 * nc, 3 * nc);
    VectorX cf(3 * nc);
    for (int i = 0; i < cf.size(); ++i) cf[i] = n01(rng);
    for (SolverWorkspace* ws : {&a, &b}) {
      ws->A.topLeftCorner(3 * nc, 3 * nc) = A;
      ws->c_free.head(3 * nc) = cf;
    }
    SolverOptions pgs;
    pgs.type = SolverType::PGS, pgs.pgs_tolerance = 1e-14, pgs.max_sweeps = 200000;
    SolverOptions lemke;
    lemke.type = SolverType::Lemke;
    ASSERT_EQ(solve(model, data, pgs, a), SolveStatus::Converged) << trial;
    ASSERT_EQ(solve(model, data, lemke, b), SolveStatus::Converged) << trial;
    for (int k = 0; k < nc; ++k) EXPECT_NEAR(a.lambda[3 * k], b.lambda[3 * k], 1e-8) << "trial " << trial;
  }
}

TEST(Lemke, SolvesASmallLcpAndReportsARay) {
  LemkeWorkspace ws(4);
  VectorX z(2);
  MatrixX M(2, 2);
  M << 2, 1, 1, 2;
  VectorX q(2);
  q << -5, -6;  // z = (4/3, 7/3), w = 0
  ASSERT_EQ(lemke(M, q, z, ws, 100), SolveStatus::Converged);
  EXPECT_NEAR(z[0], 4.0 / 3.0, 1e-12);
  EXPECT_NEAR(z[1], 7.0 / 3.0, 1e-12);
  q << 1, -1;  // z = (0, 0.5)
  ASSERT_EQ(lemke(M, q, z, ws, 100), SolveStatus::Converged);
  EXPECT_NEAR(z[0], 0.0, 1e-12);
  EXPECT_NEAR(z[1], 0.5, 1e-12);
  // infeasible: w = -z1 - 1 >= 0 cannot hold with z1 >= 0
  MatrixX Mi(1, 1);
  Mi << -1;
  VectorX qi(1), zi(1);
  qi << -1;
  EXPECT_EQ(lemke(Mi, qi, zi, ws, 100), SolveStatus::Infeasible);
  EXPECT_EQ(zi[0], 0.0);
  EXPECT_EQ(lemke(M, q, z, ws, 0), SolveStatus::MaxIterations);
  VectorX big(5);
  EXPECT_EQ(lemke(MatrixX::Identity(5, 5), big, big, ws, 10), SolveStatus::NumericalFailure);
}

TEST(Softness, ImpedanceAndGainsAreMuJoCos) {
  const Softness s;  // solimp (0.9, 0.95, 0.001, 0.5, 2)
  EXPECT_DOUBLE_EQ(impedance(s, 0.0), 0.9);
  EXPECT_DOUBLE_EQ(impedance(s, 0.0005), 0.925);
  EXPECT_DOUBLE_EQ(impedance(s, 0.00025), 0.9 + 0.05 * 0.125);  // y = x^2 / mid = 0.125
  EXPECT_DOUBLE_EQ(impedance(s, -0.01), 0.95);
  const ReferenceGains g = reference_gains(s, 1e-3);
  EXPECT_DOUBLE_EQ(g.damping, 2.0 / (0.95 * 0.02));
  EXPECT_DOUBLE_EQ(g.stiffness, 1.0 / (0.95 * 0.95 * 0.02 * 0.02));
  Softness fast;
  fast.time_constant = 1e-3;  // refsafe: tau >= 2 dt
  EXPECT_DOUBLE_EQ(reference_gains(fast, 1e-3).damping, 2.0 / (0.95 * 2e-3));
  Softness neg;
  neg.time_constant = -1e4, neg.damping_ratio = -50;
  EXPECT_DOUBLE_EQ(reference_gains(neg, 1e-3).stiffness, 1e4 / (0.95 * 0.95));
  EXPECT_DOUBLE_EQ(reference_gains(neg, 1e-3).damping, 50 / 0.95);
  EXPECT_THROW(softness_from_spring(-1, 0, 1), ArgumentError);
  EXPECT_THROW(softness_from_penetration(10, 0, 1, 1), ArgumentError);
}

// A body resting on contacts whose softness comes from physical units sinks load / k.
TEST(Softness, RestingBodySinksLoadOverStiffness) {
  for (const double k : {2e4, 1e5}) {
    for (const Scene::Kind kind : {Scene::Kind::Sphere, Scene::Kind::Box}) {
      Scene sc;
      sc.kind = kind, sc.mass = 2.0;
      const int n = kind == Scene::Kind::Box ? 4 : 1;  // contacts sharing the load
      // contact mass m = 1 / w = the free body's mass whatever the contact count (softness.hpp);
      // damping c = 2 sqrt(k m / n) per contact, critical on the contact's share of the mass
      sc.material.softness = softness_from_spring(k / n, 2.0 * std::sqrt(k / n * sc.mass / n), sc.mass);
      Sim sim(sc, SolverOptions{});
      for (int s = 0; s < 3000; ++s) ASSERT_EQ(sim.step(), SolveStatus::Converged);
      const double pen = sc.half - sim.position(0).z(), expected = sc.mass * kG / k;
      EXPECT_NEAR(pen, expected, 0.01 * expected) << "k " << k << (n == 4 ? " box" : " sphere");
    }
  }
  // the same from a penetration under a load
  Scene sc;
  sc.kind = Scene::Kind::Sphere;
  sc.material.softness = softness_from_penetration(kG, 2e-3, 1.0, 1.0);
  Sim sim(sc, SolverOptions{});
  for (int s = 0; s < 3000; ++s) sim.step();
  EXPECT_NEAR(sc.half - sim.position(0).z(), 2e-3, 2e-5);
}

TEST(ContactSolvers, ConvexRegulariserScale) {
  // R_n = (1 - d) / d w with w the bodies' inverse weights (MuJoCo's diagApprox; a free cube:
  // 1 / mass, world 0) by default, and w = A_nn with exact_regularizer; R_t = R_n / impratio.
  for (const bool exact : {false, true}) {
    SolverOptions o;
    o.exact_regularizer = exact;
    Sim sim = tumbling(o);
    prepare(sim);
    SolverWorkspace& ws = sim.ws;
    ASSERT_EQ(solve(sim.model, sim.data, o, ws), SolveStatus::Converged);
    EXPECT_EQ(ws.delassus_ready, exact);  // the default never forms A
    EXPECT_NEAR(ws.body_weight[1], 1.0 / sim.scene.mass, 1e-12);
    EXPECT_EQ(ws.body_weight[0], 0.0);
    compute_delassus(sim.model, sim.data, ws);
    for (int k = 0; k < ws.nc; ++k) {
      const ContactPoint& cp = ws.contacts[k];
      const double d = impedance(cp.softness, -cp.depth);
      const double w = exact ? ws.A(3 * k, 3 * k) : ws.body_weight[cp.body_a] + ws.body_weight[cp.body_b];
      EXPECT_NEAR(convex_regularizer(ws)[3 * k], (1 - d) / d * w, 1e-12 * convex_regularizer(ws)[3 * k]) << k;
      EXPECT_NEAR(convex_regularizer(ws)[3 * k + 1], convex_regularizer(ws)[3 * k] / o.impratio, 1e-12 * convex_regularizer(ws)[3 * k]);
    }
  }
}

TEST(ContactSolvers, AssembleAndSolveDoNotAllocate) {
  for (const SolverType type : {SolverType::Convex, SolverType::PGS, SolverType::Lemke}) {
    SolverOptions o;
    o.type = type;
    Sim sim = tumbling(o);
    sim.step();  // warm up (the fixture's own vectors exist)
    std::vector<ContactPoint> contacts(sim.contacts);
    prepare(sim);
    const int nc = sim.ws.nc;
    sinew::test::Counter counter;
    for (int s = 0; s < 5; ++s) {
      const SolveStatus a = assemble(sim.model, sim.data, std::span<const ContactPoint>(sim.contacts.data(), nc),
                                     sim.v, sim.v_free, sim.dt, sim.ws);
      const SolveStatus b = solve(sim.model, sim.data, o, sim.ws);
      EXPECT_EQ(a, SolveStatus::Converged);
      EXPECT_TRUE(b == SolveStatus::Converged || b == SolveStatus::MaxIterations);
    }
    EXPECT_EQ(counter.count(), 0) << solver_type_name(type);
  }
}
