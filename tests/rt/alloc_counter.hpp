#pragma once
// Counting global operator new for allocation tests (include in exactly one file of a test binary).
#include <atomic>
#include <cstdlib>
#include <new>

namespace sinew::test {
inline std::atomic<long> g_allocations{0};
inline std::atomic<bool> g_counting{false};

/// Counts heap allocations made by any thread while it lives.
struct AllocCounter {
  AllocCounter() {
    g_allocations = 0;
    g_counting = true;
  }
  ~AllocCounter() { g_counting = false; }
  long count() const { return g_allocations.load(); }
};
}  // namespace sinew::test

void* operator new(std::size_t n) {
  if (sinew::test::g_counting) ++sinew::test::g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void* operator new(std::size_t n, std::align_val_t a) {
  if (sinew::test::g_counting) ++sinew::test::g_allocations;
  const auto al = static_cast<std::size_t>(a);
  if (void* p = std::aligned_alloc(al, (n + al - 1) / al * al)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n, std::align_val_t a) { return operator new(n, a); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
