// SPDX-License-Identifier: BSD-3-Clause
// Fixed-bin histogram and percentiles read from cumulative counts.
#include "sinew/rt/histogram.hpp"

#include <algorithm>
#include <cmath>

namespace sinew::rt {

Histogram::Histogram(int bins, Nanos bin_ns) : bins_(static_cast<std::size_t>(std::max(bins, 1)), 0), bin_ns_(std::max<Nanos>(bin_ns, 1)) {}

void Histogram::record(Nanos x) noexcept {
  if (x < 0) x = 0;
  const Nanos b = x / bin_ns_;
  if (b < static_cast<Nanos>(bins_.size())) ++bins_[static_cast<std::size_t>(b)];
  else ++overflow_;
  ++count_;
  max_ = std::max(max_, x);
  sum_ += static_cast<double>(x);
}

void Histogram::reset() noexcept {
  std::fill(bins_.begin(), bins_.end(), 0);
  count_ = overflow_ = 0;
  max_ = 0;
  sum_ = 0;
}

void Histogram::add_counts(const std::vector<std::int64_t>& counts, std::int64_t overflow, Nanos max) noexcept {
  const std::size_t n = std::min(counts.size(), bins_.size());
  for (std::size_t i = 0; i < n; ++i) {
    bins_[i] += counts[i];
    count_ += counts[i];
    sum_ += static_cast<double>(counts[i]) * (static_cast<double>(i) + 0.5) * static_cast<double>(bin_ns_);
  }
  overflow_ += overflow;
  count_ += overflow;
  sum_ += static_cast<double>(overflow) * static_cast<double>(max);
  max_ = std::max(max_, max);
}

Nanos Histogram::quantile(double q) const noexcept {
  if (count_ == 0) return 0;
  const auto need = static_cast<std::int64_t>(std::ceil(std::clamp(q, 0.0, 1.0) * static_cast<double>(count_)));
  std::int64_t seen = 0;
  for (std::size_t i = 0; i < bins_.size(); ++i) {
    seen += bins_[i];
    if (seen >= need && seen > 0) return std::min<Nanos>(static_cast<Nanos>(i + 1) * bin_ns_, max_);
  }
  return max_;  // in the overflow bin: the maximum is the only value known
}

Percentiles Histogram::percentiles(double unit_ns) const noexcept {
  Percentiles p;
  p.count = count_;
  p.p50 = static_cast<double>(quantile(0.5)) / unit_ns;
  p.p99 = static_cast<double>(quantile(0.99)) / unit_ns;
  p.p999 = static_cast<double>(quantile(0.999)) / unit_ns;
  p.max = static_cast<double>(max_) / unit_ns;
  p.mean = count_ ? sum_ / static_cast<double>(count_) / unit_ns : 0.0;
  return p;
}

}  // namespace sinew::rt
