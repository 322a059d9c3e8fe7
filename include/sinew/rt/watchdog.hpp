// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Watchdog on consecutive deadline misses. Default 20, as libfranka stops the robot after 20
// missed 1 ms commands ("communication_constraints_violation").
namespace sinew::rt {

class Watchdog {
 public:
  explicit Watchdog(int limit = 20) noexcept : limit_(limit) {}
  /// Feeds one cycle; returns true when the watchdog has tripped (and stays tripped until reset).
  bool update(bool missed) noexcept {
    misses_ = missed ? misses_ + 1 : 0;
    if (limit_ > 0 && misses_ >= limit_) tripped_ = true;
    return tripped_;
  }
  void reset() noexcept { misses_ = 0, tripped_ = false; }
  bool tripped() const noexcept { return tripped_; }
  int consecutive_misses() const noexcept { return misses_; }
  int limit() const noexcept { return limit_; }

 private:
  int limit_;
  int misses_ = 0;
  bool tripped_ = false;
};

}  // namespace sinew::rt
