// SPDX-License-Identifier: BSD-3-Clause
// rt layer: histogram percentiles by hand, loop schedule, overrun policies, watchdog, buffers,
// cyclictest histogram parsing. No test asserts a latency.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "sinew/error.hpp"
#include "tools/cyclictest.hpp"
#include "sinew/rt/loop.hpp"
#include "sinew/rt/setup.hpp"
#include "sinew/rt/spsc_ring.hpp"
#include "sinew/rt/triple_buffer.hpp"

using namespace sinew::rt;

TEST(Histogram, PercentilesByHand) {
  Histogram h(100, kMicro);
  for (int i = 1; i <= 1000; ++i) h.record(Nanos(i % 100) * kMicro + 500);  // 10 samples in each bin 0..99
  EXPECT_EQ(h.count(), 1000);
  EXPECT_EQ(h.quantile(0.5), 50 * kMicro);  // 500 samples in bins 0..49, upper edge 50 us
  EXPECT_EQ(h.quantile(0.99), 99 * kMicro);
  const Percentiles p = h.percentiles();
  EXPECT_DOUBLE_EQ(p.max, 99.5);
  EXPECT_DOUBLE_EQ(p.p999, 99.5);  // last bin's edge is clipped to the exact maximum
  h.record(5 * kMilli);
  EXPECT_EQ(h.overflow(), 1);
  EXPECT_EQ(h.max(), 5 * kMilli);
  EXPECT_EQ(h.quantile(1.0), 5 * kMilli);
  h.reset();
  EXPECT_EQ(h.count(), 0);
  EXPECT_EQ(h.quantile(0.5), 0);
}

TEST(Loop, RunsTheCyclesOnAnAbsoluteSchedule) {
  Loop loop({.period_ns = 250 * kMicro, .cycles = 40}, {{"a", 10 * kMicro}, {"b", 10 * kMicro}});
  std::int64_t seen = 0;
  Nanos first = 0, last = 0;
  const LoopStatus s = loop.run([&](Cycle& c) noexcept {
    if (c.index == 0) first = c.deadline;
    last = c.deadline;
    EXPECT_GE(c.wake, c.deadline);
    c.mark(0);
    c.mark(1);
    ++seen;
    return true;
  });
  EXPECT_EQ(s, LoopStatus::Finished);
  EXPECT_EQ(seen, 40);
  EXPECT_EQ(loop.stats().cycles, 40);
  EXPECT_EQ(loop.stats().latency.count(), 40);
  EXPECT_EQ(loop.stats().stage[1].count(), 40);
  if (loop.stats().overruns == 0) {
    EXPECT_EQ(last - first, 39 * 250 * kMicro);  // deadlines never drift
  }
  EXPECT_NE(loop.stats().budget_table(250 * kMicro).find("wake-up latency"), std::string::npos);
}

TEST(Loop, RejectsBadConfig) {
  EXPECT_THROW(Loop({.period_ns = 100 * kMicro}), sinew::ArgumentError);
  EXPECT_THROW(Loop({.period_ns = kMilli, .cycles = -1}), sinew::ArgumentError);
}

TEST(Loop, StepCanStop) {
  Loop loop({.period_ns = 250 * kMicro, .cycles = 100});
  EXPECT_EQ(loop.run([](Cycle& c) noexcept { return c.index < 4; }), LoopStatus::StoppedByStep);
  EXPECT_EQ(loop.stats().cycles, 5);
}

namespace {
// A step that overruns (3.5 periods of compute) on the cycles `slow` says.
template <class Slow>
auto overrunning(Slow slow, Nanos period) {
  return [=](Cycle& c) noexcept {
    if (slow(c.index)) {
      const Nanos end = c.wake + period * 7 / 2;
      while (now_ns() < end) {
      }
    }
    return true;
  };
}
}  // namespace

TEST(Loop, SkipDropsMissedPeriods) {
  const Nanos T = 250 * kMicro;
  Loop loop({.period_ns = T, .cycles = 10, .policy = OverrunPolicy::Skip, .watchdog_misses = 0});
  EXPECT_EQ(loop.run(overrunning([](std::int64_t k) { return k == 2; }, T)), LoopStatus::Finished);
  EXPECT_GE(loop.stats().overruns, 1);
  EXPECT_GE(loop.stats().skipped, 3);  // 3.5 periods of compute: at least 3 periods dropped
  EXPECT_EQ(loop.stats().caught_up, 0);
}

TEST(Loop, CatchUpRunsLateCyclesBackToBack) {
  const Nanos T = 250 * kMicro;
  Loop loop({.period_ns = T, .cycles = 10, .policy = OverrunPolicy::CatchUp, .watchdog_misses = 0});
  loop.run(overrunning([](std::int64_t k) { return k == 2; }, T));
  EXPECT_GE(loop.stats().caught_up, 1);
  EXPECT_EQ(loop.stats().skipped, 0);
  EXPECT_EQ(loop.stats().cycles, 10);
}

TEST(Loop, StopPolicyMakesALastSafeCall) {
  const Nanos T = 250 * kMicro;
  Loop loop({.period_ns = T, .cycles = 10, .policy = OverrunPolicy::Stop});
  bool safe = false;
  auto slow = overrunning([](std::int64_t k) { return k == 1; }, T);
  EXPECT_EQ(loop.run([&](Cycle& c) noexcept {
              if (c.stopping) return !(safe = true);
              return slow(c);
            }),
            LoopStatus::StoppedOnOverrun);
  EXPECT_TRUE(safe);
  // stops at the injected overrun of cycle 1, or earlier if the machine made cycle 0 late too:
  // the outcome must not depend on the load (no test asserts a timing)
  EXPECT_GE(loop.stats().cycles, 1);
  EXPECT_LE(loop.stats().cycles, 2);
}

TEST(Loop, WatchdogTripsAfterConsecutiveMisses) {
  const Nanos T = 250 * kMicro;
  Loop loop({.period_ns = T, .cycles = 50, .policy = OverrunPolicy::Skip, .watchdog_misses = 3});
  bool safe = false;
  auto slow = overrunning([](std::int64_t k) { return k >= 2; }, T);
  EXPECT_EQ(loop.run([&](Cycle& c) noexcept { return c.stopping ? !(safe = true) : slow(c); }),
            LoopStatus::WatchdogTripped);
  EXPECT_TRUE(safe);
  EXPECT_EQ(loop.stats().watchdog_trips, 1);
  // cycles 2, 3, 4 missed (or a late cycle 1 under load trips it one cycle earlier)
  EXPECT_GE(loop.stats().cycles, 4);
  EXPECT_LE(loop.stats().cycles, 5);
}

TEST(Watchdog, CountsOnlyConsecutiveMisses) {
  Watchdog w(3);
  EXPECT_FALSE(w.update(true));
  EXPECT_FALSE(w.update(true));
  EXPECT_FALSE(w.update(false));
  EXPECT_FALSE(w.update(true));
  EXPECT_FALSE(w.update(true));
  EXPECT_TRUE(w.update(true));
  EXPECT_TRUE(w.update(false));  // latched
  w.reset();
  EXPECT_FALSE(w.tripped());
  EXPECT_EQ(Watchdog().limit(), 20);
}

TEST(SpscRing, FifoFullEmpty) {
  SpscRing<int, 4> r;
  int x = 0;
  EXPECT_FALSE(r.try_pop(x));
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(r.try_push(i));
  EXPECT_FALSE(r.try_push(99));
  EXPECT_EQ(r.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    EXPECT_TRUE(r.try_pop(x));
    EXPECT_EQ(x, i);
  }
  EXPECT_FALSE(r.try_pop(x));
}

TEST(TripleBuffer, ReaderSeesLatest) {
  TripleBuffer<int> b;
  EXPECT_FALSE(b.update());
  b.write(1);
  b.write(2);
  EXPECT_TRUE(b.update());
  EXPECT_EQ(b.read(), 2);
  EXPECT_FALSE(b.update());
  EXPECT_EQ(b.read(), 2);
  b.write(3);
  EXPECT_TRUE(b.update());
  EXPECT_EQ(b.read(), 3);
}

TEST(Cyclictest, ParsesHistfile) {
  const std::string text =
      "# Histogram\n000000 000000\n000001 000003\n000002 000006\n000003 000001\n"
      "# Total: 000000010\n# Min Latencies: 00001\n# Avg Latencies: 00001\n# Max Latencies: 00007\n"
      "# Histogram Overflows: 00000\n";
  Histogram h(100, kMicro);
  ASSERT_TRUE(parse_cyclictest_histogram(text, h));
  EXPECT_EQ(h.count(), 10);
  EXPECT_EQ(h.quantile(0.5), 3 * kMicro);
  EXPECT_EQ(h.max(), 7 * kMicro);
  EXPECT_FALSE(parse_cyclictest_histogram("# nothing\n", h));
}

TEST(RtSetup, RefusalsAreSentencesNotErrors) {
  RtSetup s({.cpu = 4095});  // no such CPU: refused, reported, and the program goes on
  ASSERT_EQ(s.warnings().size(), 1u);
  EXPECT_NE(s.warnings()[0].find("CPU 4095"), std::string::npos) << s.warnings()[0];
  EXPECT_TRUE(s.applied().empty());
}

TEST(Duration, ParsesUnits) {
  EXPECT_EQ(parse_duration("1ms"), kMilli);
  EXPECT_EQ(parse_duration("250us"), 250 * kMicro);
  EXPECT_EQ(parse_duration("30s"), 30 * kSecond);
  EXPECT_EQ(parse_duration("1.5"), 1500 * kMilli);
  EXPECT_EQ(parse_duration("2min"), 120 * kSecond);
  EXPECT_THROW(parse_duration("fast"), sinew::ArgumentError);
  EXPECT_THROW(parse_duration("3 parsecs"), sinew::ArgumentError);
  EXPECT_EQ(format_duration(250 * kMicro), "250 us");
}

TEST(RtSetup, WithoutPrivilegesEachRefusalIsReportedAndTheLoopStillRuns) {
  if (geteuid() != 0) GTEST_SKIP() << "already unprivileged: covered by the run itself";
  int fd[2];
  ASSERT_EQ(pipe(fd), 0);
  const pid_t pid = fork();
  if (pid == 0) {  // child: drop to 'nobody' with no RT allowance, then ask for everything
    close(fd[0]);
    const rlimit none{0, 0};
    setrlimit(RLIMIT_RTPRIO, &none);
    setrlimit(RLIMIT_MEMLOCK, &none);
    if (setgid(65534) != 0 || setuid(65534) != 0) _exit(2);
    RtSetup s({.priority = 90, .lock_memory = true, .dma_latency = true});
    Loop loop({.period_ns = 250 * kMicro, .cycles = 5});
    const bool ran = loop.run([](Cycle&) noexcept { return true; }) == LoopStatus::Finished;
    std::string msg = std::to_string(s.warnings().size()) + (ran ? " ran\n" : " failed\n");
    for (const auto& w : s.warnings()) msg += w + "\n";
    if (write(fd[1], msg.data(), msg.size()) < 0) _exit(3);
    _exit(0);
  }
  close(fd[1]);
  std::string out;
  char buf[512];
  for (ssize_t n; (n = read(fd[0], buf, sizeof buf)) > 0;) out.append(buf, static_cast<std::size_t>(n));
  close(fd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << out;
  EXPECT_EQ(out.rfind("3 ran\n", 0), 0u) << out;  // SCHED_FIFO, mlockall, cpu_dma_latency: one sentence each
  EXPECT_NE(out.find("SCHED_FIFO priority 90 refused"), std::string::npos) << out;
  EXPECT_NE(out.find("mlockall refused"), std::string::npos) << out;
  EXPECT_NE(out.find("cpu_dma_latency"), std::string::npos) << out;
}
