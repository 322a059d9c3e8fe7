// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Spatial motion (twist) and force (wrench) vectors, ordered [linear; angular].
//
// Motion m = [v; w]: velocity v of the point at the frame origin and angular velocity w.
// Force  f = [f; n]: force f and moment n about the frame origin.
// Cross products (Featherstone 2008, "Rigid Body Dynamics Algorithms", eqs. 2.31-2.33):
//   m1 x m2  = [w1 x v2 + v1 x w2;  w1 x w2]          (motion cross motion)
//   m  x* f  = [w x f;  w x n + v x f]                  (motion cross force, the dual)
#include "sinew/spatial/fwd.hpp"

namespace sinew {

struct Force;

struct Motion {
  Vector3 linear = Vector3::Zero();
  Vector3 angular = Vector3::Zero();

  Motion() = default;
  Motion(const Vector3& v, const Vector3& w) : linear(v), angular(w) {}
  explicit Motion(const Vector6& x) : linear(x.head<3>()), angular(x.tail<3>()) {}
  static Motion Zero() { return Motion(); }

  Vector6 vector() const {
    Vector6 x;
    x << linear, angular;
    return x;
  }
  Motion operator+(const Motion& o) const { return {linear + o.linear, angular + o.angular}; }
  Motion operator-(const Motion& o) const { return {linear - o.linear, angular - o.angular}; }
  Motion operator-() const { return {-linear, -angular}; }
  Motion operator*(double s) const { return {s * linear, s * angular}; }
  Motion& operator+=(const Motion& o) {
    linear += o.linear;
    angular += o.angular;
    return *this;
  }
  /// Motion cross motion, this x m.
  Motion cross(const Motion& m) const {
    return {angular.cross(m.linear) + linear.cross(m.angular), angular.cross(m.angular)};
  }
  /// Motion cross force, this x* f.
  inline Force cross(const Force& f) const;
  /// 6x6 matrix of (this x .) acting on motions.
  Matrix6 cross_matrix() const;
  bool isApprox(const Motion& o, double tol = 1e-12) const {
    return (vector() - o.vector()).norm() <= tol * (1.0 + vector().norm());
  }
};

struct Force {
  Vector3 linear = Vector3::Zero();   ///< force
  Vector3 angular = Vector3::Zero();  ///< moment about the frame origin

  Force() = default;
  Force(const Vector3& f, const Vector3& n) : linear(f), angular(n) {}
  explicit Force(const Vector6& x) : linear(x.head<3>()), angular(x.tail<3>()) {}
  static Force Zero() { return Force(); }

  Vector6 vector() const {
    Vector6 x;
    x << linear, angular;
    return x;
  }
  Force operator+(const Force& o) const { return {linear + o.linear, angular + o.angular}; }
  Force operator-(const Force& o) const { return {linear - o.linear, angular - o.angular}; }
  Force operator-() const { return {-linear, -angular}; }
  Force operator*(double s) const { return {s * linear, s * angular}; }
  Force& operator+=(const Force& o) {
    linear += o.linear;
    angular += o.angular;
    return *this;
  }
  /// Power pairing <m, f> = v.f + w.n.
  double dot(const Motion& m) const { return linear.dot(m.linear) + angular.dot(m.angular); }
};

inline Force Motion::cross(const Force& f) const {
  return {angular.cross(f.linear), angular.cross(f.angular) + linear.cross(f.linear)};
}

}  // namespace sinew
