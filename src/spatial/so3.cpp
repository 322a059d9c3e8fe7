// SPDX-License-Identifier: BSD-3-Clause
// SO(3) exponential, logarithm and Jacobians; see include/sinew/spatial/so3.hpp for equations.
#include "sinew/spatial/so3.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

namespace sinew {

namespace {
// Coefficients a = sin(t)/t, b = (1 - cos t)/t^2, c = (t - sin t)/t^3, with Taylor series
// below the threshold where the closed forms lose digits to cancellation.
struct RodriguesCoefficients {
  double a, b, c;
  explicit RodriguesCoefficients(double t) {
    const double t2 = t * t;
    if (t < 1e-4) {
      a = 1.0 - t2 / 6.0 + t2 * t2 / 120.0;
      b = 0.5 - t2 / 24.0 + t2 * t2 / 720.0;
      c = 1.0 / 6.0 - t2 / 120.0 + t2 * t2 / 5040.0;
    } else {
      const double s = std::sin(t), co = std::cos(t);
      a = s / t;
      b = (1.0 - co) / t2;
      c = (t - s) / (t2 * t);
    }
  }
};
}  // namespace

Matrix3 exp3(const Vector3& w) {
  const RodriguesCoefficients k(w.norm());
  const Matrix3 W = hat(w);
  return Matrix3::Identity() + k.a * W + k.b * W * W;
}

Vector3 log3(const Matrix3& R, double& theta) {
  const double tr = R.trace();
  const Vector3 axis_sin = vee(R);  // = sin(theta) * axis
  const double s = axis_sin.norm();
  const double c = std::clamp(0.5 * (tr - 1.0), -1.0, 1.0);
  theta = std::atan2(s, c);
  if (c > -0.9) {
    // theta / sin(theta) is smooth away from pi; Taylor series near 0.
    const double k = theta < 1e-4 ? 1.0 + theta * theta / 6.0 : theta / s;
    return k * axis_sin;
  }
  // Near pi: (R + R^T)/2 = cos(t) I + (1 - cos t) a a^T. Read the axis off the largest diagonal
  // entry and fix its sign with the antisymmetric part, which is 2 sin(t) a.
  const Matrix3 B = 0.5 * (R + R.transpose()) - c * Matrix3::Identity();
  const double one_minus_c = 1.0 - c;
  int i = 0;
  B.diagonal().maxCoeff(&i);
  Vector3 a;
  a[i] = std::sqrt(std::max(B(i, i), 0.0) / one_minus_c);
  const int j = (i + 1) % 3, k = (i + 2) % 3;
  a[j] = B(i, j) / (one_minus_c * a[i]);
  a[k] = B(i, k) / (one_minus_c * a[i]);
  a.normalize();
  if (a.dot(axis_sin) < 0.0) a = -a;
  return theta * a;
}

Vector3 log3(const Matrix3& R) {
  double theta;
  return log3(R, theta);
}

Matrix3 Jr3(const Vector3& w) {
  const RodriguesCoefficients k(w.norm());
  const Matrix3 W = hat(w);
  return Matrix3::Identity() - k.b * W + k.c * W * W;
}

Matrix3 Jr3_inv(const Vector3& w) {
  // Jr^-1 = I + 1/2 [w] + (1/t^2 - cot(t/2) / (2t)) [w]^2; cot(t/2) stays finite up to 2 pi.
  const double t = w.norm();
  double d;
  if (t < 1e-4) {
    d = 1.0 / 12.0 + t * t / 720.0;
  } else {
    d = 1.0 / (t * t) - 0.5 / (t * std::tan(0.5 * t));
  }
  const Matrix3 W = hat(w);
  return Matrix3::Identity() + 0.5 * W + d * W * W;
}

Matrix3 orthonormalize(const Matrix3& R) {
  Eigen::JacobiSVD<Matrix3> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Matrix3 U = svd.matrixU();
  const Matrix3& V = svd.matrixV();
  if ((U * V.transpose()).determinant() < 0) U.col(2) = -U.col(2);
  return U * V.transpose();
}

Matrix3 interpolate(const Matrix3& R0, const Matrix3& R1, double u) {
  return R0 * exp3(u * log3(R0.transpose() * R1));
}

Quaternion quaternion_from_matrix(const Matrix3& R) {
  Quaternion q(R);
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  return q;
}

Quaternion quat_exp(const Vector3& w) {
  const double t = w.norm();
  const double h = 0.5 * t;
  const double k = t < 1e-4 ? 0.5 - t * t / 48.0 : std::sin(h) / t;
  return Quaternion(std::cos(h), k * w.x(), k * w.y(), k * w.z());
}

Vector3 quat_log(const Quaternion& q_in) {
  Quaternion q = q_in.normalized();
  if (q.w() < 0) q.coeffs() = -q.coeffs();  // shortest rotation
  const Vector3 v = q.vec();
  const double s = v.norm();
  const double t = 2.0 * std::atan2(s, q.w());
  const double k = s < 1e-8 ? 2.0 / q.w() : t / s;
  return k * v;
}

}  // namespace sinew
