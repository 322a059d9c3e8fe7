// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Allocation counter for the tests that prove no allocation on a control path: the test
// binary linking alloc_counter.cpp replaces the global operator new with one that counts while a
// Counter is alive.
namespace sinew::test {

struct Counter {
  Counter();
  ~Counter();
  long count() const;
};

}  // namespace sinew::test
