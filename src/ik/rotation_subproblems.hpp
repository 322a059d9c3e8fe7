#pragma once
// Rotation building blocks of the closed-form 6R solvers (include/sinew/ik/analytic6r.hpp):
// Rodrigues' formula and the two one-angle subproblems (Paden 1986; Murray, Li, Sastry 1994, 3.2).
#include <algorithm>
#include <cmath>

#include "sinew/spatial/fwd.hpp"

namespace sinew::ik_detail {

/// Rot(w, t) v = cos t v + sin t (w x v) + (1 - cos t)(w . v) w   (w unit)
inline Vector3 rotate(const Vector3& w, double t, const Vector3& v) {
  const double c = std::cos(t), s = std::sin(t);
  return c * v + s * w.cross(v) + ((1 - c) * w.dot(v)) * w;
}

/// Rot(w, t) = cos t I + sin t [w]x + (1 - cos t) w w^T
inline Matrix3 rotation(const Vector3& w, double t) {
  const double c = std::cos(t), s = std::sin(t);
  Matrix3 R = ((1 - c) * w) * w.transpose();
  R.diagonal().array() += c;
  R(0, 1) -= s * w.z(); R(1, 0) += s * w.z();
  R(0, 2) += s * w.y(); R(2, 0) -= s * w.y();
  R(1, 2) -= s * w.x(); R(2, 1) += s * w.x();
  return R;
}

/// Subproblem 1: the angle t with Rot(w, t) p parallel to q in the plane normal to w.
/// False when p or q is (nearly) along w: every t fits.
inline bool subproblem1(const Vector3& w, const Vector3& p, const Vector3& q, double& t) {
  const Vector3 pp = p - w.dot(p) * w, qq = q - w.dot(q) * w;
  if (pp.norm() < 1e-9 || qq.norm() < 1e-9) return false;
  t = std::atan2(w.dot(pp.cross(qq)), pp.dot(qq));
  return true;
}

/// Roots t of  u . Rot(w, t) v = k, i.e. a cos t + b sin t = k' with
///   a = u.v - (u.w)(w.v),  b = u.(w x v),  k' = k - (u.w)(w.v).
/// Returns the number of roots written to t (0 or 2; a double root is written twice), or -1
/// when the equation holds for every t (a = b = k' = 0).
inline int dot_rotation_roots(const Vector3& u, const Vector3& w, const Vector3& v, double k, double t[2]) {
  const double uw_wv = u.dot(w) * w.dot(v);
  const double a = u.dot(v) - uw_wv, b = u.dot(w.cross(v)), kk = k - uw_wv;
  const double r = std::hypot(a, b);
  if (r < 1e-10) return std::abs(kk) < 1e-9 ? -1 : 0;
  double c = kk / r;
  if (std::abs(c) > 1.0 + 1e-9) return 0;
  c = std::clamp(c, -1.0, 1.0);
  const double phi = std::atan2(b, a), g = std::acos(c);
  t[0] = phi + g;
  t[1] = phi - g;
  return 2;
}

}  // namespace sinew::ik_detail
