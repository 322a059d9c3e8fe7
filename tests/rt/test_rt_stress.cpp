// SPDX-License-Identifier: BSD-3-Clause
// Multi-threaded stress of the lock-free exchange: one producer and one consumer thread hammer the
// SPSC ring and the triple buffer; every value arrives once and in order, and the reader never sees
// a torn value. Meant to run under ThreadSanitizer (tests/rt/tsan.sh) as well as normally.
#include <gtest/gtest.h>

#include <array>
#include <thread>

#include "sinew/rt/spsc_ring.hpp"
#include "sinew/rt/triple_buffer.hpp"

using namespace sinew::rt;

TEST(RtStress, SpscRingDeliversEveryValueInOrder) {
  constexpr std::uint64_t n = 200000;
  static SpscRing<std::uint64_t, 256> ring;
  std::thread producer([] {
    for (std::uint64_t i = 1; i <= n;)
      if (ring.try_push(i)) ++i;
  });
  std::uint64_t expect = 1, bad = 0;
  while (expect <= n) {
    std::uint64_t x;
    if (ring.try_pop(x)) bad += (x != expect++);
  }
  producer.join();
  EXPECT_EQ(bad, 0u);
  std::uint64_t x;
  EXPECT_FALSE(ring.try_pop(x));
}

TEST(RtStress, TripleBufferNeverTears) {
  struct Sample {
    std::array<std::uint64_t, 16> v;
  };
  constexpr std::uint64_t n = 100000;
  static TripleBuffer<Sample> buf;
  std::thread writer([] {
    for (std::uint64_t i = 1; i <= n; ++i) {
      Sample& s = buf.write_slot();
      for (auto& x : s.v) x = i;
      buf.publish();
    }
  });
  std::uint64_t last = 0, torn = 0, backwards = 0;
  while (last < n) {
    if (!buf.update()) continue;
    const Sample& s = buf.read();
    for (auto x : s.v) torn += (x != s.v[0]);
    backwards += (s.v[0] < last);
    last = s.v[0];
  }
  writer.join();
  EXPECT_EQ(torn, 0u);
  EXPECT_EQ(backwards, 0u);
}
