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

}  // namespace

SolveStatus solve_lemke(const SolverOptions& options, ContactWorkspace& ws) noexcept {
  LemkeScratch& s = ws.lemke;
  const int N = facets(options.cone), nk = N + 2, nc = ws.nc, n = nc * nk;
  if (n > s.max_vars) return SolveStatus::TooManyContacts;
  compute_delassus(ws);
  // G (3 x (N + 1)): (lambda_n, beta) -> (lambda_n, lambda_t1, lambda_t2)
  Eigen::Matrix<double, 3, 17> G = Eigen::Matrix<double, 3, 17>::Zero();
  G(0, 0) = 1.0;
  for (int i = 0; i < N; ++i) {
    const double a = 2.0 * std::numbers::pi * i / N;
    G(1, 1 + i) = std::cos(a), G(2, 1 + i) = std::sin(a);
  }
  const auto Gk = G.leftCols(N + 1);
  Eigen::Matrix<double, 3, 17> AG;
  auto M = s.M.topLeftCorner(n, n);
  M.setZero();
  // A contact set with more contacts than the bodies have dofs (a box on four corners) makes
  // A singular and the LCP degenerate. Lemke pivots with a compliance eps on the (lambda_n,
  // beta) rows, 1e-10 of A's largest diagonal entry, which makes that block positive definite;
  // the final basis's solution is recomputed without it when that basis allows (lcp.hpp).
  const double eps = 1e-10 * ws.A.diagonal().head(3 * nc).maxCoeff();
  for (int k = 0; k < nc; ++k) {
    for (int l = 0; l < nc; ++l) {
      const Matrix3 Akl = ws.A.block<3, 3>(3 * k, 3 * l);
      if (Akl.isZero(0.0)) continue;
      AG.leftCols(N + 1).noalias() = Akl.lazyProduct(Gk);
      M.block(k * nk, l * nk, N + 1, N + 1).noalias() = Gk.transpose().lazyProduct(AG.leftCols(N + 1));
    }
    const int g = k * nk + N + 1;
    for (int i = 0; i < N; ++i) M(k * nk + 1 + i, g) = 1.0, M(g, k * nk + 1 + i) = -1.0;
    M(g, k * nk) = detail::friction_coefficient(ws, k);
    s.shift.segment(k * nk, N + 1).setConstant(eps);
    s.shift[k * nk + N + 1] = 0.0;
    auto q = s.q.segment(k * nk, nk);
    const Vector3 cf = ws.c_free.segment<3>(3 * k);
    q[0] = cf[0] - detail::normal_target(options, ws, k);
    q.segment(1, N).noalias() = G.block(1, 1, 2, N).transpose().lazyProduct(cf.tail<2>());
    q[N + 1] = 0.0;
  }
  // Degenerate paths (M is only copositive, and degenerate for redundant contacts) can end on a
  // false ray, cycle or take a wrong pivot in floating point. The attempts, until one gives a
  // verified solution: e = 1 without, then with the shift; then covering vectors pseudo-random
  // in [1, 2) from a fixed seed (deterministic), alternately without and with it.
  const int max_pivots = std::max(10 * n, options.max_iterations);
  const auto none = s.lcp.cover.head(0);
  SolveStatus status = lemke(M, s.q.head(n), s.z.head(n), s.lcp, max_pivots, none, none);
  int pivots = s.lcp.pivots;
  std::uint64_t seed = 0x5eed;
  for (int attempt = 1; attempt < 8 && status != SolveStatus::Converged; ++attempt) {
    if (attempt >= 2)
      for (int i = 0; i < n; ++i) s.lcp.cover[i] = 1.0 + uniform01(seed);
    const auto cover = attempt >= 2 ? s.lcp.cover.head(n) : none;
    const auto shift = attempt % 2 == 1 ? s.shift.head(n) : none;
    status = lemke(M, s.q.head(n), s.z.head(n), s.lcp, max_pivots, cover, shift);
    pivots += s.lcp.pivots;
  }
  if (status != SolveStatus::Converged) {
    // no verified pivoting solution: projected Gauss-Seidel instead, reported as not exact
    const SolveStatus pgs = solve_pgs(options, ws);
    ws.iterations = pivots;
    return pgs == SolveStatus::NumericalFailure ? pgs : SolveStatus::MaxIterations;
  }
  ws.iterations = pivots;
  for (int k = 0; k < nc; ++k) ws.lambda.segment<3>(3 * k).noalias() = Gk.lazyProduct(s.z.segment(k * nk, N + 1));
  // residual: largest complementarity product of the LCP
  double res = 0.0;
  for (int i = 0; i < n; ++i) res = std::max(res, std::abs(s.z[i] * (M.row(i).dot(s.z.head(n)) + s.q[i])));
  ws.residual = res;
  detail::impulse_to_velocity(ws);
  return status;
}

}  // namespace sinew::contact
