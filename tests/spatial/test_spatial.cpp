// SPDX-License-Identifier: BSD-3-Clause
// Spatial algebra: group axioms, exp/log round trips (random and near-singular), every Jacobian
// against central finite differences, operator identities against their 6x6 matrix forms.
#include <gtest/gtest.h>

#include <unsupported/Eigen/MatrixFunctions>

#include <numbers>
#include <random>

#include "sinew/spatial/inertia.hpp"
#include "sinew/spatial/se3_lie.hpp"
#include "sinew/spatial/so3.hpp"

using namespace sinew;

namespace {
std::mt19937 rng(42);
Vector3 rand3(double s = 1.0) {
  std::uniform_real_distribution<double> u(-s, s);
  return {u(rng), u(rng), u(rng)};
}
Vector6 rand6(double s = 1.0) {
  Vector6 x;
  x << rand3(s), rand3(s);
  return x;
}
// Rotations at angle pi - eps and eps about random axes, the hard cases for log.
std::vector<Vector3> hard_rotation_vectors() {
  std::vector<Vector3> out;
  for (double t : {0.0, 1e-12, 1e-8, 1e-5, 1e-3, 0.5, 2.0, 3.0, std::numbers::pi - 1e-3, std::numbers::pi - 1e-6,
                   std::numbers::pi - 1e-9, std::numbers::pi})
    for (int k = 0; k < 5; ++k) out.push_back(t * rand3().normalized());
  return out;
}
}  // namespace

TEST(SO3, ExpLogRoundTrip) {
  for (const Vector3& w : hard_rotation_vectors()) {
    const Matrix3 R = exp3(w);
    EXPECT_LT((R.transpose() * R - Matrix3::Identity()).norm(), 1e-14);
    EXPECT_NEAR(R.determinant(), 1.0, 1e-14);
    EXPECT_LT((exp3(log3(R)) - R).norm(), 1e-12) << "theta = " << w.norm();
    if (w.norm() < std::numbers::pi - 1e-6) {
      EXPECT_LT((log3(R) - w).norm(), 1e-9) << "theta = " << w.norm();
    }
  }
}

TEST(SO3, LogAtPiGivesAngleAndAxis) {
  const Vector3 a = Vector3(1, -2, 0.5).normalized();
  const Vector3 w = log3(exp3(std::numbers::pi * a));
  EXPECT_NEAR(w.norm(), std::numbers::pi, 1e-12);
  EXPECT_NEAR(std::abs(w.normalized().dot(a)), 1.0, 1e-12);
}

TEST(SO3, HatVee) {
  const Vector3 a = rand3(), b = rand3();
  EXPECT_LT((hat(a) * b - a.cross(b)).norm(), 1e-15);
  EXPECT_LT((vee(hat(a)) - a).norm(), 1e-15);
}

TEST(SO3, JacobiansMatchFiniteDifferences) {
  const double h = 1e-6;
  for (int n = 0; n < 50; ++n) {
    const Vector3 w = rand3(3.0 / std::sqrt(3.0));
    Matrix3 Jr_fd, Jl_fd, Jlog_fd;
    const Matrix3 R = exp3(w);
    for (int k = 0; k < 3; ++k) {
      const Vector3 e = h * Vector3::Unit(k);
      // exp(w + dw) = exp(w) exp(Jr dw)  and  exp(Jl dw) exp(w)
      Jr_fd.col(k) = (log3(R.transpose() * exp3(w + e)) - log3(R.transpose() * exp3(w - e))) / (2 * h);
      Jl_fd.col(k) = (log3(exp3(w + e) * R.transpose()) - log3(exp3(w - e) * R.transpose())) / (2 * h);
      // log(R exp(dw)) = log R + Jlog dw
      Jlog_fd.col(k) = (log3(R * exp3(e)) - log3(R * exp3(-e))) / (2 * h);
    }
    EXPECT_LT((Jr3(w) - Jr_fd).norm(), 1e-8);
    EXPECT_LT((Jl3(w) - Jl_fd).norm(), 1e-8);
    EXPECT_LT((Jlog3(R) - Jlog_fd).norm(), 1e-7);
    EXPECT_LT((Jr3_inv(w) * Jr3(w) - Matrix3::Identity()).norm(), 1e-12);
    EXPECT_LT((Jexp3(w) - Jr3(w)).norm(), 0.0 + 1e-300);
  }
}

TEST(SO3, JacobiansNearIdentity) {
  for (double t : {0.0, 1e-10, 1e-6, 1e-4, 1e-3}) {
    const Vector3 w = t * Vector3(0.3, -0.4, 0.5).normalized();
    EXPECT_LT((Jr3_inv(w) * Jr3(w) - Matrix3::Identity()).norm(), 1e-12);
    // Jr = I - [w]/2 + [w]^2/6 + O(t^3)
    EXPECT_LT((Jr3(w) - (Matrix3::Identity() - 0.5 * hat(w) + hat(w) * hat(w) / 6.0)).norm(), t * t * t + 1e-15);
  }
}

TEST(SO3, QuaternionConversionsNameTheirOrder) {
  const Quaternion q = quat_exp(rand3());
  EXPECT_LT((from_xyzw(to_xyzw(q)).coeffs() - q.coeffs()).norm(), 1e-15);
  EXPECT_LT((from_wxyz(to_wxyz(q)).coeffs() - q.coeffs()).norm(), 1e-15);
  EXPECT_EQ(to_wxyz(q)[0], q.w());
  EXPECT_EQ(to_xyzw(q)[3], q.w());
  const Matrix3 R = matrix_from_quaternion(q);
  EXPECT_LT((quaternion_from_matrix(R).toRotationMatrix() - R).norm(), 1e-14);
  EXPECT_LT((quat_log(q) - log3(R)).norm(), 1e-12);
}

TEST(SO3, InterpolationIsGeodesic) {
  const Matrix3 R0 = exp3(rand3()), R1 = exp3(rand3());
  EXPECT_LT((interpolate(R0, R1, 0.0) - R0).norm(), 1e-12);
  EXPECT_LT((interpolate(R0, R1, 1.0) - R1).norm(), 1e-12);
  const Matrix3 Rm = interpolate(R0, R1, 0.5);
  // equal angles to both ends
  EXPECT_NEAR(log3(R0.transpose() * Rm).norm(), log3(Rm.transpose() * R1).norm(), 1e-12);
}

TEST(SE3, GroupAxioms) {
  for (int n = 0; n < 20; ++n) {
    const SE3 A = SE3::Random(rng), B = SE3::Random(rng), C = SE3::Random(rng);
    EXPECT_TRUE(((A * B) * C).isApprox(A * (B * C)));
    EXPECT_TRUE((A * SE3::Identity()).isApprox(A));
    EXPECT_TRUE((A * A.inverse()).isApprox(SE3::Identity()));
    EXPECT_TRUE(A.actInv(B).isApprox(A.inverse() * B));
    EXPECT_LT(((A * B).homogeneous() - A.homogeneous() * B.homogeneous()).norm(), 1e-13);
  }
}

TEST(SE3, ActionsMatchTheirMatrices) {
  const SE3 M = SE3::Random(rng);
  const Motion m(rand6());
  const Force f(rand6());
  EXPECT_LT((M.act(m).vector() - M.action_matrix() * m.vector()).norm(), 1e-13);
  EXPECT_LT((M.act(f).vector() - M.dual_action_matrix() * f.vector()).norm(), 1e-13);
  EXPECT_LT((M.actInv(m).vector() - M.action_matrix().inverse() * m.vector()).norm(), 1e-12);
  EXPECT_LT((M.actInv(f).vector() - M.dual_action_matrix().inverse() * f.vector()).norm(), 1e-12);
  EXPECT_LT((M.dual_action_matrix() - M.action_matrix().inverse().transpose()).norm(), 1e-12);
  // power is frame invariant
  EXPECT_NEAR(M.act(f).dot(M.act(m)), f.dot(m), 1e-12);
}

TEST(SE3, CrossProductsMatchMatricesAndDuality) {
  const Motion a(rand6()), b(rand6());
  const Force f(rand6());
  EXPECT_LT((a.cross(b).vector() - a.cross_matrix() * b.vector()).norm(), 1e-14);
  // a x* f = -(a x)^T f
  EXPECT_LT((a.cross(f).vector() + a.cross_matrix().transpose() * f.vector()).norm(), 1e-14);
  // adjoint is a Lie algebra morphism: M (a x b) = (M a) x (M b)
  const SE3 M = SE3::Random(rng);
  EXPECT_LT((M.act(a.cross(b)).vector() - M.act(a).cross(M.act(b)).vector()).norm(), 1e-12);
}

TEST(SE3, ExpLogRoundTrip) {
  for (const Vector3& w : hard_rotation_vectors()) {
    const Motion xi(rand3(2.0), w);
    const SE3 M = exp6(xi);
    EXPECT_TRUE(exp6(log6(M)).isApprox(M, 1e-10)) << "theta = " << w.norm();
    if (w.norm() < 3.0) {
      EXPECT_LT((log6(M).vector() - xi.vector()).norm(), 1e-9);
    }
  }
}

TEST(SE3, ExpMatchesMatrixExponential) {
  // independent reference: the 4x4 matrix exponential of the twist [[w], v; 0, 0]
  for (int n = 0; n < 20; ++n) {
    const Motion xi(rand3(2.0), rand3(2.0));
    Matrix4 X = Matrix4::Zero();
    X.topLeftCorner<3, 3>() = hat(xi.angular);
    X.topRightCorner<3, 1>() = xi.linear;
    const Matrix4 E = X.exp();
    EXPECT_LT((exp6(xi).homogeneous() - E).norm(), 1e-12);
    EXPECT_LT((exp3(xi.angular) - hat(xi.angular).exp()).norm(), 1e-12);
  }
}

TEST(SE3, JacobiansMatchFiniteDifferences) {
  const double h = 1e-6;
  for (int n = 0; n < 50; ++n) {
    const Motion xi(rand6(1.5));
    const SE3 M = exp6(xi);
    Matrix6 Jr_fd, Jl_fd, Jlog_fd;
    for (int k = 0; k < 6; ++k) {
      const Motion e(h * Vector6::Unit(k));
      Jr_fd.col(k) = (log6(M.actInv(exp6(xi + e))).vector() - log6(M.actInv(exp6(xi - e))).vector()) / (2 * h);
      Jl_fd.col(k) = (log6(exp6(xi + e) * M.inverse()).vector() - log6(exp6(xi - e) * M.inverse()).vector()) / (2 * h);
      Jlog_fd.col(k) = (log6(M * exp6(e)).vector() - log6(M * exp6(-e)).vector()) / (2 * h);
    }
    EXPECT_LT((Jr6(xi) - Jr_fd).norm(), 1e-7);
    EXPECT_LT((Jl6(xi) - Jl_fd).norm(), 1e-7);
    EXPECT_LT((Jlog6(M) - Jlog_fd).norm(), 1e-7);
    EXPECT_LT((Jr6_inv(xi) * Jr6(xi) - Matrix6::Identity()).norm(), 1e-11);
  }
}

TEST(SE3, JacobiansNearIdentity) {
  for (double t : {0.0, 1e-9, 1e-5, 1e-3, 2e-3}) {
    const Motion xi(Vector3(0.2, -0.1, 0.3), t * Vector3(0.3, -0.4, 0.5).normalized());
    const double h = 1e-6;
    const SE3 M = exp6(xi);
    Matrix6 Jr_fd;
    for (int k = 0; k < 6; ++k) {
      const Motion e(h * Vector6::Unit(k));
      Jr_fd.col(k) = (log6(M.actInv(exp6(xi + e))).vector() - log6(M.actInv(exp6(xi - e))).vector()) / (2 * h);
    }
    EXPECT_LT((Jr6(xi) - Jr_fd).norm(), 1e-7) << t;
  }
}

TEST(SE3, Interpolation) {
  const SE3 A = SE3::Random(rng), B = SE3::Random(rng);
  EXPECT_TRUE(interpolate(A, B, 0).isApprox(A, 1e-12));
  EXPECT_TRUE(interpolate(A, B, 1).isApprox(B, 1e-10));
}

TEST(Inertia, MatrixFormAndMomentum) {
  const Inertia I = Inertia::Random(rng);
  const Motion m(rand6());
  EXPECT_LT(((I * m).vector() - I.matrix() * m.vector()).norm(), 1e-13);
  EXPECT_TRUE(Inertia::FromMatrix(I.matrix()).isApprox(I));
  // positive definite, symmetric
  EXPECT_LT((I.matrix() - I.matrix().transpose()).norm(), 1e-14);
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Matrix6>(I.matrix()).eigenvalues().minCoeff(), 0.0);
  EXPECT_NEAR(I.kinetic_energy(m), 0.5 * m.vector().dot(I.matrix() * m.vector()), 1e-13);
}

TEST(Inertia, TransformAndSum) {
  const Inertia I1 = Inertia::Random(rng), I2 = Inertia::Random(rng);
  const SE3 M = SE3::Random(rng);
  // the 6x6 forms transform as X* I X^-1 and add
  const Matrix6 expected = M.dual_action_matrix() * I1.matrix() * M.inverse().action_matrix();
  EXPECT_LT((I1.transformed(M).matrix() - expected).norm(), 1e-12);
  EXPECT_LT(((I1 + I2).matrix() - (I1.matrix() + I2.matrix())).norm(), 1e-12);
  // point masses: inertia about the joint centre of mass
  const Inertia a(1.0, Vector3(1, 0, 0), Matrix3::Zero()), b(1.0, Vector3(-1, 0, 0), Matrix3::Zero());
  const Inertia s = a + b;
  EXPECT_NEAR(s.mass, 2.0, 1e-15);
  EXPECT_LT(s.lever.norm(), 1e-15);
  EXPECT_NEAR(s.inertia(1, 1), 2.0, 1e-15);
  EXPECT_NEAR(s.inertia(0, 0), 0.0, 1e-15);
}
