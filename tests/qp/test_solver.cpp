// SPDX-License-Identifier: BSD-3-Clause
// The dense QP solver: random strictly convex and semidefinite QPs of many shapes (fixed seeds)
// against the KKT conditions, problems with known solutions, infeasibility, redundant and
// degenerate constraints, warm start, iteration and time limits.
#include "qp_test_util.hpp"

using namespace sinew::qp;
using sinew::qp::test::expect_kkt;
using sinew::qp::test::random_problem;
using sinew::qp::test::Shape;

TEST(QpSolver, RandomStrictlyConvexSatisfyKkt) {
  const Shape shapes[] = {{1, 0, 0, false, 1},   {5, 0, 3, false, 5},  {5, 2, 4, true, 5},   {10, 3, 10, true, 10},
                          {20, 0, 40, true, 20}, {30, 10, 20, false, 30}, {40, 20, 60, true, 40}, {72, 39, 32, true, 72},
                          {8, 8, 0, false, 8},   {12, 0, 0, true, 12}};
  int solved = 0;
  for (const Shape& s : shapes)
    for (unsigned seed = 1; seed <= 10; ++seed) {
      const Problem p = random_problem(s, seed);
      Solver solver(s.n, s.m_eq, s.m_in);
      Result r(s.n, s.m_eq, s.m_in);
      solver.solve(p, r);
      SCOPED_TRACE("n " + std::to_string(s.n) + " seed " + std::to_string(seed));
      expect_kkt(p, r, 1e-9);
      EXPECT_EQ(r.prox_iterations, 0);
      solved += r.status == SolveStatus::Solved;
    }
  EXPECT_EQ(solved, 100);
}

TEST(QpSolver, RandomSemidefiniteSatisfyKkt) {
  const Shape shapes[] = {{6, 0, 4, true, 3}, {10, 2, 8, true, 5}, {20, 5, 15, true, 10}, {15, 0, 30, true, 1}, {30, 10, 10, true, 0}};
  for (const Shape& s : shapes)
    for (unsigned seed = 1; seed <= 8; ++seed) {
      const Problem p = random_problem(s, 100 + seed);
      Solver solver(s.n, s.m_eq, s.m_in);
      Result r(s.n, s.m_eq, s.m_in);
      solver.solve(p, r);
      SCOPED_TRACE("n " + std::to_string(s.n) + " rank " + std::to_string(s.rank_H) + " seed " + std::to_string(seed));
      expect_kkt(p, r, 1e-9);
      EXPECT_GT(r.prox_iterations, 0);
    }
}

TEST(QpSolver, ForcedProximalPassesAgreeWithDirectSolve) {
  const Problem p = random_problem({15, 4, 12, true, 15}, 7);
  Solver direct(15, 4, 12), prox(15, 4, 12);
  prox.settings.force_prox = true;
  Result a(15, 4, 12), b(15, 4, 12);
  direct.solve(p, a);
  prox.solve(p, b);
  expect_kkt(p, b, 1e-9);
  EXPECT_LE((a.x - b.x).lpNorm<Eigen::Infinity>(), 1e-6);  // unique solution; the passes stop at dual residual 1e-9
  EXPECT_NEAR(a.objective, b.objective, 1e-9 * (1 + std::abs(a.objective)));
}

TEST(QpSolver, UnconstrainedMinimiser) {
  Problem p(3, 0, 0);
  p.H << 4, 1, 0, 1, 3, 0, 0, 0, 2;
  p.g << 1, -2, 4;
  p.x_min.resize(0), p.x_max.resize(0);
  Solver s(3, 0, 0);
  Result r(3, 0, 0);
  ASSERT_EQ(s.solve(p, r), SolveStatus::Solved);
  const Vector expected = -p.H.ldlt().solve(p.g);
  EXPECT_LE((r.x - expected).norm(), 1e-12);
  EXPECT_EQ(r.iterations, 0);
}

TEST(QpSolver, BoxProjection) {
  Problem p(4, 0, 0);
  p.H.setIdentity();
  const Vector c = (Vector(4) << 2, -3, 0.5, 7).finished();
  p.g = -c;
  p.x_min.setConstant(-1);
  p.x_max.setConstant(1);
  p.x_max[3] = kInf;
  Solver s(4, 0, 0);
  Result r(4, 0, 0);
  ASSERT_EQ(s.solve(p, r), SolveStatus::Solved);
  EXPECT_LE((r.x - Vector((Vector(4) << 1, -1, 0.5, 7).finished())).norm(), 1e-14);
  EXPECT_EQ(r.active_bound[0], 1);
  EXPECT_EQ(r.active_bound[1], -1);
  EXPECT_EQ(r.active_bound[2], 0);
  EXPECT_NEAR(r.w[0], 1.0, 1e-14);   // H x + g + w = 0: 1 - 2 + w = 0
  EXPECT_NEAR(r.w[1], -2.0, 1e-14);  // -1 + 3 + w = 0
}

TEST(QpSolver, NocedalWrightExample16_4) {
  // minimise (x1 - 1)^2 + (x2 - 2.5)^2 subject to three rows and x >= 0 (Nocedal and Wright 2006,
  // example 16.4): x* = (1.4, 1.7), only the first row active.
  Problem p(2, 0, 3);
  p.H = 2 * Matrix::Identity(2, 2);
  p.g << -2, -5;
  p.C << 1, -2, -1, -2, -1, 2;
  p.l << -2, -6, -2;
  p.u.setConstant(kInf);
  p.x_min.setZero();
  Solver s(2, 0, 3);
  Result r(2, 0, 3);
  ASSERT_EQ(s.solve(p, r), SolveStatus::Solved);
  EXPECT_NEAR(r.x[0], 1.4, 1e-14);
  EXPECT_NEAR(r.x[1], 1.7, 1e-14);
  EXPECT_EQ(r.active_in, (IndexVector(3) << -1, 0, 0).finished());
  EXPECT_NEAR(r.z[0], -0.8, 1e-13);
}

TEST(QpSolver, EqualityConstrainedLeastNorm) {
  const int n = 6;
  Problem p(n, 1, 0);
  p.H.setIdentity();
  p.A.setOnes();
  p.b << 1;
  Solver s(n, 1, 0);
  Result r(n, 1, 0);
  ASSERT_EQ(s.solve(p, r), SolveStatus::Solved);
  EXPECT_LE((r.x - Vector::Constant(n, 1.0 / n)).norm(), 1e-15);
  EXPECT_NEAR(r.y[0], -1.0 / n, 1e-15);
}

TEST(QpSolver, InfeasibleEqualities) {
  Problem p(2, 2, 0);
  p.H.setIdentity();
  p.A << 1, 1, 2, 2;
  p.b << 1, 3;
  Solver s(2, 2, 0);
  Result r(2, 2, 0);
  EXPECT_EQ(s.solve(p, r), SolveStatus::Infeasible);
}

TEST(QpSolver, InfeasibleInequalitiesAndBounds) {
  Problem p(3, 1, 2);
  p.H.setIdentity();
  p.A << 1, 1, 1;
  p.b << 2;
  p.C << 1, 0, 0, 0, 1, 0;
  p.l << 1, 1.5;  // x1 >= 1, x2 >= 1.5 but x3 >= 0 and x1 + x2 + x3 = 2
  p.x_min.setZero();
  Solver s(3, 1, 2);
  Result r(3, 1, 2);
  EXPECT_EQ(s.solve(p, r), SolveStatus::Infeasible);
  p.l << 1, 0.5;  // now feasible
  ASSERT_EQ(s.solve(p, r), SolveStatus::Solved);
  expect_kkt(p, r, 1e-12);
}

TEST(QpSolver, InfeasibleRandomRowsAreDetected) {
  for (unsigned seed = 1; seed <= 10; ++seed) {
    Problem p = random_problem({12, 3, 8, true, 12}, 300 + seed);
    p.C.row(1) = p.C.row(0);  // two rows with the same normal and disjoint ranges
    p.l[0] = -kInf, p.u[0] = 0;
    p.l[1] = 1, p.u[1] = kInf;
    Solver s(12, 3, 8);
    Result r(12, 3, 8);
    EXPECT_EQ(s.solve(p, r), SolveStatus::Infeasible) << "seed " << seed;
  }
}

TEST(QpSolver, RedundantEqualitiesAreSkipped) {
  Problem p = random_problem({10, 4, 6, true, 10}, 11);
  Problem q(10, 8, 6);
  q.H = p.H, q.g = p.g, q.C = p.C, q.l = p.l, q.u = p.u, q.x_min = p.x_min, q.x_max = p.x_max;
  q.A << p.A, p.A.topRows(2) * 3 + p.A.bottomRows(2), p.A.row(0) - p.A.row(3), -p.A.row(1);  // rank 4
  q.b = q.A * p.A.colPivHouseholderQr().solve(p.b);
  q.b.head(4) = p.b;
  Solver s(10, 8, 6);
  Result r(10, 8, 6), r0(10, 4, 6);
  ASSERT_EQ(s.solve(q, r), SolveStatus::Solved);
  expect_kkt(q, r, 1e-9);
  Solver s0(10, 4, 6);
  s0.solve(p, r0);
  EXPECT_LE((r.x - r0.x).norm(), 1e-9);
}

TEST(QpSolver, DegenerateVertexWithDuplicateRows) {
  // x1, x2 >= 0 as bounds, as rows, twice, and x1 + x2 >= 0: five constraints active at 0.
  Problem p(2, 0, 4);
  p.H.setIdentity();
  p.g << 1, 2;
  p.C << 1, 0, 0, 1, 1, 0, 1, 1;
  p.l.setZero();
  p.x_min.setZero();
  Solver s(2, 0, 4);
  Result r(2, 0, 4);
  ASSERT_EQ(s.solve(p, r), SolveStatus::Solved);
  expect_kkt(p, r, 1e-14);
  EXPECT_LE(r.x.norm(), 1e-15);
}

TEST(QpSolver, WarmStartAlongPerturbedSequenceMatchesCold) {
  const Shape s{30, 8, 30, true, 30};
  Problem p = random_problem(s, 21);
  Solver warm(s.n, s.m_eq, s.m_in), cold(s.n, s.m_eq, s.m_in);
  cold.settings.warm_start = false;
  Result rw(s.n, s.m_eq, s.m_in), rc(s.n, s.m_eq, s.m_in);
  std::mt19937 gen(3);
  std::normal_distribution<double> N01;
  int warm_changes = 0, cold_changes = 0;
  for (int tick = 0; tick < 50; ++tick) {
    for (int i = 0; i < s.n; ++i) p.g[i] += 0.02 * N01(gen);
    warm.solve(p, rw);
    cold.solve(p, rc);
    expect_kkt(p, rw, 1e-9);
    EXPECT_NEAR(rw.objective, rc.objective, 1e-9 * (1 + std::abs(rc.objective)));
    if (tick > 0) warm_changes += rw.iterations, cold_changes += rc.iterations;
  }
  EXPECT_LT(warm_changes, cold_changes / 3);
}

TEST(QpSolver, IterationAndTimeLimits) {
  const Problem p = random_problem({40, 10, 60, true, 40}, 5);
  Solver s(40, 10, 60);
  Result r(40, 10, 60);
  s.settings.max_iterations = 1;
  EXPECT_EQ(s.solve(p, r), SolveStatus::MaxIterations);
  s.settings.max_iterations = 1000;
  s.settings.time_limit = 1e-12;
  s.reset();
  EXPECT_EQ(s.solve(p, r), SolveStatus::TimeLimit);
  s.settings.time_limit = kInf;
  EXPECT_EQ(s.solve(p, r), SolveStatus::Solved);
}

TEST(QpSolver, SmallerProblemsFitTheWorkspace) {
  Solver s(20, 5, 20);
  for (int n : {3, 10, 20}) {
    const Problem p = random_problem({n, std::min(n - 1, 5), n, true, n}, 40 + n);
    Result r;
    ASSERT_EQ(s.solve(p, r), SolveStatus::Solved);
    expect_kkt(p, r, 1e-9);
  }
  const Problem big = random_problem({21, 0, 0, false, 21}, 1);
  Result r;
  EXPECT_EQ(s.solve(big, r), SolveStatus::InvalidInput);
}

TEST(QpSolver, NotConvexIsReported) {
  Problem p(2, 0, 0);
  p.H << 1, 0, 0, -1;
  p.x_min.resize(0), p.x_max.resize(0);
  Solver s(2, 0, 0);
  Result r(2, 0, 0);
  EXPECT_EQ(s.solve(p, r), SolveStatus::NotConvex);
}

TEST(QpProblem, CheckNamesTheWrongBlock) {
  Problem p(3, 1, 2);
  EXPECT_NO_THROW(p.check());
  p.l[1] = 2, p.u[1] = 1;
  EXPECT_THROW(p.check(), sinew::ArgumentError);
  p = Problem(3, 1, 2);
  p.A.resize(1, 2);
  try {
    p.check();
    FAIL();
  } catch (const sinew::ArgumentError& e) {
    EXPECT_NE(std::string(e.what()).find("A is 1 x 2"), std::string::npos) << e.what();
  }
}
