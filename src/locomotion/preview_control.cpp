// SPDX-License-Identifier: BSD-3-Clause
// ZMP preview control of the cart-table model and the ZMP reference of a straight walk
// (locomotion/preview_control.hpp; Kajita et al., ICRA 2003).
#include "sinew/locomotion/preview_control.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "sinew/error.hpp"

namespace sinew::locomotion {

namespace {

using Matrix4 = Eigen::Matrix4d;
using Vector4 = Eigen::Vector4d;

[[noreturn]] void bad(const char* name, const char* range, double value) {
  std::ostringstream os;
  os << "preview control: " << name << " must be " << range << ", not " << value;
  throw ArgumentError(os.str());
}

void check_parameters(const PreviewParameters& p) {
  if (!(p.dt > 0) || !std::isfinite(p.dt)) bad("dt", "> 0 and finite (s)", p.dt);
  if (!(p.com_height > 0) || !std::isfinite(p.com_height)) bad("com_height", "> 0 and finite (m)", p.com_height);
  if (!(p.gravity > 0) || !std::isfinite(p.gravity)) bad("gravity", "> 0 and finite (m/s^2)", p.gravity);
  if (!(p.qe >= 0) || !std::isfinite(p.qe)) bad("qe", ">= 0 and finite", p.qe);
  if (!(p.r > 0) || !std::isfinite(p.r)) bad("r", "> 0 and finite", p.r);
  if (!(p.preview_time >= p.dt) || !std::isfinite(p.preview_time)) bad("preview_time", ">= dt and finite (s)", p.preview_time);
  if (!(p.preview_time / p.dt <= 1e5)) bad("preview_time / dt", "at most 100000 steps", p.preview_time / p.dt);
  if (!p.qx.allFinite()) throw ArgumentError("preview control: qx must be finite");
  const double scale = std::max(1.0, p.qx.cwiseAbs().maxCoeff());
  if (!(p.qx - p.qx.transpose()).isZero(1e-12 * scale))
    throw ArgumentError("preview control: qx must be symmetric positive semi-definite");
  if (Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(p.qx, Eigen::EigenvaluesOnly).eigenvalues().minCoeff() < -1e-12 * scale)
    throw ArgumentError("preview control: qx must be symmetric positive semi-definite");
}

// One step of the Riccati map: At' P At - At' P Bt (R + Bt' P Bt)^-1 Bt' P At + Q.
Matrix4 riccati_map(const PreviewGains& g, double r, const Matrix4& P) {
  const Vector4 pb = P * g.b;
  const Eigen::RowVector4d bpa = pb.transpose() * g.a;
  Matrix4 next = g.a.transpose() * P * g.a - bpa.transpose() * bpa / (r + g.b.dot(pb)) + g.q;
  return 0.5 * (next + next.transpose());
}

double relative_residual(const PreviewGains& g, double r, const Matrix4& P) {
  return (riccati_map(g, r, P) - P).cwiseAbs().maxCoeff() / std::max(P.cwiseAbs().maxCoeff(), 1e-300);
}

// The structure-preserving doubling algorithm (Chu, Fan, Lin, Wang 2004): with G = Bt R^-1 Bt',
//   W = I + G_k H_k,  A_{k+1} = A_k W^-1 A_k,  G_{k+1} = G_k + A_k W^-1 G_k A_k',
//   H_{k+1} = H_k + A_k' H_k W^-1 A_k
// H_k converges quadratically to the stabilising solution P.
int doubling(const PreviewGains& g, double r, Matrix4& H) {
  Matrix4 A = g.a, G = g.b * g.b.transpose() / r;
  H = g.q;
  for (int k = 1; k <= 100; ++k) {
    const Eigen::PartialPivLU<Matrix4> W(Matrix4::Identity() + G * H);
    const Matrix4 WA = W.solve(A), WG = W.solve(G);
    Matrix4 Hn = H + A.transpose() * H * WA;
    G = G + A * WG * A.transpose();
    A = A * WA;
    Hn = 0.5 * (Hn + Hn.transpose()), G = 0.5 * (G + G.transpose());
    const double change = (Hn - H).cwiseAbs().maxCoeff(), size = Hn.cwiseAbs().maxCoeff();
    H = Hn;
    if (!H.allFinite()) return -1;
    if (change <= 1e-15 * size) return k;
  }
  return 100;
}

}  // namespace

void cart_table(double dt, double com_height, double gravity, Eigen::Matrix3d& A, Eigen::Vector3d& B,
                Eigen::RowVector3d& C) noexcept {
  A << 1, dt, dt * dt / 2, 0, 1, dt, 0, 0, 1;
  B << dt * dt * dt / 6, dt * dt / 2, dt;
  C << 1, 0, -com_height / gravity;
}

PreviewGains preview_gains(const PreviewParameters& params) {
  check_parameters(params);
  Eigen::Matrix3d A;
  Eigen::Vector3d B;
  Eigen::RowVector3d C;
  cart_table(params.dt, params.com_height, params.gravity, A, B, C);
  PreviewGains g;
  g.a.setZero();
  g.a(0, 0) = 1;
  g.a.block<1, 3>(0, 1) = C * A;
  g.a.block<3, 3>(1, 1) = A;
  g.b << C.transpose().dot(B), B;
  g.q.setZero();
  g.q(0, 0) = params.qe;
  g.q.block<3, 3>(1, 1) = params.qx;
  const double r = params.r;

  Matrix4 P;
  const int doublings = doubling(g, r, P);
  if (doublings < 0) throw Error("preview control: the Riccati equation diverged (qe, qx, r out of scale?)");
  // Riccati iterations from the doubling's solution: each one contracts the error by about
  // rho(Ac)^2; they stop at the residual floor of the arithmetic.
  int polish = 0;
  double res = relative_residual(g, r, P);
  for (; polish < 50 && res > 1e-13; ++polish) {
    const Matrix4 next = riccati_map(g, r, P);
    const double next_res = relative_residual(g, r, next);
    if (!(next_res < res)) break;
    P = next, res = next_res;
  }
  g.p = P, g.residual = res, g.iterations = doublings + polish;
  if (!(res <= 1e-10) || !P.allFinite())
    throw Error("preview control: the Riccati equation did not converge (relative residual " + std::to_string(res) + ")");

  const Vector4 pb = P * g.b;
  const double m = r + g.b.dot(pb);
  const Eigen::RowVector4d K = pb.transpose() * g.a / m;
  g.gi = K[0];
  g.gx = K.tail<3>();
  const Matrix4 Ac = g.a - g.b * K;
  g.spectral_radius = Eigen::EigenSolver<Matrix4>(Ac, false).eigenvalues().cwiseAbs().maxCoeff();
  if (!(g.spectral_radius < 1.0))
    throw Error("preview control: the gains do not stabilise the cart-table loop (spectral radius " +
                std::to_string(g.spectral_radius) + "); qe must be > 0 or qx positive definite");

  // G_p(j) = -M^-1 Bt' (Ac')^(j-1) P It
  const int n = static_cast<int>(std::lround(params.preview_time / params.dt));
  g.gp.resize(n);
  Vector4 v = P.col(0);
  const Matrix4 Act = Ac.transpose();
  for (int j = 0; j < n; ++j) {
    g.gp[j] = -g.b.dot(v) / m;
    v = Act * v;
  }
  return g;
}

PreviewController::PreviewController(const PreviewParameters& params) { set_parameters(params); }

void PreviewController::set_parameters(const PreviewParameters& params) {
  PreviewGains g = preview_gains(params);  // throws before anything is changed
  params_ = params;
  gains_ = std::move(g);
  cart_table(params.dt, params.com_height, params.gravity, a_, b_, c_);
  gp_sum_ = gains_.gp.sum();
}

void PreviewController::reset(const Eigen::Vector2d& com) noexcept {
  State s = State::Zero();
  s.row(0) = com.transpose();
  reset_state(s);
}

void PreviewController::reset_state(const State& state) noexcept {
  x_ = state;
  error_sum_.setZero();
  p0_ = (c_ * x_).transpose();
}

Eigen::Vector2d PreviewController::step(const Eigen::Vector2d* ref, int count) noexcept {
  if (count < 1 || ref == nullptr) return Eigen::Vector2d::Zero();
  const Eigen::Vector2d p = (c_ * x_).transpose();
  error_sum_ += p - ref[0];
  // sum_j G_p(j) p_ref(k + j), the samples past the window held at the last one
  const int n = preview_steps(), last = count - 1;
  Eigen::Vector2d preview = Eigen::Vector2d::Zero();
  for (int j = 1; j <= n; ++j) preview += gains_.gp[j - 1] * ref[std::min(j, last)];
  // the law about p0: x -> x - p0 [1 0 0]', p_ref -> p_ref - p0
  const Eigen::Vector2d u =
      -gains_.gi * error_sum_ - (gains_.gx * x_).transpose() - preview + (gains_.gx[0] + gp_sum_) * p0_;
  x_ = a_ * x_ + b_ * u.transpose();
  return u;
}

ZmpReference walk_zmp_reference(const WalkParameters& w, double dt, int padding) {
  const auto walk_bad = [](const char* name, const char* range, double value) {
    std::ostringstream os;
    os << "zmp reference: " << name << " must be " << range << ", not " << value;
    throw ArgumentError(os.str());
  };
  if (!(dt > 0) || !std::isfinite(dt)) walk_bad("dt", "> 0 and finite (s)", dt);
  if (!(w.ssp >= dt) || !std::isfinite(w.ssp)) walk_bad("ssp", ">= dt and finite (s)", w.ssp);
  if (!(w.dsp >= 0) || !std::isfinite(w.dsp)) walk_bad("dsp", ">= 0 and finite (s)", w.dsp);
  if (w.steps < 1 || w.steps > 10000) walk_bad("steps", "in [1, 10000]", w.steps);
  if (!std::isfinite(w.stride) || std::abs(w.stride) > 10) walk_bad("stride", "in [-10, 10] (m)", w.stride);
  if (!(w.lateral >= 0) || !(w.lateral <= 10)) walk_bad("lateral", "in [0, 10] (m)", w.lateral);
  if (!(w.start_hold >= 0) || !std::isfinite(w.start_hold)) walk_bad("start_hold", ">= 0 and finite (s)", w.start_hold);
  if (!(w.end_hold >= 0) || !std::isfinite(w.end_hold)) walk_bad("end_hold", ">= 0 and finite (s)", w.end_hold);
  if (padding < 1) walk_bad("padding", ">= 1 (one preview step)", padding);

  // knots of the piecewise-linear reference: (time, point)
  struct Knot {
    double t;
    Eigen::Vector2d p;
  };
  std::vector<Knot> knots;
  double t = w.start_hold;
  knots.push_back({0.0, Eigen::Vector2d::Zero()});
  knots.push_back({t, Eigen::Vector2d::Zero()});
  for (int i = 1; i <= w.steps; ++i) {
    const Eigen::Vector2d foot((i - 1) * w.stride, i % 2 == 1 ? -w.lateral : w.lateral);
    knots.push_back({t += w.dsp, foot});
    knots.push_back({t += w.ssp, foot});
  }
  ZmpReference out;
  out.final_point = Eigen::Vector2d((w.steps - 1) * w.stride, 0.0);
  knots.push_back({t += w.dsp, out.final_point});
  knots.push_back({t += w.end_hold, out.final_point});
  const double ticks = std::round(t / dt) + 1;
  if (!(ticks + padding <= 1e7)) walk_bad("the walk's duration / dt", "at most 1e7 samples", ticks);
  out.ticks = static_cast<int>(ticks);
  out.samples.reserve(static_cast<std::size_t>(out.ticks + padding));
  std::size_t s = 0;
  for (int k = 0; k < out.ticks; ++k) {
    const double tk = k * dt;
    while (s + 2 < knots.size() && knots[s + 1].t <= tk) ++s;
    const Knot &a = knots[s], &b = knots[s + 1];
    const double f = b.t > a.t ? std::clamp((tk - a.t) / (b.t - a.t), 0.0, 1.0) : 1.0;
    out.samples.push_back(a.p + f * (b.p - a.p));
  }
  out.samples.insert(out.samples.end(), static_cast<std::size_t>(padding), out.samples.back());
  return out;
}

}  // namespace sinew::locomotion
