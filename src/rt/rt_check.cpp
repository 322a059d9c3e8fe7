// rt-check: sinew's loop next to cyclictest in one run. With load, each stage of the humanoid
// budget spins for a share of its budget and one normal-priority thread per CPU keeps the
// machine busy (both loops see the same background).
#include "sinew/rt/rt_check.hpp"

#include <unistd.h>

#include <atomic>
#include <thread>

#include "sinew/error.hpp"
#include "sinew/rt/cyclictest.hpp"

namespace sinew::rt {

namespace {
void spin_for(Nanos t) noexcept {
  const Nanos end = now_ns() + t;
  while (now_ns() < end) {
  }
}

void hog(const std::atomic<bool>& stop) {
  std::vector<double> a(1 << 18, 1.0);  // 2 MiB: cache pressure as well as CPU
  double s = 0;
  while (!stop.load(std::memory_order_relaxed))
    for (double& x : a) s += (x = x * 1.0000001 + 1e-9);
  volatile double sink = s;
  (void)sink;
}
}  // namespace

RtCheckResult run_rt_check(const RtCheckOptions& opt) {
  if (opt.duration_ns < opt.period_ns) throw ArgumentError("rt-check duration is shorter than one period");
  LoopConfig cfg;
  cfg.period_ns = opt.period_ns;
  cfg.cycles = opt.duration_ns / opt.period_ns;
  cfg.watchdog_misses = 0;  // a measurement: never stop
  const std::vector<Stage> stages = opt.load ? humanoid_budget_1khz() : std::vector<Stage>{};
  Loop loop(cfg, stages);
  RtCheckResult res;

  std::atomic<bool> stop_hogs{false};
  std::vector<std::thread> hogs;
  if (opt.load)
    for (unsigned i = 0; i < std::max(1u, std::thread::hardware_concurrency()); ++i) hogs.emplace_back(hog, std::cref(stop_hogs));

  CyclictestOptions co;
  co.period_ns = opt.period_ns;
  co.loops = cfg.cycles;
  co.priority = opt.priority;
  co.cpu = opt.cpu;
  const std::string histfile = "/tmp/sinew-cyclictest-" + std::to_string(getpid()) + ".hist";
  std::string err;
  const int pid = opt.cyclictest ? start_cyclictest(co, histfile, res.cyclictest_command, err) : -1;

  std::thread rt([&] {
    RtSetup setup({.priority = opt.priority, .cpu = opt.cpu, .lock_memory = true, .dma_latency = true});
    res.warnings = setup.warnings();
    res.applied = setup.applied();
    const double f = opt.load_fraction;
    res.status = loop.run([&](Cycle& c) noexcept {
      for (std::size_t i = 0; i < stages.size(); ++i) {
        spin_for(static_cast<Nanos>(f * static_cast<double>(stages[i].budget_ns * opt.period_ns / kMilli)));
        c.mark(static_cast<int>(i));
      }
      return true;
    });
  });
  rt.join();
  stop_hogs = true;
  for (auto& h : hogs) h.join();

  res.sinew.ran = true;
  res.sinew.latency_us = loop.stats().latency.percentiles();
  res.sinew.overruns = loop.stats().overruns;
  res.budget_table = loop.stats().budget_table(opt.period_ns);
  if (!opt.cyclictest) {
    res.cyclictest.note = "not run (--no-cyclictest)";
  } else if (pid < 0) {
    res.cyclictest.note = err;
  } else {
    CyclictestResult ct = wait_cyclictest(pid, histfile, co);
    res.cyclictest.ran = ct.ran;
    res.cyclictest.note = ct.error;
    if (ct.ran) {
      res.cyclictest.latency_us = ct.latency.percentiles();
      // cyclictest has no compute step: a wake-up a whole period late is its missed cycle
      const auto& b = ct.latency.bins();
      const std::size_t from = static_cast<std::size_t>(opt.period_ns / kMicro);
      for (std::size_t i = from; i < b.size(); ++i) res.cyclictest.overruns += b[i];
      res.cyclictest.overruns += ct.latency.overflow();
    }
  }
  return res;
}

}  // namespace sinew::rt
