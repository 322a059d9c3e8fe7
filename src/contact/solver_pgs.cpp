// SPDX-License-Identifier: BSD-3-Clause
// Velocity-level time-stepping LCP (Stewart and Trinkle 1996; Anitescu and Potra 1997) by
// projected Gauss-Seidel on the contacts' 3x3 blocks (Erleben 2007, "Velocity-based shock
// propagation for multibody dynamics animation"; Catto's sequential impulses). For contact k
// with velocity c_k = c_free_k + sum_l A_kl lambda_l:
//   normal   0 <= lambda_n  _|_  c_n - target >= 0
//            lambda_n <- max(0, lambda_n - sor (c_n - target) / A_nn)
//   friction lambda_t <- lambda_t - c_t / a_t  (a_t = largest eigenvalue of A_tt), then projected on the
//            disk |lambda_t| <= mu lambda_n: kept if inside mu_static lambda_n (sticking), else
//            projected on the mu_kinetic disk (sliding). At a fixed point a sliding contact has
//            c_t parallel to -lambda_t (maximal dissipation) and a sticking one c_t = 0.
// target = erp (depth - slop) / dt or -e c_n- (restitution); see rows.hpp normal_target.
// A contact's update changes the velocities of the contacts that share a tree with it only (A is
// block sparse), so a sweep costs O(contacts x neighbours). Sweeps until the largest velocity
// change of a sweep, |delta lambda_k| A_kk, is below SolverOptions::pgs_tolerance (Converged)
// or max_sweeps (MaxIterations). Warm-started by assemble (unless the warm start is worse than
// zero impulses).
#include <cmath>

#include "rows.hpp"
#include "scratch.hpp"

namespace sinew::contact {

SolveStatus solve_pgs(const Model& model, const Data& data, const SolverOptions& options, SolverWorkspace& ws) noexcept {
  PgsScratch& s = ws.scratch->pgs;
  const int nc = ws.nc, m = 3 * nc;
  compute_delassus(model, data, ws);
  for (int k = 0; k < nc; ++k) {
    s.target[3 * k] = detail::normal_target(options, ws, k);
    s.mu_s[k] = ws.contacts[k].mu_static, s.mu_k[k] = ws.contacts[k].mu_kinetic;
    if (detail::friction_coefficient(ws, k) == ws.contacts[k].mu_kinetic) s.mu_s[k] = s.mu_k[k];  // sliding
    if (ws.lambda[3 * k] < 0.0) ws.lambda.segment<3>(3 * k).setZero();
  }
  auto A = ws.A.topLeftCorner(m, m);
  auto lambda = ws.lambda.head(m);
  // neighbours: the contacts whose A block with k can be nonzero (they share a tree with k);
  // all of them when the caller filled A (no assembled model)
  const bool dense = !ws.assembled;
  int nn = 0;
  for (int k = 0; k < nc; ++k) {
    s.nbr_begin[k] = nn;
    for (int l = 0; l < nc; ++l)
      if (dense || l == k || detail::share_tree(ws, k, l)) s.nbr[nn++] = l;
  }
  s.nbr_begin[nc] = nn;
  s.c.head(m).noalias() = A * lambda;
  s.c.head(m) += ws.c_free.head(m);
  // keep the warm start only if it is better than lambda = 0 for the LCP's quadratic
  // 1/2 l.A l + l.(c_free - target) (the kinetic energy gained, for frictionless contacts):
  // a poor warm start left unconverged after max_sweeps would add energy
  double f = 0.0;
  for (int k = 0; k < nc; ++k) {
    const auto l = lambda.segment<3>(3 * k);
    f += 0.5 * l.dot(s.c.segment<3>(3 * k) + ws.c_free.segment<3>(3 * k)) - l[0] * s.target[3 * k];
  }
  if (f > 0.0) {
    lambda.setZero();
    s.c.head(m) = ws.c_free.head(m);
  }
  SolveStatus status = SolveStatus::MaxIterations;
  int sweep = 0;
  for (; sweep < options.max_sweeps; ++sweep) {
    double change = 0.0;
    for (int k = 0; k < nc; ++k) {
      const int r = 3 * k;
      const Vector3 old = lambda.segment<3>(r);
      Vector3 l = old;
      const double Ann = A(r, r);
      if (!(Ann > 0.0)) continue;
      l[0] = std::max(0.0, l[0] - options.sor * (s.c[r] - s.target[r]) / Ann);
      // friction with the tangential velocity updated for the new normal impulse
      const Eigen::Vector2d ct = s.c.segment<2>(r + 1) + A.block<2, 1>(r + 1, r) * (l[0] - old[0]);
      // step 1 / a_t with a_t the largest eigenvalue of the 2x2 tangential block: a descent step
      const double ha = 0.5 * (A(r + 1, r + 1) + A(r + 2, r + 2)), hd = 0.5 * (A(r + 1, r + 1) - A(r + 2, r + 2));
      const double at = ha + std::sqrt(hd * hd + A(r + 1, r + 2) * A(r + 1, r + 2));
      Eigen::Vector2d lt = l.tail<2>() - ct / at;
      const double n = lt.norm();
      if (n > s.mu_s[k] * l[0]) lt *= s.mu_k[k] * l[0] / n;
      l.tail<2>() = lt;
      const Vector3 delta = l - old;
      if (delta.isZero(0.0)) continue;
      lambda.segment<3>(r) = l;
      for (int i = s.nbr_begin[k]; i < s.nbr_begin[k + 1]; ++i) {
        const int l = s.nbr[i];
        s.c.segment<3>(3 * l).noalias() += A.block<3, 3>(3 * l, r) * delta;
      }
      change = std::max(change, delta.cwiseAbs().maxCoeff() * Ann);
    }
    ws.residual = change;
    if (change <= options.pgs_tolerance) {
      status = SolveStatus::Converged;
      ++sweep;
      break;
    }
  }
  ws.iterations = sweep;
  if (!lambda.allFinite()) return SolveStatus::NumericalFailure;
  detail::impulse_to_velocity(model, data, ws);
  return status;
}

}  // namespace sinew::contact
