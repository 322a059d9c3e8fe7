// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Helpers of the qp tests: seeded random problems with a known feasible point, and the KKT check.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "sinew/error.hpp"
#include "sinew/qp/solver.hpp"

namespace sinew::qp::test {

struct Shape {
  int n, m_eq, m_in;
  bool bounds;
  int rank_H;  // n: strictly convex; < n: semidefinite
};

/// H = M M^T (+ 1e-2 I when rank_H == n); A, C Gaussian; rows and bounds built around a random
/// feasible point, about a third of them tight, some one-sided or free.
inline Problem random_problem(const Shape& s, unsigned seed) {
  std::mt19937 gen(seed);
  std::normal_distribution<double> N01;
  std::uniform_int_distribution<int> pick(0, 5);
  auto gauss = [&](int r, int c) { Matrix M(r, c); for (int j = 0; j < c; ++j) for (int i = 0; i < r; ++i) M(i, j) = N01(gen); return M; };
  Problem p(s.n, s.m_eq, s.m_in);
  const Matrix M = gauss(s.n, s.rank_H);
  p.H = M * M.transpose();
  if (s.rank_H == s.n) p.H.diagonal().array() += 1e-2;
  p.g = gauss(s.n, 1);
  const Vector x0 = gauss(s.n, 1);
  p.A = gauss(s.m_eq, s.n);
  p.b = p.A * x0;
  p.C = gauss(s.m_in, s.n);
  const Vector c0 = p.C * x0;
  for (int i = 0; i < s.m_in; ++i) {
    const int kind = pick(gen);
    const double lo = c0[i] - (kind < 2 ? 0.0 : std::abs(N01(gen))), hi = c0[i] + (kind == 2 ? 0.0 : std::abs(N01(gen)));
    p.l[i] = kind == 4 ? -kInf : lo;
    p.u[i] = kind == 5 ? kInf : hi;
  }
  if (!s.bounds) {
    p.x_min.resize(0);
    p.x_max.resize(0);
  } else {
    for (int i = 0; i < s.n; ++i) {
      p.x_min[i] = x0[i] - std::abs(N01(gen));
      p.x_max[i] = x0[i] + std::abs(N01(gen));
    }
  }
  return p;
}

/// KKT conditions of r for p to tol: feasibility, stationarity, multiplier signs, complementarity.
inline void expect_kkt(const Problem& p, const Result& r, double tol) {
  ASSERT_EQ(r.status, SolveStatus::Solved);
  EXPECT_LE(r.primal_residual, tol);
  EXPECT_LE(r.dual_residual, tol);
  Result check = r;  // the residuals recomputed independently of the solver's own report
  Vector work(std::max({p.n(), p.m_eq(), p.m_in()}));
  kkt_residuals(p, check, work);
  EXPECT_LE(check.primal_residual, tol);
  EXPECT_LE(check.dual_residual, tol);
  const Vector Cx = p.C * r.x;
  for (int i = 0; i < p.m_in(); ++i) {
    const double scale = 1 + std::abs(r.z[i]);
    if (r.z[i] > 0) { EXPECT_NEAR(Cx[i], p.u[i], tol * scale) << "row " << i; }
    if (r.z[i] < 0) { EXPECT_NEAR(Cx[i], p.l[i], tol * scale) << "row " << i; }
    if (r.active_in[i] == 0) { EXPECT_EQ(r.z[i], 0.0); }
    if (r.active_in[i] > 0) { EXPECT_GE(r.z[i], 0.0); }
    if (r.active_in[i] < 0) { EXPECT_LE(r.z[i], 0.0); }
  }
  for (int i = 0; p.has_bounds() && i < p.n(); ++i) {
    if (r.w[i] > 0) { EXPECT_NEAR(r.x[i], p.x_max[i], tol) << "bound " << i; }
    if (r.w[i] < 0) { EXPECT_NEAR(r.x[i], p.x_min[i], tol) << "bound " << i; }
    if (r.active_bound[i] == 0) { EXPECT_EQ(r.w[i], 0.0); }
  }
}

}  // namespace sinew::qp::test
