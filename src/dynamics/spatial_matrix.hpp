#pragma once
// 6x6 spatial-matrix kernels of the dynamics algorithms (internal header).
#include "sinew/spatial/se3.hpp"
#include "sinew/spatial/so3.hpp"

namespace sinew::detail {

inline Vector6 vec(const Motion& m) { return m.vector(); }
inline Vector6 vec(const Force& f) { return f.vector(); }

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
