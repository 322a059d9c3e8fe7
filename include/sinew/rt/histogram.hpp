// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Fixed-bin latency histogram: storage allocated once, record() is O(1) and never allocates.
// Percentiles are read from the cumulative counts (the upper edge of the bin that reaches the
// fraction, as cyclictest's histograms are read), the maximum is exact.
#include <cstdint>
#include <vector>

#include "sinew/rt/clock.hpp"

namespace sinew::rt {

struct Percentiles {
  double p50 = 0, p99 = 0, p999 = 0, max = 0, mean = 0;  ///< in the unit asked for (us by default)
  std::int64_t count = 0;
};

class Histogram {
 public:
  /// `bins` bins of `bin_ns` each from 0; larger values go to the overflow bin.
  explicit Histogram(int bins = 20000, Nanos bin_ns = kMicro);

  void record(Nanos x) noexcept;
  void reset() noexcept;
  /// Adds raw bin counts (from another tool's histogram of the same bin width).
  void add_counts(const std::vector<std::int64_t>& counts, std::int64_t overflow, Nanos max) noexcept;

  /// Value below which a fraction `q` (0..1) of the samples lie, in nanoseconds.
  Nanos quantile(double q) const noexcept;
  Percentiles percentiles(double unit_ns = kMicro) const noexcept;

  std::int64_t count() const noexcept { return count_; }
  std::int64_t overflow() const noexcept { return overflow_; }
  Nanos max() const noexcept { return max_; }
  Nanos bin_ns() const noexcept { return bin_ns_; }
  const std::vector<std::int64_t>& bins() const noexcept { return bins_; }

 private:
  std::vector<std::int64_t> bins_;
  Nanos bin_ns_;
  std::int64_t count_ = 0, overflow_ = 0;
  Nanos max_ = 0;
  double sum_ = 0;
};

}  // namespace sinew::rt
