// SPDX-License-Identifier: BSD-3-Clause
// The periodic loop: absolute deadlines, accounting, overrun policy and watchdog.
#include "sinew/rt/loop.hpp"

#include "sinew/error.hpp"

namespace sinew::rt {

const char* to_string(LoopStatus s) noexcept {
  switch (s) {
    case LoopStatus::Running: return "running";
    case LoopStatus::Finished: return "finished";
    case LoopStatus::StoppedByStep: return "stopped by the step";
    case LoopStatus::StoppedByRequest: return "stopped on request";
    case LoopStatus::StoppedOnOverrun: return "stopped on overrun";
    case LoopStatus::WatchdogTripped: return "watchdog tripped";
  }
  return "?";
}

const char* to_string(OverrunPolicy p) noexcept {
  switch (p) {
    case OverrunPolicy::Skip: return "skip";
    case OverrunPolicy::CatchUp: return "catch-up";
    case OverrunPolicy::Stop: return "stop";
  }
  return "?";
}

Loop::Loop(const LoopConfig& cfg, std::vector<Stage> stages)
    : cfg_(cfg), stats_(std::move(stages)), watchdog_(cfg.watchdog_misses) {
  if (cfg.period_ns < 250 * kMicro)
    throw ArgumentError("loop period " + std::to_string(cfg.period_ns) + " ns is below the 250 us minimum");
  if (cfg.cycles < 0) throw ArgumentError("loop cycle count must be >= 0");
  if (cfg.watchdog_misses < 0) throw ArgumentError("watchdog miss count must be >= 0");
}

LoopStatus Loop::run_impl(StepFn fn, void* ctx) noexcept {
  stop_.store(false, std::memory_order_relaxed);
  watchdog_.reset();
  const Nanos T = cfg_.period_ns;
  Cycle c;
  c.stats_ = &stats_;
  Nanos deadline = now_ns() + T;
  auto last_call = [&] {
    c.stopping = true;
    fn(ctx, c);
  };
  for (std::int64_t k = 0; cfg_.cycles == 0 || k < cfg_.cycles; ++k) {
    if (stop_.load(std::memory_order_relaxed)) return LoopStatus::StoppedByRequest;
    sleep_until(deadline);
    const Nanos wake = now_ns();
    c.index = k;
    c.deadline = deadline;
    c.wake = c.last_ = wake;
    stats_.latency.record(wake - deadline);
    const bool go_on = fn(ctx, c);
    const Nanos end = now_ns();
    stats_.compute.record(end - wake);
    ++stats_.cycles;
    Nanos next = deadline + T;
    const bool missed = end > next;
    if (missed) {
      ++stats_.overruns;
      if (cfg_.policy == OverrunPolicy::Stop) {
        last_call();
        return LoopStatus::StoppedOnOverrun;
      }
      if (cfg_.policy == OverrunPolicy::Skip) {
        const Nanos late = (end - next) / T + 1;  // whole periods that have already begun
        stats_.skipped += late;
        next += late * T;
      } else {
        ++stats_.caught_up;
      }
    }
    if (watchdog_.update(missed)) {
      ++stats_.watchdog_trips;
      last_call();
      return LoopStatus::WatchdogTripped;
    }
    if (!go_on) return LoopStatus::StoppedByStep;
    deadline = next;
  }
  return LoopStatus::Finished;
}

}  // namespace sinew::rt
