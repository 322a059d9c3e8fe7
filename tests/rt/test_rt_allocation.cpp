// SPDX-License-Identifier: BSD-3-Clause
// No allocation in a cycle: a loop with stages, histograms, watchdog, ring and triple buffer runs
// under a counting global operator new.
#include <gtest/gtest.h>

#include <vector>

#include "alloc_counter.hpp"
#include "sinew/rt/loop.hpp"
#include "sinew/rt/spsc_ring.hpp"
#include "sinew/rt/triple_buffer.hpp"

using namespace sinew::rt;

TEST(RtAllocation, CounterWorks) {
  sinew::test::Counter c;
  std::vector<double> v(16, 1.0);
  volatile double x = v[3];
  (void)x;
  EXPECT_EQ(c.count(), 1);
}

TEST(RtAllocation, LoopCycleDoesNotAllocate) {
  Loop loop({.period_ns = 250 * kMicro, .cycles = 20}, humanoid_budget_1khz());
  SpscRing<double, 64> ring;
  TripleBuffer<std::array<double, 8>> latest;
  sinew::test::Counter c;
  loop.run([&](Cycle& cy) noexcept {
    for (int i = 0; i < 6; ++i) cy.mark(i);
    ring.try_push(double(cy.index));
    double x = 0;
    ring.try_pop(x);
    latest.write_slot()[0] = x;
    latest.publish();
    latest.update();
    return true;
  });
  EXPECT_EQ(c.count(), 0);
}
