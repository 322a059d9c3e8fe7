// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Runs Debian's cyclictest (rt-tests) as a child process and reads its latency histogram.
#include <string>

#include "sinew/rt/histogram.hpp"

namespace sinew::rt {

struct CyclictestOptions {
  Nanos period_ns = kMilli;
  std::int64_t loops = 1000;
  int priority = 0;  ///< 0: normal scheduler
  int cpu = -1;
  int hist_us = 20000;  ///< histogram range (1 us bins)
  std::string program = "cyclictest";
};

struct CyclictestResult {
  bool ran = false;
  std::string error;  ///< why it did not run (not installed, refused, ...)
  Histogram latency{20000, kMicro};
  std::string command;
};

/// Starts cyclictest (non-blocking); wait_cyclictest() collects the result.
int start_cyclictest(const CyclictestOptions& opt, const std::string& histfile, std::string& command, std::string& error);
CyclictestResult wait_cyclictest(int pid, const std::string& histfile, const CyclictestOptions& opt);
/// Parses a cyclictest --histfile (exposed for tests).
bool parse_cyclictest_histogram(const std::string& text, Histogram& out);

}  // namespace sinew::rt
