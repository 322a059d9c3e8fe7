// No allocation during a solve: after the Solver (and Result, Problem, Hierarchy) exist, warm and
// cold solves of a WBC sequence, a semidefinite QP, an infeasible QP and a hierarchy solve run with
// counting allocators (DESIGN.md "Model and Data"). Eigen allocates with malloc, not operator new,
// so besides the shared operator-new counter this binary interposes malloc, calloc, realloc and
// the aligned variants (glibc's __libc_* functions do the work).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <vector>

#include "alloc_counter.hpp"
#include "qp_test_util.hpp"
#include "sinew/qp/hierarchy.hpp"
#include "wbcqp.hpp"

namespace {
std::atomic<long> g_mallocs{0};
std::atomic<bool> g_count_mallocs{false};
void count_malloc() {
  if (g_count_mallocs) ++g_mallocs;
}
}  // namespace

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void* malloc(std::size_t n) {
  count_malloc();
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t s) {
  count_malloc();
  return __libc_calloc(n, s);
}
void* realloc(void* p, std::size_t n) {
  count_malloc();
  return __libc_realloc(p, n);
}
void* memalign(std::size_t a, std::size_t n) {
  count_malloc();
  return __libc_memalign(a, n);
}
void* aligned_alloc(std::size_t a, std::size_t n) {
  count_malloc();
  return __libc_memalign(a, n);
}
int posix_memalign(void** p, std::size_t a, std::size_t n) {
  count_malloc();
  *p = __libc_memalign(a, n);
  return *p ? 0 : 12;  // ENOMEM
}
}

using namespace sinew::qp;

namespace {
// operator new (the shared counter) and malloc (Eigen) together
struct Counter {
  sinew::test::Counter news;
  Counter() {
    g_mallocs = 0;
    g_count_mallocs = true;
  }
  ~Counter() { g_count_mallocs = false; }
  long count() const { return news.count() + g_mallocs.load(); }
};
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
  for (const Problem& p : ticks) solved += s.solve(p, r) == Status::Solved;  // warm
  s.settings.warm_start = false;
  for (const Problem& p : ticks) solved += s.solve(p, r) == Status::Solved;  // cold
  solved += s2.solve(psd, r2) == Status::Solved;
  solved += s2.solve(infeasible, r3) == Status::Infeasible;  // a smaller problem in the same workspace
  solved += h.solve() == Status::Solved;
  solved += h.solve() == Status::Solved;
  const long allocations = c.count();
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(solved, 84);
}
