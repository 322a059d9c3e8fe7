// SPDX-License-Identifier: BSD-3-Clause
// Convex soft contact in the manner of MuJoCo (Todorov 2014, "Convex and analytically-invertible
// dynamics with contacts and constraints", ICRA; MuJoCo documentation, "Computation"), at the
// velocity level of problem.hpp. The dual problem
//   min_{lambda in K}  1/2 lambda^T (A + R) lambda + lambda^T (c_free - c_ref)
// (K the friction cones, R > 0 diagonal) is strictly convex: its solution is unique. We solve
// its primal, as MuJoCo's Newton solver does:
//   min_v  f(v) = 1/2 (v - v_free)^T M (v - v_free) + sum_k l_k(J_k v - c_ref_k)
//   l(y) = max_{lambda in K} (-lambda^T y - 1/2 lambda^T R lambda) = 1/2 |Pi(z)|^2,
// z = -R^-1/2 y, Pi the projection onto the scaled cone R^1/2 K (a second-order cone with
// mu~ = mu sqrt(R_t / R_n)); lambda = R^-1/2 Pi(z) and grad l = -lambda. Each contact is in
// one of three zones: inside the cone (l quadratic), in its polar (separating, l = 0) or
// between (l = (z_n + mu~ |z_t|)^2 / (2 (1 + mu~^2))). f is C1 and piecewise smooth; Newton's
// method with the generalised Hessian M + J^T D J (Cholesky over the blocks of the kinematic
// trees, tree_cholesky.hpp) and an exact line
// search (1-D Newton on f' along the direction, bracketed) converges in a few iterations to
// round-off, whatever the conditioning of R (large impratio). Pyramidal cones (ConeType) are
// sums of soft edge inequalities instead (pyramid_eval).
//
// Per contact (MuJoCo's parameters, contact/softness.hpp):
//   c_ref = c + dt a_ref,  a_ref_n = -B c_n - K d(r) r (r = -(depth + margin), MuJoCo's pos - margin),
//   a_ref_t = -max(B |c_t|, min(|c_t| / dt, mu lambda_n,prev w / dt)) c_t / |c_t|
// MuJoCo's friction reference is -B c_t: below |c_t| = mu g / B (5 cm/s at solref 0.02) it asks
// for less than Coulomb's deceleration, so the end of a slide decays exponentially (MuJoCo's
// t(v < 1e-3) is 5.8 % late, scenario 1 of docs/testing.md). Ours asks at least for the deceleration that
// Coulomb friction produced in the last step (lambda_prev from the warm start), without
// stopping past zero: the slide ends at mu g, and a fast slide is MuJoCo's.
//   R_n = (1 - d) / d w,  R_t = R_n / impratio
// plus the rest stabilisation of SolverOptions::rest_velocity: c_ref += R lambda_prev (and the
// spring on r + rest_penetration for a time-constant softness). w is MuJoCo's diagApprox, the
// bodies' inverse weights at the reference configuration (constant; SolverOptions::
// exact_regularizer uses A_nn), so the solver never forms A = J M^-1 J^T: its cost per Newton
// iteration is the Hessian's blocks, their Cholesky factor (tree_cholesky.hpp) and the line
// search, O(contacts * dofs^2) on the trees the contacts touch. Joint dry friction adds one
// row per dof (SolverOptions::joint_friction, friction_row below), MuJoCo's friction loss.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "rows.hpp"
#include "scratch.hpp"
#include "tree_cholesky.hpp"
#include "sinew/contact/softness.hpp"

namespace sinew::contact {

namespace {

// Pyramidal cone with N edges g_j = (1, mu cos a_j, mu sin a_j), a_j = 2 pi j / N (inscribed in
// the circle): lambda = sum_j f_j g_j with f_j >= 0, each edge a soft inequality of its own,
// l = sum_j min(g_j . y, 0)^2 / (2 R_j). R_j = N R_n gives the normal direction the elliptic
// cone's regulariser (the same impacts); friction is then softer (R_t = 2 R_n / mu^2 along an
// edge, MuJoCo's pyramidal creep), which is why the elliptic cone is the default. With 8 or
// 16 edges, the soft edges next to the slip direction take part too and the friction falls
// below mu lambda_n (sliding box: 4.35 m/s^2 instead of 4.905 with 8 edges): Pyramid4 is
// MuJoCo's pyramid and the one to use here.
double pyramid_eval(const Vector3& y, double Rn, double mu, int N, Vector3& lambda, Matrix3* Hy) {
  const double Rj = N * Rn;
  double cost = 0.0;
  lambda.setZero();
  if (Hy) Hy->setZero();
  for (int j = 0; j < N; ++j) {
    const double a = 2.0 * std::numbers::pi * j / N;
    const Vector3 g(1.0, mu * std::cos(a), mu * std::sin(a));
    const double yj = g.dot(y);
    if (yj >= 0.0) continue;
    lambda -= (yj / Rj) * g;
    cost += 0.5 * yj * yj / Rj;
    if (Hy) Hy->noalias() += g * g.transpose() / Rj;
  }
  return cost;
}

// lambda, cost l and (optionally) the Hessian d^2 l / dy^2 of one contact at y = J_k v - c_ref;
// S = (R_n^-1/2, R_t^-1/2, mu~ = mu sqrt(R_t / R_n)), from prepare().
double cone_eval(const Vector3& y, const Vector3& S, double mu, int facets, Vector3& lambda, Matrix3* Hy) {
  if (facets > 0) return pyramid_eval(y, 1.0 / (S[0] * S[0]), mu, facets, lambda, Hy);
  const double sn = S[0], st = S[1], mut = S[2];
  const double zn = -sn * y[0];
  const Eigen::Vector2d zt(-st * y[1], -st * y[2]);
  const double t = zt.norm();
  Vector3 ls;  // lambda in scaled coordinates
  Matrix3 Hz;
  if (t <= mut * zn) {  // inside the cone: every row active
    ls << zn, zt;
    Hz.setIdentity();
  } else if (mut * t <= -zn) {  // polar cone: separating
    lambda.setZero();
    if (Hy) Hy->setZero();
    return 0.0;
  } else {  // on the cone's surface
    const double w = zn + mut * t, s = 1.0 / (1.0 + mut * mut);
    const Eigen::Vector2d u = zt / t;
    ls << w * s, mut * w * s * u;
    if (Hy) {
      Vector3 gs(1.0, mut * u[0], mut * u[1]);
      Hz.noalias() = s * gs * gs.transpose();
      Hz.bottomRightCorner<2, 2>() += s * w * mut / t * (Eigen::Matrix2d::Identity() - u * u.transpose());
    }
  }
  const Vector3 D(sn, st, st);
  lambda = D.cwiseProduct(ls);
  if (Hy) *Hy = D.asDiagonal() * Hz * D.asDiagonal();
  return 0.5 * ls.squaredNorm();
}

// The scale w of R_n = (1 - d) / d w (SolverOptions::exact_regularizer): MuJoCo's diagApprox
// of an elliptic contact, the sum of the two bodies' body_invweight0 (translation), or A_nn.
double regularizer_scale(const SolverOptions& o, const SolverWorkspace& ws, int k) {
  const ContactPoint& cp = ws.contacts[k];
  if (o.exact_regularizer) return std::max(ws.A(3 * k, 3 * k), 1e-12);
  return std::max(ws.body_weight[cp.body_a] + ws.body_weight[cp.body_b], 1e-12);
}

// Per-contact parameters of this step: mu, R, c_ref.
void prepare(const Model& model, const Data& data, const SolverOptions& o, SolverWorkspace& ws) {
  ConvexScratch& s = ws.scratch->convex;
  if (o.exact_regularizer) compute_delassus(model, data, ws);
  for (int k = 0; k < ws.nc; ++k) {
    const ContactPoint& cp = ws.contacts[k];
    const Vector3 c = ws.c.segment<3>(3 * k);
    const double r = -(cp.depth + cp.margin);  // MuJoCo: distance - includemargin
    const double d = impedance(cp.softness, r);
    const ReferenceGains g = reference_gains(cp.softness, ws.dt);
    const double w = regularizer_scale(o, ws, k);
    const double Rn = (1.0 - d) / d * w, Rt = Rn / std::max(o.impratio, 1e-12);
    s.R.segment<3>(3 * k) << Rn, Rt, Rt;
    // kinetic friction for a contact that was sliding, static otherwise
    s.mu[k] = c.tail<2>().norm() > 1e-3 ? cp.mu_kinetic : cp.mu_static;
    s.S.segment<3>(3 * k) << 1.0 / std::sqrt(Rn), 1.0 / std::sqrt(Rt), s.mu[k] * std::sqrt(Rt / Rn);
    const Vector3 lp = ws.lambda.segment<3>(3 * k);  // warm start: last step's impulse
    Vector3 ref = c - ws.dt * g.damping * c;
    // friction reference: at least the deceleration Coulomb friction gave last step (see top)
    const double ct = c.tail<2>().norm();
    const double att = o.exact_regularizer ? 0.5 * (ws.A(3 * k + 1, 3 * k + 1) + ws.A(3 * k + 2, 3 * k + 2)) : w;
    const double decel = std::min(ct / ws.dt, s.mu[k] * std::max(0.0, lp[0]) * att / ws.dt);
    if (ct > 0.0 && decel > g.damping * ct) ref.tail<2>() = c.tail<2>() * (1.0 - ws.dt * decel / ct);
    // rest stabilisation (problem.hpp): the regulariser centred on lambda_prev
    const bool rest = c.norm() < o.rest_velocity && d >= o.rest_min_impedance;
    const bool rest_normal = rest && cp.softness.time_constant > 0.0;
    ref[0] -= ws.dt * g.stiffness * d * (rest_normal ? r + o.rest_penetration : r);
    if (rest_normal) ref[0] += Rn * lp[0];
    if (rest) ref.tail<2>() += Rt * lp.tail<2>();
    s.c_ref.segment<3>(3 * k) = ref;
  }
  // joint friction rows (SolverOptions::joint_friction): MuJoCo's frictionloss constraint, K = 0,
  // at the default softness and its impedance at r = 0
  const Softness soft{};
  const double d = impedance(soft, 0.0), B = reference_gains(soft, ws.dt).damping;
  for (Eigen::Index i = 0; i < s.fR.size(); ++i) {
    const double v = ws.friction_v[i];
    s.fR[i] = std::max((1.0 - d) / d * ws.friction_weight[i], 1e-12);
    s.fF[i] = ws.friction_torque[i] * ws.dt;
    s.fref[i] = v - ws.dt * B * v;
    if (std::abs(v) < o.rest_velocity && d >= o.rest_min_impedance) s.fref[i] += s.fR[i] * ws.friction_lambda[i];
  }
}

// One friction row: impulse in [-F, F] with regulariser R, y = v_d - reference;
// l(y) = y^2 / (2 R) for |y| <= R F (sticking), F |y| - R F^2 / 2 beyond (sliding); dl/dy =
// -lambda, d2l/dy2 = curvature (1 / R sticking, 0 sliding).
double friction_row(double y, double R, double F, double& lambda, double& curvature) {
  if (std::abs(y) <= R * F) {
    lambda = -y / R, curvature = 1.0 / R;
    return 0.5 * y * y / R;
  }
  lambda = y > 0.0 ? -F : F, curvature = 0.0;
  return F * std::abs(y) - 0.5 * R * F * F;
}

// out = M x, M block diagonal over the trees.
void mass_times(const ConvexScratch& s, const MatrixX& M, const VectorX& x, VectorX& out) {
  for (std::size_t t = 0; t + 1 < s.block_begin.size(); ++t) {
    const int b = s.block_begin[t], n = s.block_begin[t + 1] - b;
    out.segment(b, n).noalias() = M.block(b, b, n, n) * x.segment(b, n);
  }
}

// y = J v - c_ref, lambda(v) and the primal cost f(v) (Hessians into s.Hy when asked).
double evaluate(const Data& data, SolverWorkspace& ws, const VectorX& v, bool hessian) {
  ConvexScratch& s = ws.scratch->convex;
  const MatrixX& M = data.M;
  s.tmp = v - ws.v_free;
  mass_times(s, M, s.tmp, s.g);  // g is scratch here: the Newton loop recomputes it
  double f = 0.5 * s.tmp.dot(s.g);
  for (int k = 0; k < ws.nc; ++k) {
    const Vector3 y = detail::rows_times(ws, k, v) - s.c_ref.segment<3>(3 * k);
    s.y.segment<3>(3 * k) = y;
    Vector3 lam;
    f += cone_eval(y, s.S.segment<3>(3 * k), s.mu[k], s.facets, lam, hessian ? &s.Hy[k] : nullptr);
    s.lambda.segment<3>(3 * k) = lam;
  }
  if (s.rows_friction)
    for (Eigen::Index i = 0; i < s.fR.size(); ++i) {
      s.fy[i] = v[ws.friction_dofs[static_cast<std::size_t>(i)]] - s.fref[i];
      f += friction_row(s.fy[i], s.fR[i], s.fF[i], s.flambda[i], s.fH[i]);
    }
  return f;
}

// One contact along the line y(alpha) = y + alpha dy, elliptic cone, in scaled coordinates
// z = -D y: z_n(alpha) = zn + alpha dzn, |z_t(alpha)|^2 = uu + 2 alpha uv + alpha^2 vv. The cost
// l = 1/2 |Pi(z)|^2 has dl/dalpha = Pi(z) . dz; on the cone's surface (w = z_n + mu~ t,
// s = 1 / (1 + mu~^2)) l = s w^2 / 2, so with t' = dt/dalpha and t'' = (vv - t'^2) / t:
//   dl/dalpha = s w (dzn + mu~ t'),  d2l/dalpha2 = s ((dzn + mu~ t')^2 + w mu~ t'').
using LineContact = ConvexScratch::Line;

void line_terms(const LineContact& c, double alpha, double& d1, double& d2) {
  const double zn = c.zn + alpha * c.dzn;
  const double tt = std::max(0.0, c.uu + alpha * (2.0 * c.uv + alpha * c.vv));
  const double t = std::sqrt(tt);
  if (t <= c.mut * zn) {  // inside: l = |z|^2 / 2
    d1 += zn * c.dzn + c.uv + alpha * c.vv;
    d2 += c.dzn * c.dzn + c.vv;
  } else if (c.mut * t > -zn && t > 0.0) {  // on the surface (else polar: l = 0)
    const double s = 1.0 / (1.0 + c.mut * c.mut), w = zn + c.mut * t;
    const double tp = (c.uv + alpha * c.vv) / t, g = c.dzn + c.mut * tp;
    d1 += s * w * g;
    d2 += s * (g * g + w * c.mut * std::max(0.0, c.vv - tp * tp) / t);
  }
}

// Exact line search: the root of f'(alpha) = a + alpha b + sum_k dl_k/dalpha along dir, by
// Newton's method safeguarded by bisection on the bracket. The elliptic contacts' line
// coefficients are formed once (LineContact), so an iteration costs ~30 flops per contact.
double line_search(SolverWorkspace& ws, double a, double b) {
  ConvexScratch& s = ws.scratch->convex;
  LineContact* lc = s.line.data();
  if (s.facets == 0)
    for (int k = 0; k < ws.nc; ++k) {
      const Vector3 S = s.S.segment<3>(3 * k), y = s.y.segment<3>(3 * k), dy = s.dy.segment<3>(3 * k);
      const Eigen::Vector2d zt = -S[1] * y.tail<2>(), dzt = -S[1] * dy.tail<2>();
      lc[k] = {-S[0] * y[0], -S[0] * dy[0], zt.squaredNorm(), zt.dot(dzt), dzt.squaredNorm(), S[2]};
    }
  double lo = 0.0, hi = INFINITY, alpha = 1.0;
  const double d0 = std::abs(a);
  for (int it = 0; it < 60; ++it) {
    double d1 = a + alpha * b, d2 = b;
    if (s.rows_friction)
      for (Eigen::Index i = 0; i < s.fR.size(); ++i) {
        double lam, h;
        friction_row(s.fy[i] + alpha * s.fdy[i], s.fR[i], s.fF[i], lam, h);
        d1 -= lam * s.fdy[i], d2 += h * s.fdy[i] * s.fdy[i];
      }
    if (s.facets == 0) {
      for (int k = 0; k < ws.nc; ++k) line_terms(lc[k], alpha, d1, d2);
    } else {
      for (int k = 0; k < ws.nc; ++k) {
        const Vector3 dy = s.dy.segment<3>(3 * k);
        const Vector3 y = s.y.segment<3>(3 * k) + alpha * dy;
        Vector3 lam;
        Matrix3 H;
        cone_eval(y, s.S.segment<3>(3 * k), s.mu[k], s.facets, lam, &H);
        d1 -= lam.dot(dy);
        d2 += dy.dot(H * dy);
      }
    }
    if (std::abs(d1) <= 1e-10 * d0) break;
    (d1 < 0.0 ? lo : hi) = alpha;
    double next = d2 > 0.0 ? alpha - d1 / d2 : INFINITY;
    if (!(next > lo && next < hi)) next = std::isfinite(hi) ? 0.5 * (lo + hi) : 2.0 * alpha;
    if (std::abs(next - alpha) <= 1e-15 * alpha) break;
    alpha = next;
  }
  return alpha;
}

// H = M + sum_k J_k^T Hy_k J_k on the lower triangle of the pattern's blocks (all that the
// factorisation reads).
void newton_matrix(ConvexScratch& s, const SolverWorkspace& ws, const MatrixX& M) {
  const int nb = static_cast<int>(s.block_begin.size()) - 1;
  for (int j = 0; j < nb; ++j)
    for (int i = j; i < nb; ++i) {
      if (!s.pattern[static_cast<std::size_t>(i * nb + j)]) continue;
      const int bi = s.block_begin[i], bj = s.block_begin[j];
      auto Hij = s.H.block(bi, bj, s.block_begin[i + 1] - bi, s.block_begin[j + 1] - bj);
      if (i == j) Hij = M.block(bi, bj, Hij.rows(), Hij.cols());
      else Hij.setZero();
    }
  for (int k = 0; k < ws.nc; ++k) {
    const Matrix3& Hk = s.Hy[k];
    if (Hk.isZero(0.0)) continue;
    const int* d = ws.dofs.data() + 2 * ws.nv * k;
    const int n = ws.ndofs[k];
    const auto Jk = detail::compact_rows(ws, k);
    auto HJk = s.HJ.leftCols(n);
    HJk.noalias() = Hk * Jk;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        if (d[i] >= d[j]) s.H(d[i], d[j]) += Jk.col(i).dot(HJk.col(j));
  }
  if (s.rows_friction)
    for (Eigen::Index i = 0; i < s.fR.size(); ++i) {
      const int dof = ws.friction_dofs[static_cast<std::size_t>(i)];
      s.H(dof, dof) += s.fH[i];
    }
}

}  // namespace

SolveStatus solve_convex(const Model& model, const Data& data, const SolverOptions& options, SolverWorkspace& ws) noexcept {
  ConvexScratch& s = ws.scratch->convex;
  const MatrixX& M = data.M;
  s.facets = options.cone == ConeType::Pyramid4 ? 4 : options.cone == ConeType::Pyramid8 ? 8
           : options.cone == ConeType::Pyramid16 ? 16 : 0;
  s.rows_friction = options.joint_friction && s.fR.size() > 0;
  prepare(model, data, options, ws);
  // start from the better of v_free and the warm start v_free + M^-1 J^T lambda_prev
  s.v = ws.v_free;
  double f = evaluate(data, ws, s.v, true);
  detail::impulse_to_velocity(model, data, ws);
  s.dir = ws.v_free + ws.dv;
  const double fw = evaluate(data, ws, s.dir, true);
  if (fw < f) s.v = s.dir, f = fw;
  else evaluate(data, ws, s.v, true);
  detail::factor_pattern(s, ws);
  mass_times(s, M, ws.v_free, s.tmp);
  const double scale = 1.0 + s.tmp.lpNorm<Eigen::Infinity>();
  SolveStatus status = SolveStatus::MaxIterations;
  int it = 0;
  for (; it < options.max_iterations; ++it) {
    // gradient M (v - v_free) - J^T lambda and Hessian M + J^T Hy J
    s.tmp = s.v - ws.v_free;
    mass_times(s, M, s.tmp, s.g);
    for (int k = 0; k < ws.nc; ++k) detail::add_rows_transpose(ws, k, -s.lambda.segment<3>(3 * k), s.g);
    if (s.rows_friction)
      for (Eigen::Index i = 0; i < s.fR.size(); ++i) s.g[ws.friction_dofs[static_cast<std::size_t>(i)]] -= s.flambda[i];
    ws.residual = s.g.lpNorm<Eigen::Infinity>() / scale;
    if (ws.residual <= options.tolerance) {
      status = SolveStatus::Converged;
      break;
    }
    newton_matrix(s, ws, M);
    if (!detail::block_cholesky(s)) return SolveStatus::NumericalFailure;
    s.dir = -s.g;
    detail::block_solve(s, s.dir);
    mass_times(s, M, s.dir, s.Mdir);
    for (int k = 0; k < ws.nc; ++k) s.dy.segment<3>(3 * k) = detail::rows_times(ws, k, s.dir);
    if (s.rows_friction)
      for (Eigen::Index i = 0; i < s.fR.size(); ++i) s.fdy[i] = s.dir[ws.friction_dofs[static_cast<std::size_t>(i)]];
    const double a = s.Mdir.dot(s.v - ws.v_free), b = s.Mdir.dot(s.dir);
    const double alpha = line_search(ws, a, b);
    s.v += alpha * s.dir;
    f = evaluate(data, ws, s.v, true);
    if (!std::isfinite(f)) return SolveStatus::NumericalFailure;
  }
  ws.iterations = it;
  ws.lambda.head(3 * ws.nc) = s.lambda.head(3 * ws.nc);
  if (s.rows_friction) ws.friction_lambda = s.flambda;
  ws.dv = s.v - ws.v_free;  // the primal solution: M^-1 (J^T lambda + friction impulses) at the optimum
  return status;
}

const VectorX& convex_regularizer(const SolverWorkspace& ws) noexcept { return ws.scratch->convex.R; }
const VectorX& convex_reference_velocity(const SolverWorkspace& ws) noexcept { return ws.scratch->convex.c_ref; }
const VectorX& convex_friction(const SolverWorkspace& ws) noexcept { return ws.scratch->convex.mu; }

}  // namespace sinew::contact
