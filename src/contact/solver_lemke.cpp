// SPDX-License-Identifier: BSD-3-Clause
// Velocity-level time-stepping LCP with a pyramidal friction cone (Stewart and Trinkle 1996,
// "An implicit time-stepping scheme for rigid body dynamics with inelastic collisions and
// Coulomb friction"; Anitescu and Potra 1997), solved exactly by Lemke's method (lcp.hpp).
// Contact k has the unknowns (lambda_n, beta_1..N, gamma): the friction impulse is D beta with
// the N unit generators d_i = (cos 2 pi i / N, sin 2 pi i / N) of the tangent plane (the
// friction polygon is inscribed in the circle of radius mu lambda_n), and gamma, the slip
// speed, enforces maximal dissipation:
//   0 <= lambda_n _|_ c_n - target >= 0          c = c_free + A G z   (G: z -> (lambda_n, D beta))
//   0 <= beta     _|_ D^T c_t + gamma e >= 0
//   0 <= gamma    _|_ mu lambda_n - e^T beta >= 0
// target: Baumgarte and restitution (rows.hpp normal_target). An elliptic cone option means
// Pyramid4 here. At most lemke.max_vars unknowns (6 per contact for Pyramid4, 48 contacts).
#include <cmath>
#include <numbers>

#include "rows.hpp"
#include "scratch.hpp"
#include "sinew/model/configuration.hpp"

namespace sinew::contact {

namespace {

int facets(ConeType c) {
  switch (c) {
    case ConeType::Pyramid8: return 8;
    case ConeType::Pyramid16: return 16;
    default: return 4;
  }
}

// Groups the contacts into islands, the sets connected through the trees they touch (A couples
// no two islands, so the LCP splits into one per island): s.perm lists the contacts island by
// island, island i is s.perm[s.island_begin[i] ... s.island_begin[i + 1]). Returns the count.
int islands(const SolverWorkspace& ws, LemkeScratch& s) {
  const int nc = ws.nc;
  const bool dense = !ws.assembled || s.tree_root.empty();  // A given by the caller: one island
  const auto find = [&](int x) {
    while (s.tree_root[x] != x) x = s.tree_root[x] = s.tree_root[s.tree_root[x]];
    return x;
  };
  if (!dense) {
    for (std::size_t j = 0; j < s.tree_root.size(); ++j) s.tree_root[j] = static_cast<int>(j);
    for (int k = 0; k < nc; ++k)
      if (ws.tree_a[k] != 0 && ws.tree_b[k] != 0) s.tree_root[find(ws.tree_a[k])] = find(ws.tree_b[k]);
  }
  for (int k = 0; k < nc; ++k) s.key[k] = dense ? 0 : find(ws.tree_a[k] != 0 ? ws.tree_a[k] : ws.tree_b[k]), s.placed[k] = 0;
  int np = 0, ni = 0;
  for (int k = 0; k < nc; ++k) {
    if (s.placed[k]) continue;
    s.island_begin[ni++] = np;
    for (int l = k; l < nc; ++l)
      if (!s.placed[l] && s.key[l] == s.key[k]) s.perm[np++] = l, s.placed[l] = 1;
  }
  s.island_begin[ni] = np;
  return ni;
}

// Lemke on one island's LCP (M, q, z: its diagonal block and segments). Degenerate paths (M is
// only copositive, and degenerate for redundant contacts) can end on a false ray, cycle or take
// a wrong pivot in floating point. The attempts, until one gives a verified solution: e = 1
// without, then with the shift; then covering vectors pseudo-random in [1, 2) from a fixed seed
// (deterministic), alternately without and with it.
SolveStatus lemke_island(const Eigen::Ref<const MatrixX>& M, const Eigen::Ref<const VectorX>& q, Eigen::Ref<VectorX> z,
                         const Eigen::Ref<const VectorX>& shift_n, int max_pivots, LemkeWorkspace& lcp, int& pivots) {
  const int n = static_cast<int>(q.size());
  const auto none = lcp.cover.head(0);
  SolveStatus status = lemke(M, q, z, lcp, max_pivots, none, none);
  pivots += lcp.pivots;
  std::uint64_t seed = 0x5eed;
  for (int attempt = 1; attempt < 8 && status != SolveStatus::Converged; ++attempt) {
    if (attempt >= 2)
      for (int i = 0; i < n; ++i) lcp.cover[i] = 1.0 + uniform01(seed);
    const auto cover = attempt >= 2 ? lcp.cover.head(n) : none;
    const auto shift = attempt % 2 == 1 ? shift_n : none;
    status = lemke(M, q, z, lcp, max_pivots, cover, shift);
    pivots += lcp.pivots;
  }
  return status;
}

}  // namespace

SolveStatus solve_lemke(const Model& model, const Data& data, const SolverOptions& options, SolverWorkspace& ws) noexcept {
  LemkeScratch& s = ws.scratch->lemke;
  const int N = facets(options.cone), nk = N + 2, nc = ws.nc, n = nc * nk;
  if (n > s.max_vars) return SolveStatus::TooManyContacts;
  compute_delassus(model, data, ws);
  const int ni = islands(ws, s);
  // G (3 x (N + 1)): (lambda_n, beta) -> (lambda_n, lambda_t1, lambda_t2)
  Eigen::Matrix<double, 3, 17> G = Eigen::Matrix<double, 3, 17>::Zero();
  G(0, 0) = 1.0;
  for (int i = 0; i < N; ++i) {
    const double a = 2.0 * std::numbers::pi * i / N;
    G(1, 1 + i) = std::cos(a), G(2, 1 + i) = std::sin(a);
  }
  const auto Gk = G.leftCols(N + 1);
  Eigen::Matrix<double, 3, 17> AG;
  auto M = s.M.topLeftCorner(n, n);  // only the islands' diagonal blocks are formed and read
  for (int isl = 0; isl < ni; ++isl) {
    const int b = s.island_begin[isl] * nk, len = (s.island_begin[isl + 1] - s.island_begin[isl]) * nk;
    M.block(b, b, len, len).setZero();
  }
  // A contact set with more contacts than the bodies have dofs (a box on four corners) makes
  // A singular and the LCP degenerate. Lemke pivots with a compliance eps on the (lambda_n,
  // beta) rows, 1e-10 of A's largest diagonal entry, which makes that block positive definite;
  // the final basis's solution is recomputed without it when that basis allows (lcp.hpp).
  // Rows and columns are in island order: position i holds contact s.perm[i].
  const double eps = 1e-10 * ws.A.diagonal().head(3 * nc).maxCoeff();
  for (int isl = 0; isl < ni; ++isl) {
    for (int i = s.island_begin[isl]; i < s.island_begin[isl + 1]; ++i) {
      const int k = s.perm[i];
      for (int j = s.island_begin[isl]; j < s.island_begin[isl + 1]; ++j) {
        const Matrix3 Akl = ws.A.block<3, 3>(3 * k, 3 * s.perm[j]);
        if (Akl.isZero(0.0)) continue;
        AG.leftCols(N + 1).noalias() = Akl.lazyProduct(Gk);
        M.block(i * nk, j * nk, N + 1, N + 1).noalias() = Gk.transpose().lazyProduct(AG.leftCols(N + 1));
      }
      const int g = i * nk + N + 1;
      for (int r = 0; r < N; ++r) M(i * nk + 1 + r, g) = 1.0, M(g, i * nk + 1 + r) = -1.0;
      M(g, i * nk) = detail::friction_coefficient(ws, k);
      s.shift.segment(i * nk, N + 1).setConstant(eps);
      s.shift[i * nk + N + 1] = 0.0;
      auto q = s.q.segment(i * nk, nk);
      const Vector3 cf = ws.c_free.segment<3>(3 * k);
      q[0] = cf[0] - detail::normal_target(options, ws, k);
      q.segment(1, N).noalias() = G.block(1, 1, 2, N).transpose().lazyProduct(cf.tail<2>());
      q[N + 1] = 0.0;
    }
  }
  int pivots = 0;
  SolveStatus status = SolveStatus::Converged;
  for (int isl = 0; isl < ni && status == SolveStatus::Converged; ++isl) {
    const int b = s.island_begin[isl] * nk, len = (s.island_begin[isl + 1] - s.island_begin[isl]) * nk;
    status = lemke_island(M.block(b, b, len, len), s.q.segment(b, len), s.z.segment(b, len), s.shift.segment(b, len),
                          std::max(10 * len, options.max_iterations), s.lcp, pivots);
  }
  if (status != SolveStatus::Converged) {
    // no verified pivoting solution: projected Gauss-Seidel instead, reported as not exact
    const SolveStatus pgs = solve_pgs(model, data, options, ws);
    ws.iterations = pivots;
    return pgs == SolveStatus::NumericalFailure ? pgs : SolveStatus::MaxIterations;
  }
  ws.iterations = pivots;
  for (int i = 0; i < nc; ++i) ws.lambda.segment<3>(3 * s.perm[i]).noalias() = Gk.lazyProduct(s.z.segment(i * nk, N + 1));
  // residual: largest complementarity product of the LCP
  double res = 0.0;
  for (int isl = 0; isl < ni; ++isl) {
    const int b = s.island_begin[isl] * nk, len = (s.island_begin[isl + 1] - s.island_begin[isl]) * nk;
    for (int i = b; i < b + len; ++i)
      res = std::max(res, std::abs(s.z[i] * (M.row(i).segment(b, len).dot(s.z.segment(b, len)) + s.q[i])));
  }
  ws.residual = res;
  detail::impulse_to_velocity(model, data, ws);
  return status;
}

}  // namespace sinew::contact
