// SPDX-License-Identifier: BSD-3-Clause
// ZMP preview control (locomotion/preview_control.hpp): the acceptance walk of issue 16 (T = 5 ms,
// z_c = 0.814 m, Q_e = 1, Q_x = 0, R = 1e-6, 1.6 s preview, five 0.3 m steps), the effect of the
// preview length, the decay of the preview gains, recomputation for another period; the Riccati
// solution and the gains checked against computations written here (the DARE residual, the
// closed-loop spectrum, a plain Riccati fixed-point iteration, the finite-horizon LQ as one least
// squares); the preview window, the start away from the origin, no allocation per tick, bad input.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <cmath>
#include <functional>
#include <limits>

#include "alloc_counter.hpp"
#include "sinew/error.hpp"
#include "sinew/locomotion/preview_control.hpp"

namespace sinew::locomotion {
namespace {

using Vector2 = Eigen::Vector2d;
using Matrix4 = Eigen::Matrix4d;
using Vector4 = Eigen::Vector4d;

PreviewParameters acceptance() {
  PreviewParameters p;
  p.dt = 0.005, p.com_height = 0.814, p.gravity = 9.81, p.qe = 1.0, p.qx.setZero(), p.r = 1e-6, p.preview_time = 1.6;
  return p;
}

struct Walk {
  double max_zmp_error = 0, final_zmp_error = 0, final_com_error = 0, final_com_velocity_error = 0;
  int ticks = 0;
};

// The walk of the issue (SSP 1.0 s, DSP 0.2 s, stride 0.3 m, 5 steps, feet at +-0.1 m) from rest.
Walk walk(const PreviewParameters& p) {
  PreviewController c(p);
  const ZmpReference ref = walk_zmp_reference(WalkParameters{}, p.dt, c.preview_steps());
  c.reset(Vector2::Zero());
  Walk w;
  w.ticks = ref.ticks;
  for (int k = 0; k < ref.ticks; ++k) {
    w.max_zmp_error = std::max(w.max_zmp_error, (c.zmp() - ref.samples[k]).norm());
    c.step(&ref.samples[k], static_cast<int>(ref.samples.size()) - k);
  }
  w.final_zmp_error = (c.zmp() - ref.final_point).norm();
  w.final_com_error = (c.com() - ref.final_point).norm();
  w.final_com_velocity_error = c.com_velocity().norm();
  return w;
}

TEST(PreviewControl, AcceptanceWalkTracksTheZmpAndEndsAtRest) {
  const PreviewController c(acceptance());
  EXPECT_EQ(c.preview_steps(), 320);
  const Walk w = walk(acceptance());
  EXPECT_GT(w.ticks, 1000);
  EXPECT_LT(w.max_zmp_error, 0.1);
  EXPECT_GT(w.max_zmp_error, 0.0);
  EXPECT_LT(w.final_zmp_error, 1e-2);
  EXPECT_LT(w.final_com_error, 1e-2);
  EXPECT_LT(w.final_com_velocity_error, 1e-2);
}

TEST(PreviewControl, AShorterPreviewTracksWorse) {
  PreviewParameters shorter = acceptance();
  shorter.preview_time = 0.8;
  EXPECT_EQ(PreviewController(shorter).preview_steps(), 160);
  EXPECT_GT(walk(shorter).max_zmp_error, walk(acceptance()).max_zmp_error);
}

TEST(PreviewControl, PreviewGainsDecay) {
  PreviewParameters longer = acceptance();
  longer.preview_time = 2.5;
  const PreviewGains g = preview_gains(longer), g16 = preview_gains(acceptance());
  ASSERT_EQ(g.gp.size(), 500);
  EXPECT_NEAR(g.gp[0], -g.gi, 1e-12 * std::abs(g.gi));                // G_p(1) = -G_i
  EXPECT_LT(std::abs(g.gp[399]), 0.01 * std::abs(g.gp[0]));           // j T = 2 s
  EXPECT_GT(std::abs(g.gp[39]), 0.01 * std::abs(g.gp[0]));            // j T = 0.2 s: not yet
  // the horizon only truncates the sequence
  EXPECT_LT((g.gp.head(320) - g16.gp).cwiseAbs().maxCoeff(), 1e-9 * std::abs(g.gp[0]));
}

TEST(PreviewControl, AnotherPeriodRecomputesTheGains) {
  PreviewController c(acceptance());
  const PreviewGains g5 = c.gains();
  PreviewParameters p = acceptance();
  p.dt = 0.01;
  c.set_parameters(p);
  EXPECT_EQ(c.preview_steps(), 160);
  EXPECT_GT(std::abs(c.gains().gi - g5.gi), 1e-3 * std::abs(g5.gi));
  EXPECT_GT((c.gains().gx - g5.gx).norm(), 1e-3 * g5.gx.norm());
  EXPECT_LT(walk(p).max_zmp_error, 0.1);
  p.com_height = 0.6;  // and another height
  c.set_parameters(p);
  EXPECT_EQ(c.preview_steps(), 160);
  EXPECT_NE(c.gains().gi, preview_gains(acceptance()).gi);
}

// ---- independent checks of P and of the gains ----

struct Augmented {
  Matrix4 A, Q;
  Vector4 B;
};
Augmented augmented(const PreviewParameters& p) {  // the cart-table model, written out again
  const double T = p.dt;
  Eigen::Matrix3d a;
  a << 1, T, T * T / 2, 0, 1, T, 0, 0, 1;
  const Eigen::Vector3d b(T * T * T / 6, T * T / 2, T);
  const Eigen::RowVector3d c(1, 0, -p.com_height / p.gravity);
  Augmented s;
  s.A.setZero(), s.Q.setZero();
  s.A(0, 0) = 1, s.A.block<1, 3>(0, 1) = c * a, s.A.block<3, 3>(1, 1) = a;
  s.B << c.transpose().dot(b), b;
  s.Q(0, 0) = p.qe, s.Q.block<3, 3>(1, 1) = p.qx;
  return s;
}
Matrix4 riccati_step(const Augmented& s, double r, const Matrix4& P) {
  const Matrix4 PA = P * s.A;
  const Eigen::RowVector4d BPA = s.B.transpose() * PA;
  return s.A.transpose() * PA - BPA.transpose() * BPA / (r + s.B.dot(P * s.B)) + s.Q;
}

std::vector<PreviewParameters> cases() {
  PreviewParameters other = acceptance();
  other.dt = 0.01, other.qx = 0.1 * Eigen::Matrix3d::Identity(), other.r = 1e-5, other.com_height = 0.6;
  return {acceptance(), other};
}

TEST(PreviewControl, RiccatiSolutionSatisfiesTheDareAndStabilises) {
  for (const PreviewParameters& p : cases()) {
    const PreviewGains g = preview_gains(p);
    const Augmented s = augmented(p);
    const double residual = (riccati_step(s, p.r, g.p) - g.p).norm() / g.p.norm();
    EXPECT_LT(residual, 1e-9) << "dt " << p.dt;
    const Eigen::RowVector4d K = s.B.transpose() * g.p * s.A / (p.r + s.B.dot(g.p * s.B));
    EXPECT_NEAR(K[0], g.gi, 1e-9 * std::abs(g.gi));
    EXPECT_LT((K.tail<3>() - g.gx).norm(), 1e-9 * g.gx.norm());
    const double rho = Eigen::EigenSolver<Matrix4>(s.A - s.B * K, false).eigenvalues().cwiseAbs().maxCoeff();
    EXPECT_LT(rho, 1.0);
    EXPECT_NEAR(rho, g.spectral_radius, 1e-9);
    // P is the stabilising solution: symmetric and positive semi-definite
    EXPECT_LT((g.p - g.p.transpose()).norm(), 1e-12 * g.p.norm());
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Matrix4>(g.p).eigenvalues().minCoeff(), -1e-9 * g.p.norm());
  }
}

TEST(PreviewControl, GainsMatchAPlainRiccatiIteration) {
  for (const PreviewParameters& p : cases()) {
    const Augmented s = augmented(p);
    Matrix4 P = s.Q;  // the Riccati difference equation run backwards from the stage cost
    for (int k = 0; k < 2000000; ++k) {
      const Matrix4 next = riccati_step(s, p.r, P);
      const double change = (next - P).norm();
      P = next;
      if (change <= 1e-15 * P.norm()) break;
    }
    const PreviewGains g = preview_gains(p);
    EXPECT_LT((P - g.p).norm(), 1e-8 * P.norm()) << "dt " << p.dt;
  }
}

// The finite-horizon LQ with the terminal cost z_H' P z_H and one unit step of the reference at
// tick j, z(k+1) = A z(k) + B du(k) - I_t [k + 1 == j], is the infinite-horizon problem; its first
// input, found as one least squares over du(0..H-1), must be du(0) = -G_p(j).
TEST(PreviewControl, PreviewGainsMatchTheFiniteHorizonLeastSquares) {
  for (const PreviewParameters& p : cases()) {
    const PreviewGains g = preview_gains(p);
    const Augmented s = augmented(p);
    const int H = 30;
    const Matrix4 Wq = Eigen::SelfAdjointEigenSolver<Matrix4>(s.Q).operatorSqrt();
    const Matrix4 Wp = Eigen::SelfAdjointEigenSolver<Matrix4>(g.p).operatorSqrt();
    for (int j = 1; j <= 20; ++j) {
      // rows: sqrt(W_k) z_k for k = 1..H (z_k = S_k du + d_k), then sqrt(R) du
      Eigen::MatrixXd M = Eigen::MatrixXd::Zero(4 * H + H, H);
      Eigen::VectorXd rhs = Eigen::VectorXd::Zero(4 * H + H);
      Eigen::MatrixXd S = Eigen::MatrixXd::Zero(4, H);
      Vector4 d = Vector4::Zero();
      for (int k = 1; k <= H; ++k) {
        S = s.A * S;
        S.col(k - 1) += s.B;
        d = s.A * d;
        if (k == j) d -= Vector4::UnitX();
        const Matrix4& W = k < H ? Wq : Wp;
        M.block(4 * (k - 1), 0, 4, H) = W * S;
        rhs.segment<4>(4 * (k - 1)) = -W * d;
      }
      M.bottomRows(H).diagonal().setConstant(std::sqrt(p.r));
      const Eigen::VectorXd du = M.colPivHouseholderQr().solve(rhs);
      EXPECT_NEAR(du[0], -g.gp[j - 1], 1e-6 * std::abs(g.gp[0])) << "dt " << p.dt << " j " << j;
    }
  }
}

// ---- the per-tick call ----

TEST(PreviewControl, ShortWindowIsPaddedWithItsLastSample) {
  PreviewController a(acceptance()), b(acceptance());
  a.reset(Vector2::Zero()), b.reset(Vector2::Zero());
  const int n = a.preview_steps();
  std::vector<Vector2> shortw{{0, 0}, {0.01, 0}, {0.02, -0.01}, {0.05, -0.05}};
  std::vector<Vector2> full(static_cast<std::size_t>(n + 1), shortw.back());
  std::copy(shortw.begin(), shortw.end(), full.begin());
  for (int k = 0; k < 50; ++k) {
    const Vector2 ua = a.step(shortw.data(), static_cast<int>(shortw.size()));
    const Vector2 ub = b.step(full.data(), static_cast<int>(full.size()));
    EXPECT_EQ(ua, ub);
  }
  EXPECT_EQ(a.state(), b.state());
  EXPECT_GT(a.com_velocity().norm(), 0.0);  // the future reference moved it
}

TEST(PreviewControl, AtRestAwayFromTheOriginStaysAtRest) {
  PreviewController c(acceptance());
  const Vector2 at(0.6, -0.1);
  c.reset(at);
  for (int k = 0; k < 500; ++k) {
    const Vector2 u = c.step(&at, 1);
    ASSERT_LT(u.norm(), 1e-9);
  }
  EXPECT_LT((c.com() - at).norm(), 1e-12);
  EXPECT_LT((c.zmp() - at).norm(), 1e-12);
}

TEST(PreviewControl, StepDoesNotAllocate) {
  PreviewController c(acceptance());
  const ZmpReference ref = walk_zmp_reference(WalkParameters{}, 0.005, c.preview_steps());
  const int count = static_cast<int>(ref.samples.size());
  test::Counter counter;
  c.reset(Vector2::Zero());
  for (int k = 0; k < 300; ++k) c.step(&ref.samples[k], count - k);
  EXPECT_EQ(counter.count(), 0);
  EXPECT_GT(c.com().norm(), 0.0);
}

TEST(PreviewControl, WalkReferenceShape) {
  const WalkParameters w;
  const double dt = 0.005;
  const ZmpReference r = walk_zmp_reference(w, dt, 320);
  const double total = w.start_hold + w.steps * (w.dsp + w.ssp) + w.dsp + w.end_hold;
  EXPECT_EQ(r.ticks, static_cast<int>(std::lround(total / dt)) + 1);
  ASSERT_EQ(r.samples.size(), static_cast<std::size_t>(r.ticks + 320));
  EXPECT_EQ(r.final_point, Vector2(1.2, 0.0));
  EXPECT_EQ(r.samples.back(), r.final_point);
  EXPECT_EQ(r.samples[r.ticks - 1], r.final_point);
  const auto at = [&](double t) { return r.samples[static_cast<std::size_t>(std::lround(t / dt))]; };
  EXPECT_EQ(at(1.5), Vector2(0, 0));                            // standing centred
  EXPECT_NEAR((at(2.1) - Vector2(0, -0.05)).norm(), 0, 1e-12);  // half way to the right foot
  EXPECT_EQ(at(2.7), Vector2(0, -0.1));                         // first single support, right foot
  EXPECT_EQ(at(3.9), Vector2(0.3, 0.1));                        // second, left foot 0.3 m ahead
  EXPECT_EQ(at(7.5), Vector2(1.2, -0.1));                       // fifth
  EXPECT_NEAR((at(8.1) - Vector2(1.2, -0.05)).norm(), 0, 1e-12);  // half way to the centre
}

// ---- bad input: one line naming the parameter and its range ----

void expect_argument_error(const std::function<void()>& f, const std::string& name) {
  try {
    f();
    ADD_FAILURE() << "no error for " << name;
  } catch (const ArgumentError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(name + " must be"), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
}

TEST(PreviewControl, BadParametersAreArgumentErrors) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const std::vector<std::pair<std::function<void(PreviewParameters&)>, std::string>> rows = {
      {[](PreviewParameters& p) { p.com_height = 0; }, "com_height"},
      {[](PreviewParameters& p) { p.com_height = -0.8; }, "com_height"},
      {[&](PreviewParameters& p) { p.com_height = nan; }, "com_height"},
      {[](PreviewParameters& p) { p.dt = 0; }, "dt"},
      {[](PreviewParameters& p) { p.dt = -0.005; }, "dt"},
      {[&](PreviewParameters& p) { p.dt = nan; }, "dt"},
      {[&](PreviewParameters& p) { p.dt = inf; }, "dt"},
      {[](PreviewParameters& p) { p.r = 0; }, "r"},
      {[](PreviewParameters& p) { p.r = -1e-6; }, "r"},
      {[](PreviewParameters& p) { p.qe = -1; }, "qe"},
      {[](PreviewParameters& p) { p.preview_time = 0.004; }, "preview_time"},
      {[&](PreviewParameters& p) { p.preview_time = nan; }, "preview_time"},
      {[](PreviewParameters& p) { p.gravity = 0; }, "gravity"},
      {[](PreviewParameters& p) { p.qx = -Eigen::Matrix3d::Identity(); }, "qx"},
      {[](PreviewParameters& p) { p.qx(0, 1) = 1; }, "qx"},
  };
  for (const auto& [mutate, name] : rows) {
    PreviewParameters p = acceptance();
    mutate(p);
    expect_argument_error([&] { preview_gains(p); }, name);
    PreviewController c(acceptance());
    expect_argument_error([&] { c.set_parameters(p); }, name);
    EXPECT_EQ(c.parameters().dt, 0.005);  // unchanged by the failed call
    EXPECT_EQ(c.preview_steps(), 320);
  }
  // nothing weighs the tracking error: no stabilising gains
  PreviewParameters p = acceptance();
  p.qe = 0;
  EXPECT_THROW(preview_gains(p), Error);
}

TEST(PreviewControl, BadWalksAreArgumentErrors) {
  const std::vector<std::pair<std::function<void(WalkParameters&, double&, int&)>, std::string>> rows = {
      {[](WalkParameters&, double& dt, int&) { dt = 0; }, "dt"},
      {[](WalkParameters& w, double&, int&) { w.ssp = 0.001; }, "ssp"},
      {[](WalkParameters& w, double&, int&) { w.dsp = -0.1; }, "dsp"},
      {[](WalkParameters& w, double&, int&) { w.steps = 0; }, "steps"},
      {[](WalkParameters& w, double&, int&) { w.lateral = -0.1; }, "lateral"},
      {[](WalkParameters& w, double&, int&) { w.stride = std::numeric_limits<double>::infinity(); }, "stride"},
      {[](WalkParameters& w, double&, int&) { w.end_hold = -1; }, "end_hold"},
      {[](WalkParameters&, double&, int& n) { n = 0; }, "padding"},
  };
  for (const auto& [mutate, name] : rows) {
    WalkParameters w;
    double dt = 0.005;
    int n = 320;
    mutate(w, dt, n);
    expect_argument_error([&] { walk_zmp_reference(w, dt, n); }, name);
  }
}

}  // namespace
}  // namespace sinew::locomotion
