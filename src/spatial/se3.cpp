// SPDX-License-Identifier: BSD-3-Clause
// Matrix forms of the spatial operators and the parallel-axis sum of inertias.
#include "sinew/spatial/inertia.hpp"
#include "sinew/spatial/so3.hpp"

namespace sinew {

Matrix6 Motion::cross_matrix() const {
  Matrix6 X = Matrix6::Zero();
  const Matrix3 W = hat(angular);
  X.topLeftCorner<3, 3>() = W;
  X.topRightCorner<3, 3>() = hat(linear);
  X.bottomRightCorner<3, 3>() = W;
  return X;
}

Matrix6 SE3::action_matrix() const {
  Matrix6 X = Matrix6::Zero();
  X.topLeftCorner<3, 3>() = rotation;
  X.topRightCorner<3, 3>() = hat(translation) * rotation;
  X.bottomRightCorner<3, 3>() = rotation;
  return X;
}

Matrix6 SE3::dual_action_matrix() const {
  Matrix6 X = Matrix6::Zero();
  X.topLeftCorner<3, 3>() = rotation;
  X.bottomLeftCorner<3, 3>() = hat(translation) * rotation;
  X.bottomRightCorner<3, 3>() = rotation;
  return X;
}

Inertia Inertia::operator+(const Inertia& o) const {
  const double m = mass + o.mass;
  if (m <= 0.0) return {0.0, Vector3::Zero(), inertia + o.inertia};
  const Vector3 c = (mass * lever + o.mass * o.lever) / m;
  // Parallel axis: Ic = sum_i Ii + m_i ([d_i]^T [d_i]),  d_i = c_i - c.
  const Matrix3 D1 = hat(lever - c), D2 = hat(o.lever - c);
  return {m, c, inertia + o.inertia - mass * D1 * D1 - o.mass * D2 * D2};
}

Matrix6 Inertia::matrix() const {
  Matrix6 M;
  const Matrix3 C = hat(lever);
  M.topLeftCorner<3, 3>() = mass * Matrix3::Identity();
  M.topRightCorner<3, 3>() = -mass * C;
  M.bottomLeftCorner<3, 3>() = mass * C;
  M.bottomRightCorner<3, 3>() = inertia - mass * C * C;
  return M;
}

Inertia Inertia::FromMatrix(const Matrix6& M) {
  const double m = M(0, 0);
  const Vector3 c = m > 0.0 ? Vector3(vee(M.bottomLeftCorner<3, 3>()) / m) : Vector3::Zero();
  const Matrix3 C = hat(c);
  return {m, c, M.bottomRightCorner<3, 3>() + m * C * C};
}

}  // namespace sinew
