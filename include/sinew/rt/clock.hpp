// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Monotonic time in integer nanoseconds, the one clock of the real-time layer (CLOCK_MONOTONIC,
// POSIX.1-2017 clock_gettime / clock_nanosleep).
#include <cstdint>
#include <ctime>

namespace sinew::rt {

using Nanos = std::int64_t;
constexpr Nanos kMicro = 1000;
constexpr Nanos kMilli = 1000 * kMicro;
constexpr Nanos kSecond = 1000 * kMilli;

inline Nanos now_ns() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return Nanos(ts.tv_sec) * kSecond + ts.tv_nsec;
}

inline timespec to_timespec(Nanos t) noexcept {
  return timespec{static_cast<time_t>(t / kSecond), static_cast<long>(t % kSecond)};
}

/// Sleeps until the absolute time `t` (TIMER_ABSTIME: no drift from the time spent computing).
inline void sleep_until(Nanos t) noexcept {
  const timespec ts = to_timespec(t);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) != 0) {
  }
}

}  // namespace sinew::rt

#include <string>

namespace sinew::rt {
/// Parses "1ms", "250us", "30s", "500ns", "2min" (a bare number is seconds); throws
/// sinew::ArgumentError naming the text otherwise.
Nanos parse_duration(const std::string& text);
/// "1 ms", "250 us", "30 s": the shortest exact unit.
std::string format_duration(Nanos t);
}  // namespace sinew::rt
