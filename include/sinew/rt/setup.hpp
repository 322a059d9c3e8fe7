// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Real-time setup of the calling thread: SCHED_FIFO priority, CPU affinity, mlockall with a
// prefaulted stack, and /dev/cpu_dma_latency held at 0 (Linux PM QoS). Each setting the OS
// refuses is reported once, as a sentence, and the program continues without it.
#include <cstddef>
#include <string>
#include <vector>

namespace sinew::rt {

struct RtOptions {
  int priority = 0;          ///< SCHED_FIFO priority 1..99; 0 keeps the normal scheduler
  int cpu = -1;              ///< pin to this CPU; -1 leaves the affinity alone
  bool lock_memory = false;  ///< mlockall(MCL_CURRENT | MCL_FUTURE) and prefault the stack
  bool dma_latency = false;  ///< hold /dev/cpu_dma_latency at 0 while the RtSetup lives
  std::size_t prefault_stack_bytes = 256 * 1024;
};

/// Applies RtOptions to the calling thread; undoes the latency request on destruction.
class RtSetup {
 public:
  explicit RtSetup(const RtOptions& opt);
  ~RtSetup();
  RtSetup(const RtSetup&) = delete;
  RtSetup& operator=(const RtSetup&) = delete;

  /// What was refused, one sentence each (empty when everything was granted).
  const std::vector<std::string>& warnings() const { return warnings_; }
  /// What was granted, one short phrase each ("SCHED_FIFO 90", "CPU 1", ...).
  const std::vector<std::string>& applied() const { return applied_; }

 private:
  std::vector<std::string> warnings_, applied_;
  int dma_fd_ = -1;
};

}  // namespace sinew::rt
