// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// An owning pointer with value semantics: copying it copies the object it owns. A struct can hold
// private state of an incomplete type through it and keep its copy and move operations defaulted;
// they must be defined (= default) where T is complete.
#include <memory>

namespace sinew::detail {

template <class T>
class DeepCopyPtr {
 public:
  DeepCopyPtr() = default;
  explicit DeepCopyPtr(std::unique_ptr<T> p) noexcept : p_(std::move(p)) {}
  DeepCopyPtr(const DeepCopyPtr& o) : p_(o.p_ ? std::make_unique<T>(*o.p_) : nullptr) {}
  DeepCopyPtr(DeepCopyPtr&&) noexcept = default;
  DeepCopyPtr& operator=(const DeepCopyPtr& o) {
    if (this != &o) p_ = o.p_ ? std::make_unique<T>(*o.p_) : nullptr;
    return *this;
  }
  DeepCopyPtr& operator=(DeepCopyPtr&&) noexcept = default;
  ~DeepCopyPtr() = default;

  T& operator*() const noexcept { return *p_; }
  T* operator->() const noexcept { return p_.get(); }
  T* get() const noexcept { return p_.get(); }
  explicit operator bool() const noexcept { return p_ != nullptr; }

 private:
  std::unique_ptr<T> p_;
};

}  // namespace sinew::detail
