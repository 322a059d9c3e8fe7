#pragma once
// Size checks of the control-path functions (DESIGN.md "Errors"): assertions in debug builds,
// nothing in release builds, where the Python bindings and the `sinew` command check sizes and
// throw before they call. A failed check names the function and the sizes, then aborts.
#include <cstdio>
#include <cstdlib>

#include "sinew/model/data.hpp"

#ifndef NDEBUG
#define SINEW_DEBUG_CHECK(cond, ...)                         \
  do {                                                       \
    if (!(cond)) {                                           \
      std::fprintf(stderr, "sinew: debug check failed: ");   \
      std::fprintf(stderr, __VA_ARGS__);                     \
      std::fprintf(stderr, " (%s:%d)\n", __FILE__, __LINE__); \
      std::abort();                                          \
    }                                                        \
  } while (0)
#else
#define SINEW_DEBUG_CHECK(cond, ...) \
  do {                               \
  } while (0)
#endif

/// Data made for this model, q of nq entries and each further vector of nv (debug builds only).
namespace sinew::detail {
template <class... V>
bool all_have_size(long n, const V&... x) {
  return ((static_cast<long>(x.size()) == n) && ...);
}
}  // namespace sinew::detail

#ifndef NDEBUG
#define SINEW_CHECK_STATE(model, data, q, ...)                                                                \
  do {                                                                                                        \
    SINEW_DEBUG_CHECK(static_cast<int>((data).oMi.size()) == (model).njoints(), "%s: Data of another model",   \
                      __func__);                                                                              \
    SINEW_DEBUG_CHECK((q).size() == (model).nq, "%s: q has %ld entries, nq = %d", __func__,                    \
                      static_cast<long>((q).size()), (model).nq);                                             \
    SINEW_DEBUG_CHECK(::sinew::detail::all_have_size((model).nv __VA_OPT__(, ) __VA_ARGS__),                 \
                      "%s: a velocity-sized argument does not have nv = %d entries", __func__, (model).nv);  \
  } while (0)
#else
#define SINEW_CHECK_STATE(model, data, q, ...) \
  do {                                         \
  } while (0)
#endif
