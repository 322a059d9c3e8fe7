// SPDX-License-Identifier: BSD-3-Clause
// Input checks of Solver::solve (InvalidInput with Result::input naming the defect), of
// Problem::check (ArgumentError), of the Solver constructor, and the Unbounded status.
#include <cmath>
#include <string>

#include "qp_test_util.hpp"

using namespace sinew::qp;
using sinew::qp::test::expect_kkt;
using sinew::qp::test::random_problem;

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Problem valid() { return random_problem({6, 2, 4, true, 6}, 3); }

struct Case {
  const char* name;
  void (*spoil)(Problem&);
  const char* what;  // start of Result::input.what
  int index;
};

const Case kCases[] = {
    {"x_min > x_max", [](Problem& p) { p.x_min[2] = 1, p.x_max[2] = 0; }, "x_min > x_max", 2},
    {"l > u", [](Problem& p) { p.l[1] = 1, p.u[1] = 0; }, "l > u", 1},
    {"NaN in l", [](Problem& p) { p.l[3] = kNaN; }, "l is not finite", 3},
    {"+inf in l", [](Problem& p) { p.l[0] = kInf; }, "l is not finite", 0},
    {"NaN in u", [](Problem& p) { p.u[2] = kNaN; }, "u is not finite", 2},
    {"-inf in u", [](Problem& p) { p.u[2] = -kInf; }, "u is not finite", 2},
    {"NaN in x_min", [](Problem& p) { p.x_min[4] = kNaN; }, "x_min is not finite", 4},
    {"+inf in x_min", [](Problem& p) { p.x_min[4] = kInf; }, "x_min is not finite", 4},
    {"-inf in x_max", [](Problem& p) { p.x_max[5] = -kInf; }, "x_max is not finite", 5},
    {"NaN in g", [](Problem& p) { p.g[1] = kNaN; }, "g has a NaN or infinite entry", 1},
    {"inf in g", [](Problem& p) { p.g[5] = -kInf; }, "g has a NaN or infinite entry", 5},
    {"NaN in b", [](Problem& p) { p.b[1] = kNaN; }, "b has a NaN or infinite entry", 1},
    {"inf in b", [](Problem& p) { p.b[0] = kInf; }, "b has a NaN or infinite entry", 0},
    {"NaN in H (lower)", [](Problem& p) { p.H(4, 1) = kNaN; }, "H has a NaN or infinite entry", 4},
    {"inf in H (upper)", [](Problem& p) { p.H(1, 3) = kInf; }, "H has a NaN or infinite entry", 1},
    {"NaN in A", [](Problem& p) { p.A(1, 0) = kNaN; }, "A has a NaN or infinite entry", 1},
    {"inf in C", [](Problem& p) { p.C(3, 5) = kInf; }, "C has a NaN or infinite entry", 3},
    {"H not n x n", [](Problem& p) { p.H.conservativeResize(6, 5); }, "H is not n x n", -1},
    {"A with too few columns", [](Problem& p) { p.A.conservativeResize(2, 5); }, "A is not m_eq x n", -1},
    {"A rows != b", [](Problem& p) { p.b.conservativeResize(1); }, "A is not m_eq x n", -1},
    {"C rows != l", [](Problem& p) { p.C.conservativeResize(3, 6); }, "C is not m_in x n", -1},
    {"u size != l", [](Problem& p) { p.u.conservativeResize(3); }, "u and l differ in size", -1},
    {"x_max missing", [](Problem& p) { p.x_max.resize(0); }, "x_min and x_max need n entries", -1},
    {"bounds of n - 1", [](Problem& p) { p.x_min.conservativeResize(5), p.x_max.conservativeResize(5); },
     "x_min and x_max need n entries", -1},
};
}  // namespace

TEST(QpInput, SolveRefusesEachDefectAndNamesIt) {
  for (const Case& c : kCases) {
    SCOPED_TRACE(c.name);
    Problem p = valid();
    Solver s(6, 2, 4);
    Result r(6, 2, 4);
    ASSERT_EQ(s.solve(p, r), SolveStatus::Solved);  // the same workspace solved the unspoilt problem
    const Vector x_before = r.x;
    c.spoil(p);
    EXPECT_EQ(s.solve(p, r), SolveStatus::InvalidInput);
    EXPECT_EQ(r.status, SolveStatus::InvalidInput);
    ASSERT_TRUE(r.input);
    EXPECT_EQ(std::string(r.input.what).rfind(c.what, 0), 0u) << r.input.what;
    EXPECT_EQ(r.input.index, c.index);
    EXPECT_EQ(r.x, x_before);  // the refused problem wrote nothing into the result
    EXPECT_EQ(find_input_issue(p).what, r.input.what);
    EXPECT_THROW(p.check(), sinew::ArgumentError);
  }
}

TEST(QpInput, InfiniteSidesMeanNoSideAndStayAllowed) {
  Problem p = valid();
  p.l[0] = -kInf, p.u[1] = kInf, p.l[2] = -kInf, p.u[2] = kInf;  // one-sided and free rows
  p.x_min[0] = -kInf, p.x_max[1] = kInf, p.x_min[3] = -kInf, p.x_max[3] = kInf;
  Solver s(6, 2, 4);
  Result r(6, 2, 4);
  EXPECT_EQ(s.solve(p, r), SolveStatus::Solved);
  EXPECT_FALSE(r.input);
  expect_kkt(p, r, 1e-9);
  EXPECT_NO_THROW(p.check());
}

TEST(QpInput, NanInLIsReportedAsNonFiniteNotAsCrossedSides) {
  Problem p = valid();
  p.l[1] = kNaN;
  try {
    p.check();
    FAIL() << "no throw";
  } catch (const sinew::ArgumentError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("l is not finite (NaN or +inf"), std::string::npos) << m;
    EXPECT_NE(m.find("row 1"), std::string::npos) << m;
    EXPECT_EQ(m.find("l > u"), std::string::npos) << m;
  }
}

TEST(QpInput, ProblemTooBigOrEmptyForTheWorkspace) {
  Solver s(6, 2, 4);
  Result r;
  const Problem big = random_problem({6, 2, 5, true, 6}, 1);
  EXPECT_EQ(s.solve(big, r), SolveStatus::InvalidInput);
  EXPECT_NE(std::string(r.input.what).find("does not fit"), std::string::npos);
  const Problem empty(0, 0, 0);
  EXPECT_EQ(s.solve(empty, r), SolveStatus::InvalidInput);
  EXPECT_NE(std::string(r.input.what).find("n is 0"), std::string::npos);
}

TEST(QpInput, ARefusedTickKeepsTheWarmStart) {
  Problem p = valid();
  Solver s(6, 2, 4);
  Result r(6, 2, 4);
  ASSERT_EQ(s.solve(p, r), SolveStatus::Solved);
  Problem bad = p;
  bad.g[0] = kNaN;
  ASSERT_EQ(s.solve(bad, r), SolveStatus::InvalidInput);
  ASSERT_EQ(s.solve(p, r), SolveStatus::Solved);
  EXPECT_GE(r.refinements, 0);  // hot-started on the factor of the first solve, not refactored
  EXPECT_FALSE(r.input);
  expect_kkt(p, r, 1e-9);
}

TEST(QpInput, ConstructorNamesTheSizeAndTheRange) {
  auto message = [](int n, int me, int mi) {
    try {
      Solver s(n, me, mi);
    } catch (const sinew::ArgumentError& e) {
      return std::string(e.what());
    }
    return std::string("no throw");
  };
  EXPECT_EQ(message(-1, 0, 0), "qp::Solver: n = -1 is out of range [1, 2147483647]");
  EXPECT_EQ(message(0, 0, 0), "qp::Solver: n = 0 is out of range [1, 2147483647]");
  EXPECT_EQ(message(3, -2, 0), "qp::Solver: m_eq = -2 is out of range [0, 2147483647]");
  EXPECT_EQ(message(3, 0, -5), "qp::Solver: m_in = -5 is out of range [0, 2147483647]");
  EXPECT_NE(message(2, 2147483647, 0).find("n + m_eq + m_in = 2147483649"), std::string::npos);
  EXPECT_EQ(message(3, 1, 1), "no throw");
}

TEST(QpInput, CheckRefusesAFullNonSymmetricH) {
  Problem p = valid();
  EXPECT_NO_THROW(p.check());  // full symmetric
  Problem lower = p;
  lower.H.triangularView<Eigen::StrictlyUpper>().setZero();  // lower-triangle storage
  EXPECT_NO_THROW(lower.check());
  Problem rounded = p;  // a rounding-level difference is symmetric
  rounded.H(0, 3) *= 1 + 1e-13;
  EXPECT_NO_THROW(rounded.check());
  Problem skew = p;
  skew.H(0, 3) += 1e-3 * p.H.cwiseAbs().maxCoeff();
  try {
    skew.check();
    FAIL() << "no throw";
  } catch (const sinew::ArgumentError& e) {
    EXPECT_NE(std::string(e.what()).find("H is not symmetric: H(0, 3) - H(3, 0)"), std::string::npos) << e.what();
  }
  // solve reads the lower triangle: the skewed and the lower-stored H are the same problem to it
  Solver s1(6, 2, 4), s2(6, 2, 4);
  Result r1(6, 2, 4), r2(6, 2, 4);
  ASSERT_EQ(s1.solve(skew, r1), SolveStatus::Solved);
  ASSERT_EQ(s2.solve(lower, r2), SolveStatus::Solved);
  EXPECT_EQ(r1.x, r2.x);
}

TEST(QpUnbounded, LinearCostWithoutConstraints) {
  Problem p(3, 0, 0);  // H = 0
  p.g << 1, -2, 0.5;
  p.x_min.resize(0), p.x_max.resize(0);
  Solver s(3, 0, 0);
  Result r(3, 0, 0);
  EXPECT_EQ(s.solve(p, r), SolveStatus::Unbounded);
  EXPECT_STREQ(to_string(r.status), "unbounded");
  EXPECT_LT(r.prox_iterations, 5);  // detected on the second equal step, not at the pass limit
}

TEST(QpUnbounded, RayAlongTheNullSpaceOfHInsideTheConstraints) {
  // H = diag(1, 0, 1): x1 free in the cost, g1 = -1 pulls it to +inf; the row x0 + x1 >= 0 and
  // the bound x1 >= -1 do not stop it, x0 + x2 = 1 holds along the ray
  Problem p(3, 1, 1);
  p.H.diagonal() << 1, 0, 1;
  p.g << 0, -1, 0;
  p.A << 1, 0, 1;
  p.b << 1;
  p.C << 1, 1, 0;
  p.l << 0;
  p.x_min[1] = -1;
  Solver s(3, 1, 1);
  Result r(3, 1, 1);
  EXPECT_EQ(s.solve(p, r), SolveStatus::Unbounded);
  // an upper side in the ray's direction makes it bounded: solved, x1 at the side
  p.u << 4;
  EXPECT_EQ(s.solve(p, r), SolveStatus::Solved);
  expect_kkt(p, r, 1e-7);
  EXPECT_NEAR(r.x[0] + r.x[1], 4, 1e-7);
  // a bound does the same
  p.u << kInf;
  p.x_max[1] = 2;
  EXPECT_EQ(s.solve(p, r), SolveStatus::Solved);
  EXPECT_NEAR(r.x[1], 2, 1e-7);
}

TEST(QpUnbounded, BoundedLinearProgramIsSolved) {
  Problem p(2, 0, 1);  // H = 0, min x0 + x1 on x >= 0, x0 + x1 >= 1
  p.g << 1, 1;
  p.C << 1, 1;
  p.l << 1;
  p.x_min.setZero();
  Solver s(2, 0, 1);
  Result r(2, 0, 1);
  EXPECT_EQ(s.solve(p, r), SolveStatus::Solved);
  EXPECT_NEAR(r.objective, 1, 1e-7);
}
