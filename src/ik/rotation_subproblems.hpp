// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Rotation building blocks of the closed-form 6R solvers (include/sinew/ik/analytic6r.hpp):
// Rodrigues' formula and the two one-angle subproblems (Paden 1986; Murray, Li, Sastry 1994, 3.2).
// Angles carry their cosine and sine, obtained algebraically where the subproblem gives them, so
// the solvers call atan2 once per output angle and never cos / sin.
#include <algorithm>
#include <cmath>

#include "sinew/spatial/fwd.hpp"

namespace sinew::ik_detail {

struct Angle {
  double t = 0, c = 1, s = 0;  ///< angle, cos, sin
  static Angle of(double t) { return {t, std::cos(t), std::sin(t)}; }
  Angle operator-() const { return {-t, c, -s}; }
  Angle operator+(const Angle& o) const { return {t + o.t, c * o.c - s * o.s, s * o.c + c * o.s}; }
};

/// Rot(w, a) v = cos a v + sin a (w x v) + (1 - cos a)(w . v) w   (w unit)
inline Vector3 rotate(const Vector3& w, const Angle& a, const Vector3& v) {
  return a.c * v + a.s * w.cross(v) + ((1 - a.c) * w.dot(v)) * w;
}

/// Rot(w, a) = cos a I + sin a [w]x + (1 - cos a) w w^T
inline Matrix3 rotation(const Vector3& w, const Angle& a) {
  const double c = a.c, s = a.s;
  Matrix3 R = ((1 - c) * w) * w.transpose();
  R.diagonal().array() += c;
  R(0, 1) -= s * w.z(); R(1, 0) += s * w.z();
  R(0, 2) += s * w.y(); R(2, 0) -= s * w.y();
  R(1, 2) -= s * w.x(); R(2, 1) += s * w.x();
  return R;
}

/// Subproblem 1: the angle a with Rot(w, a) p parallel to q in the plane normal to w.
/// False when p or q is (nearly) along w: every angle fits.
inline bool subproblem1(const Vector3& w, const Vector3& p, const Vector3& q, Angle& a) {
  const Vector3 pp = p - w.dot(p) * w, qq = q - w.dot(q) * w;
  const double n = pp.norm() * qq.norm();
  if (pp.norm() < 1e-9 || qq.norm() < 1e-9) return false;
  a.c = pp.dot(qq) / n;
  a.s = w.dot(pp.cross(qq)) / n;
  a.t = std::atan2(a.s, a.c);
  return true;
}

/// Roots a of  u . Rot(w, a) v = k, i.e. A cos a + B sin a = k' with
///   A = u.v - (u.w)(w.v),  B = u.(w x v),  k' = k - (u.w)(w.v).
/// Returns the number of roots written (0 or 2; a double root is written twice), or -1 when the
/// equation holds for every angle (A = B = k' = 0).
inline int dot_rotation_roots(const Vector3& u, const Vector3& w, const Vector3& v, double k, Angle a[2]) {
  const double uw_wv = u.dot(w) * w.dot(v);
  const double A = u.dot(v) - uw_wv, B = u.dot(w.cross(v)), kk = k - uw_wv;
  const double r = std::sqrt(A * A + B * B);  // A, B = O(1): no overflow
  if (r < 1e-10) return std::abs(kk) < 1e-9 ? -1 : 0;
  double c = kk / r;
  if (std::abs(c) > 1.0 + 1e-9) return 0;
  c = std::clamp(c, -1.0, 1.0);
  // a = phi +- g with cos phi = A / r, sin phi = B / r, cos g = c
  const Angle phi{std::atan2(B, A), A / r, B / r};
  const Angle g{std::acos(c), c, std::sqrt(1 - c * c)};
  a[0] = phi + g;
  a[1] = phi + (-g);
  return 2;
}

}  // namespace sinew::ik_detail
