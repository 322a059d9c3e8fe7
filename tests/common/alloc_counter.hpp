#pragma once
// Allocation counter for the tests of house rule 3 (no allocation on a control path): the test
// binary linking alloc_counter.cpp replaces the global operator new with one that counts while a
// Counter is alive.
namespace sinew::test {

struct Counter {
  Counter();
  ~Counter();
  long count() const;
};

}  // namespace sinew::test
