// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// SO(3): hat / vee, exponential and logarithm, their right and left Jacobians, quaternions.
//
// exp(w) = I + sin(t)/t [w] + (1 - cos t)/t^2 [w]^2,  t = |w|          (Rodrigues)
// Right Jacobian: exp(w + dw) = exp(w) exp(Jr(w) dw);  left: exp(w + dw) = exp(Jl(w) dw) exp(w).
// Jr(w) = I - (1 - cos t)/t^2 [w] + (t - sin t)/t^3 [w]^2,   Jl(w) = Jr(-w) = Jr(w)^T.
// Jexp3 is Jr, Jlog3(R) is Jr(log R)^-1: log(R exp(dw)) = log(R) + Jlog3(R) dw.
// Reference: Sola, Deray, Atchuthan, "A micro Lie theory for state estimation in robotics",
// arXiv:1812.01537, 2018 (eqs. 143-146); Barfoot, "State Estimation for Robotics", 2017, 7.1.
//
// Quaternions are stored (x, y, z, w), as Eigen stores them and as sinew's q vectors hold them.
// Converters name their order: to_xyzw / from_xyzw, to_wxyz / from_wxyz (MuJoCo's order).
#include "sinew/spatial/fwd.hpp"

namespace sinew {

/// Skew-symmetric matrix [w] such that [w] x = w.cross(x).
inline Matrix3 hat(const Vector3& w) {
  Matrix3 S;
  S << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return S;
}
/// Inverse of hat for a skew-symmetric S (uses the antisymmetric part of any matrix).
inline Vector3 vee(const Matrix3& S) {
  return 0.5 * Vector3(S(2, 1) - S(1, 2), S(0, 2) - S(2, 0), S(1, 0) - S(0, 1));
}

Matrix3 exp3(const Vector3& w);
/// Rotation vector of R, with |log3(R)| in [0, pi]. Accurate near the identity and near pi.
Vector3 log3(const Matrix3& R);
/// Same as log3 and also returns the angle.
Vector3 log3(const Matrix3& R, double& theta);

Matrix3 Jr3(const Vector3& w);      ///< right Jacobian of exp3
Matrix3 Jr3_inv(const Vector3& w);  ///< its inverse (finite for |w| < 2 pi)
inline Matrix3 Jl3(const Vector3& w) { return Jr3(-w); }
inline Matrix3 Jl3_inv(const Vector3& w) { return Jr3_inv(-w); }
/// Jexp3(w) = Jr3(w): d exp3(w + dw) = exp3(w) exp3(Jexp3 dw).
inline Matrix3 Jexp3(const Vector3& w) { return Jr3(w); }
/// Jlog3(R) = Jr3(log3 R)^-1: log3(R exp3(dw)) = log3(R) + Jlog3(R) dw.
inline Matrix3 Jlog3(const Matrix3& R) { return Jr3_inv(log3(R)); }

/// Projects a near-rotation matrix on SO(3) (closest rotation in Frobenius norm).
Matrix3 orthonormalize(const Matrix3& R);

/// Geodesic interpolation R0 exp(u log(R0^T R1)), u in [0, 1].
Matrix3 interpolate(const Matrix3& R0, const Matrix3& R1, double u);

// ---- quaternions: named by their coefficient order --------------------------------------
inline Quaternion from_xyzw(const Vector4& c) { return Quaternion(c[3], c[0], c[1], c[2]); }
inline Quaternion from_wxyz(const Vector4& c) { return Quaternion(c[0], c[1], c[2], c[3]); }
inline Vector4 to_xyzw(const Quaternion& q) { return Vector4(q.x(), q.y(), q.z(), q.w()); }
inline Vector4 to_wxyz(const Quaternion& q) { return Vector4(q.w(), q.x(), q.y(), q.z()); }
/// Unit quaternion of a rotation matrix (w >= 0).
Quaternion quaternion_from_matrix(const Matrix3& R);
inline Matrix3 matrix_from_quaternion(const Quaternion& q) { return q.normalized().toRotationMatrix(); }
/// Quaternion exponential: exp of the rotation vector w as a unit quaternion.
Quaternion quat_exp(const Vector3& w);
/// Rotation vector of a unit quaternion (shortest rotation, angle in [0, pi]).
Vector3 quat_log(const Quaternion& q);

}  // namespace sinew
