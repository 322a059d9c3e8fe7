// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Latest-value (triple) buffer: the writer always has a free slot and the reader always sees the
// most recent complete value. Three slots, one atomic index exchange per side, wait-free for both.
// One writer thread and one reader thread.
#include <array>
#include <atomic>
#include <cstdint>

namespace sinew::rt {

template <class T>
class TripleBuffer {
 public:
  /// Writer: fill the slot returned by write_slot(), then publish().
  T& write_slot() noexcept { return slots_[back_]; }
  void publish() noexcept {
    const std::uint8_t old = middle_.exchange(static_cast<std::uint8_t>(back_ | kFresh), std::memory_order_acq_rel);
    back_ = old & kIndex;
  }
  void write(const T& v) noexcept {
    write_slot() = v;
    publish();
  }
  /// Reader: takes the newest published value if there is one; returns whether it was new.
  bool update() noexcept {
    if (!(middle_.load(std::memory_order_relaxed) & kFresh)) return false;
    const std::uint8_t old = middle_.exchange(front_, std::memory_order_acq_rel);
    front_ = old & kIndex;
    return true;
  }
  const T& read() const noexcept { return slots_[front_]; }

 private:
  static constexpr std::uint8_t kIndex = 3, kFresh = 4;
  std::array<T, 3> slots_{};
  alignas(64) std::atomic<std::uint8_t> middle_{1};
  alignas(64) std::uint8_t back_ = 0;   // writer-owned
  alignas(64) std::uint8_t front_ = 2;  // reader-owned
};

}  // namespace sinew::rt
