// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Size checks of the control-path functions: assertions in debug builds (and with
// SINEW_DEBUG_CHECKS), nothing in release builds, where the Python bindings and the `sinew`
// command check sizes and throw before they call. A failed check names the function and the
// sizes, then aborts. Every kernel that takes Model-sized inputs starts with one of these.
#include <cstdio>
#include <cstdlib>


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
/// q of nq entries and each further vector of nv, for kernels without a Data.
#define SINEW_CHECK_SIZES(model, q, ...)                                                                     \
  do {                                                                                                        \
    SINEW_DEBUG_CHECK((q).size() == (model).nq, "%s: q has %ld entries, nq = %d", __func__,                    \
                      static_cast<long>((q).size()), (model).nq);                                             \
    SINEW_DEBUG_CHECK(::sinew::detail::all_have_size((model).nv __VA_OPT__(, ) __VA_ARGS__),                 \
                      "%s: a velocity-sized argument does not have nv = %d entries", __func__, (model).nv);  \
  } while (0)
/// Same for vectors of nv only (tangent-space kernels).
#define SINEW_CHECK_TANGENT(model, ...)                                                                      \
  SINEW_DEBUG_CHECK(::sinew::detail::all_have_size((model).nv, __VA_ARGS__),                                 \
                    "%s: a velocity-sized argument does not have nv = %d entries", __func__, (model).nv)
/// An index into a range [0, n).
#define SINEW_CHECK_INDEX(i, n, what) \
  SINEW_DEBUG_CHECK((i) >= 0 && (i) < (n), "%s: %s index %d out of range [0, %d)", __func__, what, static_cast<int>(i), static_cast<int>(n))
#define SINEW_CHECK_STATE(model, data, q, ...)                                                                \
  do {                                                                                                        \
    SINEW_DEBUG_CHECK(static_cast<int>((data).oMi.size()) == (model).njoints() && (data).J.cols() == (model).nv, \
                      "%s: Data of another model", __func__);                                                 \
    SINEW_DEBUG_CHECK((model).origin_inertias.size() == (model).inertias.size(),                              \
                      "%s: Model not finalized (call finalize())", __func__);                                 \
    SINEW_DEBUG_CHECK((q).size() == (model).nq, "%s: q has %ld entries, nq = %d", __func__,                    \
                      static_cast<long>((q).size()), (model).nq);                                             \
    SINEW_DEBUG_CHECK(::sinew::detail::all_have_size((model).nv __VA_OPT__(, ) __VA_ARGS__),                 \
                      "%s: a velocity-sized argument does not have nv = %d entries", __func__, (model).nv);  \
  } while (0)
#else
#define SINEW_CHECK_SIZES(model, q, ...) \
  do {                                   \
  } while (0)
#define SINEW_CHECK_TANGENT(model, ...) \
  do {                                  \
  } while (0)
#define SINEW_CHECK_INDEX(i, n, what) \
  do {                                \
  } while (0)
#define SINEW_CHECK_STATE(model, data, q, ...) \
  do {                                         \
  } while (0)
#endif
/// Data made for this model (kernels that take no q).
#define SINEW_CHECK_DATA(model, data)                                                                         \
  SINEW_DEBUG_CHECK(static_cast<int>((data).oMi.size()) == (model).njoints() && (data).J.cols() == (model).nv, \
                    "%s: Data of another model", __func__)
