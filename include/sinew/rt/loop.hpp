// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Deterministic periodic loop: absolute deadlines d_k = t0 + k T slept to with clock_nanosleep
// (CLOCK_MONOTONIC, TIMER_ABSTIME), so compute time never shifts the schedule. Each cycle
// records wake-up latency, stage times and overruns in CycleStats without allocating.
#include <atomic>
#include <utility>

#include "sinew/rt/stats.hpp"
#include "sinew/rt/watchdog.hpp"

namespace sinew::rt {

/// What a cycle that ends after the next deadline does to the schedule.
enum class OverrunPolicy {
  Skip,     ///< drop the missed periods, keep the phase: next deadline is the first in the future
  CatchUp,  ///< run the missed cycles back to back until the schedule is met again
  Stop,     ///< stop the loop at the first overrun (the step is told through Cycle::stopping)
};

enum class LoopStatus { Running, Finished, StoppedByStep, StoppedByRequest, StoppedOnOverrun, WatchdogTripped };
const char* to_string(LoopStatus s) noexcept;
const char* to_string(OverrunPolicy p) noexcept;

struct LoopConfig {
  Nanos period_ns = kMilli;  ///< 250 us or more
  std::int64_t cycles = 0;   ///< stop after this many cycles; 0 runs until stop() or the step says so
  OverrunPolicy policy = OverrunPolicy::Skip;
  int watchdog_misses = 20;  ///< consecutive overruns that trip the watchdog; 0 disables it
};

/// Handed to the step each cycle: timestamps and stage marks.
class Cycle {
 public:
  std::int64_t index = 0;
  Nanos deadline = 0;  ///< when this cycle should have started
  Nanos wake = 0;      ///< when it did
  bool stopping = false;  ///< last call: the loop is stopping (overrun policy or watchdog), go safe

  /// Ends stage `i` (the stages of CycleStats, in order): its time is from the previous mark.
  void mark(int i) noexcept {
    const Nanos t = now_ns();
    if (stats_ && i >= 0 && i < static_cast<int>(stats_->stage.size())) stats_->stage[i].record(t - last_);
    last_ = t;
  }

 private:
  friend class Loop;
  CycleStats* stats_ = nullptr;
  Nanos last_ = 0;
};

class Loop {
 public:
  /// Throws sinew::ArgumentError for a period below 250 us or a negative cycle count.
  explicit Loop(const LoopConfig& cfg, std::vector<Stage> stages = {});

  /// Runs `step(Cycle&) -> bool` (false stops) in the calling thread until done. noexcept: the step
  /// must not throw.
  template <class Step>
  LoopStatus run(Step&& step) noexcept {
    return run_impl(
        [](void* s, Cycle& c) noexcept -> bool { return (*static_cast<std::remove_reference_t<Step>*>(s))(c); },
        &step);
  }
  /// May be called from any thread.
  void stop() noexcept { stop_.store(true, std::memory_order_relaxed); }

  const CycleStats& stats() const noexcept { return stats_; }
  CycleStats& stats() noexcept { return stats_; }
  const LoopConfig& config() const noexcept { return cfg_; }
  const Watchdog& watchdog() const noexcept { return watchdog_; }

 private:
  using StepFn = bool (*)(void*, Cycle&) noexcept;
  LoopStatus run_impl(StepFn fn, void* ctx) noexcept;

  LoopConfig cfg_;
  CycleStats stats_;
  Watchdog watchdog_;
  std::atomic<bool> stop_{false};
};

}  // namespace sinew::rt
