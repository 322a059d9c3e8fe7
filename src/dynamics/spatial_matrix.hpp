// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// 6x6 spatial-matrix kernels of the dynamics algorithms (internal header).
#include "sinew/spatial/se3.hpp"
#include "sinew/spatial/so3.hpp"

namespace sinew::detail {

inline Vector6 vec(const Motion& m) { return m.vector(); }
inline Vector6 vec(const Force& f) { return f.vector(); }

/// Matrix of m -> m x* f for f = [f; n]: [[0, -[f]], [-[f], -[n]]] (skew-symmetric). Used by the
/// body factorisation B = 1/2 (V x* I - I V x + (I V) xbar) of the Coriolis matrix and its derivatives.
inline Matrix6 force_cross_bar(const Vector6& f) {
  Matrix6 X = Matrix6::Zero();
  const Matrix3 F = hat(Vector3(f.head<3>()));
  X.topRightCorner<3, 3>() = -F;
  X.bottomLeftCorner<3, 3>() = -F;
  X.bottomRightCorner<3, 3>() = -hat(Vector3(f.tail<3>()));
  return X;
}

/// Ip += X* Ia X^-1 for aMb = M with Ia in b (an articulated or composite inertia, 6x6 symmetric,
/// acting on [v; w]). With Rot = diag(R, R) and P = [p]: I' = Rot Ia Rot^T = [[A, B], [B^T, C]],
/// then the shift of the reference point gives [[A, B - A P], [., C + P (B - A P) - B^T P]].
inline void add_transformed_inertia(const SE3& M, const Matrix6& Ia, Matrix6& Ip) {
  const Matrix3& R = M.rotation;
  const Matrix3 P = hat(M.translation);
  const Matrix3 A = R * Ia.topLeftCorner<3, 3>() * R.transpose();
  const Matrix3 B = R * Ia.topRightCorner<3, 3>() * R.transpose();
  const Matrix3 C = R * Ia.bottomRightCorner<3, 3>() * R.transpose();
  const Matrix3 B2 = B - A * P;
  Ip.topLeftCorner<3, 3>() += A;
  Ip.topRightCorner<3, 3>() += B2;
  Ip.bottomLeftCorner<3, 3>() += B2.transpose();
  Ip.bottomRightCorner<3, 3>() += C + P * B2 - B.transpose() * P;
}

}  // namespace sinew::detail
