// SPDX-License-Identifier: BSD-3-Clause
// SE(3) exponential, logarithm and Jacobians; equations in include/sinew/spatial/se3_lie.hpp.
#include "sinew/spatial/se3_lie.hpp"

#include <cmath>

#include "sinew/spatial/so3.hpp"

namespace sinew {

SE3 exp6(const Motion& xi) { return {exp3(xi.angular), Jl3(xi.angular) * xi.linear}; }

Motion log6(const SE3& M) {
  const Vector3 w = log3(M.rotation);
  return {Jl3_inv(w) * M.translation, w};
}

namespace {
// Barfoot's Q(v, w), the top-right block of the left Jacobian of SE(3).
Matrix3 barfoot_Q(const Vector3& v, const Vector3& w) {
  const double t = w.norm(), t2 = t * t;
  double c1, c2, c3;
  if (t < 1e-3) {
    c1 = 1.0 / 6.0 - t2 / 120.0 + t2 * t2 / 5040.0;
    c2 = 1.0 / 24.0 - t2 / 720.0 + t2 * t2 / 40320.0;
    c3 = 1.0 / 120.0 - t2 / 2520.0 + t2 * t2 / 120960.0;
  } else {
    const double s = std::sin(t), c = std::cos(t);
    c1 = (t - s) / (t2 * t);
    c2 = (t2 + 2.0 * c - 2.0) / (2.0 * t2 * t2);
    c3 = (2.0 * t - 3.0 * s + t * c) / (2.0 * t2 * t2 * t);
  }
  const Matrix3 V = hat(v), W = hat(w);
  const Matrix3 WV = W * V, VW = V * W, WVW = WV * W, WW = W * W;
  return 0.5 * V + c1 * (WV + VW + WVW) + c2 * (WW * V + VW * W - 3.0 * WVW) + c3 * (WVW * W + W * WVW);
}
}  // namespace

Matrix6 Jr6(const Motion& xi) {
  Matrix6 J = Matrix6::Zero();
  const Matrix3 A = Jr3(xi.angular);
  J.topLeftCorner<3, 3>() = A;
  J.bottomRightCorner<3, 3>() = A;
  J.topRightCorner<3, 3>() = barfoot_Q(-xi.linear, -xi.angular);
  return J;
}

Matrix6 Jr6_inv(const Motion& xi) {
  Matrix6 J = Matrix6::Zero();
  const Matrix3 Ai = Jr3_inv(xi.angular);
  J.topLeftCorner<3, 3>() = Ai;
  J.bottomRightCorner<3, 3>() = Ai;
  J.topRightCorner<3, 3>() = -Ai * barfoot_Q(-xi.linear, -xi.angular) * Ai;
  return J;
}

SE3 interpolate(const SE3& M0, const SE3& M1, double u) { return M0 * exp6(log6(M0.actInv(M1)) * u); }

}  // namespace sinew
