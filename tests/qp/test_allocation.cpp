// SPDX-License-Identifier: BSD-3-Clause
// No allocation during a solve: after the Solver (and Result, Problem, Hierarchy) exist, warm and
// cold solves of a WBC sequence, a semidefinite QP, an infeasible QP, a hierarchy solve, refused
// input (each defect, also into a Result of the wrong size) and an unbounded QP run with
// the shared counting allocator of tests/common, which sees malloc (Eigen) and operator new alike
//.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <vector>

#include "alloc_counter.hpp"
#include "qp_test_util.hpp"
#include "sinew/qp/hierarchy.hpp"
#include "tools/wbcqp.hpp"

using namespace sinew::qp;

namespace {
using Counter = sinew::test::Counter;  // counts malloc (Eigen) and operator new
}  // namespace

TEST(QpAllocation, SolvesDoNotAllocate) {
  const bench::Sequence seq = bench::load_sequence(std::string(SINEW_QP_DATA_DIR) + "/A_double.wbcqp");
  std::vector<Problem> ticks(40);
  for (int k = 0; k < 40; ++k) seq.tick(k, ticks[static_cast<std::size_t>(k)]);
  Solver s(seq.n, seq.m_eq, seq.m_in);
  Result r(seq.n, seq.m_eq, seq.m_in);
  const Problem psd = sinew::qp::test::random_problem({20, 5, 15, true, 10}, 9);
  Problem infeasible = sinew::qp::test::random_problem({12, 3, 8, true, 12}, 9);
  infeasible.C.row(1) = infeasible.C.row(0);
  infeasible.l[0] = -kInf, infeasible.u[0] = 0, infeasible.l[1] = 1, infeasible.u[1] = kInf;
  Solver s2(20, 5, 15);
  Result r2(20, 5, 15), r3(12, 3, 8);  // a Result is sized for its problem
  Hierarchy h(8, 0, 1, {{3, 2}, {4, 0}, {8, 0}});
  h.hard.C.row(0).setOnes();
  h.hard.u[0] = 1;
  for (Level& L : h.levels) L.A.setRandom(), L.b.setRandom(), L.C.setRandom(), L.u.setZero();
  {
    Counter live;  // the counter sees this binary's allocations: building a workspace allocates
    Solver tmp(4, 1, 1);
    EXPECT_GT(live.count(), 0);
  }
  Counter c;
  int solved = 0;
  for (const Problem& p : ticks) solved += s.solve(p, r) == SolveStatus::Solved;  // warm
  s.settings.warm_start = false;
  for (const Problem& p : ticks) solved += s.solve(p, r) == SolveStatus::Solved;  // cold
  solved += s2.solve(psd, r2) == SolveStatus::Solved;
  solved += s2.solve(infeasible, r3) == SolveStatus::Infeasible;  // a smaller problem in the same workspace
  solved += h.solve() == SolveStatus::Solved;
  solved += h.solve() == SolveStatus::Solved;
  const long allocations = c.count();
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(solved, 84);
}

TEST(QpAllocation, RefusedInputAndUnboundedDoNotAllocate) {
  const Problem good = sinew::qp::test::random_problem({10, 3, 8, true, 10}, 4);
  std::vector<Problem> bad(8, good);
  bad[0].x_min[2] = 1, bad[0].x_max[2] = 0;
  bad[1].l[1] = 1, bad[1].u[1] = 0;
  bad[2].l[3] = std::numeric_limits<double>::quiet_NaN();
  bad[3].g[4] = kInf;
  bad[4].b[0] = std::numeric_limits<double>::quiet_NaN();
  bad[5].H(7, 2) = std::numeric_limits<double>::quiet_NaN();
  bad[6].C(5, 5) = -kInf;
  bad[7].A.resize(3, 9);  // wrong size
  const Problem too_big = sinew::qp::test::random_problem({12, 3, 8, true, 12}, 4);
  Problem unbounded(3, 0, 0);
  unbounded.g << 1, -1, 2;
  Solver s(11, 3, 8), su(3, 0, 0);
  Result r(10, 3, 8), ru(3, 0, 0), r_small(2, 0, 0);  // r_small: sizes that a valid solve would redo
  Counter c;
  int refused = 0, solved = 0;
  for (int pass = 0; pass < 2; ++pass) {
    solved += s.solve(good, r) == SolveStatus::Solved;
    for (const Problem& p : bad) refused += s.solve(p, r) == SolveStatus::InvalidInput;
    for (const Problem& p : bad) refused += s.solve(p, r_small) == SolveStatus::InvalidInput;
    refused += s.solve(too_big, r) == SolveStatus::InvalidInput;
    solved += s.solve(good, r) == SolveStatus::Solved;
    solved += su.solve(unbounded, ru) == SolveStatus::Unbounded;
  }
  EXPECT_EQ(c.count(), 0);
  EXPECT_EQ(refused, 2 * 17);
  EXPECT_EQ(solved, 2 * 3);
}
