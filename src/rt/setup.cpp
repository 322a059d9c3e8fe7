// SPDX-License-Identifier: BSD-3-Clause
// Thread real-time setup (sched_setscheduler(7), sched_setaffinity(2), mlockall(2), Linux PM QoS
// /dev/cpu_dma_latency). Refusals are collected as sentences, never fatal.
#include "sinew/rt/setup.hpp"

#include <alloca.h>
#include <fcntl.h>
#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>

namespace sinew::rt {

namespace {
std::string why(int err) {
  if (err == EPERM) return " (not permitted: run as root or grant CAP_SYS_NICE / CAP_IPC_LOCK, or raise RLIMIT_RTPRIO)";
  return std::string(" (") + std::strerror(err) + ")";
}

__attribute__((noinline)) void prefault_stack(std::size_t n) {
  auto* p = static_cast<volatile char*>(alloca(n));
  for (std::size_t i = 0; i < n; i += 4096) p[i] = 0;
}
}  // namespace

RtSetup::RtSetup(const RtOptions& opt) {
  if (opt.lock_memory) {
#if defined(__SANITIZE_ADDRESS__)
    // AddressSanitizer reserves terabytes of shadow memory: locking it would exhaust RAM
    warnings_.push_back("mlockall refused: not under AddressSanitizer; page faults may add latency");
#else
    if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0) applied_.push_back("memory locked");
    else warnings_.push_back("mlockall refused" + why(errno) + "; page faults may add latency");
#endif
    prefault_stack(opt.prefault_stack_bytes);
  }
  if (opt.cpu >= 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(opt.cpu, &set);
    const int err = pthread_setaffinity_np(pthread_self(), sizeof set, &set);
    if (err == 0) applied_.push_back("CPU " + std::to_string(opt.cpu));
    else warnings_.push_back("could not pin to CPU " + std::to_string(opt.cpu) + why(err));
  }
  prctl(PR_SET_TIMERSLACK, 1UL);  // 1 ns: no timer coalescing for this thread (as cyclictest does not coalesce either)
  if (opt.priority > 0) {
    sched_param sp{};
    sp.sched_priority = opt.priority;
    const int err = pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp);
    if (err == 0) applied_.push_back("SCHED_FIFO " + std::to_string(opt.priority));
    else warnings_.push_back("SCHED_FIFO priority " + std::to_string(opt.priority) + " refused" + why(err) +
                             "; running with the normal scheduler");
  }
  if (opt.dma_latency) {
    dma_fd_ = open("/dev/cpu_dma_latency", O_RDWR | O_CLOEXEC);
    const std::int32_t zero = 0;
    if (dma_fd_ >= 0 && write(dma_fd_, &zero, sizeof zero) == sizeof zero) applied_.push_back("cpu_dma_latency 0");
    else {
      warnings_.push_back("could not hold /dev/cpu_dma_latency at 0" + why(errno) + "; CPU idle states may add latency");
      if (dma_fd_ >= 0) close(dma_fd_);
      dma_fd_ = -1;
    }
  }
}

RtSetup::~RtSetup() {
  if (dma_fd_ >= 0) close(dma_fd_);
}

}  // namespace sinew::rt
