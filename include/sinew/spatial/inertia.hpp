// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Spatial inertia of a rigid body: mass m, centre of mass c and rotational inertia Ic about c,
// all expressed in the body frame.
//
// I [v; w] = [m (v - c x w);  Ic w + c x f]        (f the linear part)       Featherstone 2008, 2.62
// 6x6 form [[m 1, -m [c]], [m [c], Ic - m [c][c]]]; sum by the parallel-axis theorem.
#include "sinew/spatial/se3.hpp"

namespace sinew {

struct Inertia {
  double mass = 0.0;
  Vector3 lever = Vector3::Zero();    ///< centre of mass c in the body frame
  Matrix3 inertia = Matrix3::Zero();  ///< rotational inertia about c, body axes

  Inertia() = default;
  Inertia(double m, const Vector3& c, const Matrix3& Ic) : mass(m), lever(c), inertia(Ic) {}
  static Inertia Zero() { return Inertia(); }
  /// Random physically valid inertia (positive mass, principal moments obeying the triangle inequality).
  template <class Rng>
  static Inertia Random(Rng& rng);

  /// Momentum of the body moving with the spatial velocity m (both in the body frame).
  Force operator*(const Motion& m) const {
    const Vector3 f = mass * (m.linear - lever.cross(m.angular));
    return {f, inertia * m.angular + lever.cross(f)};
  }
  /// Sum of two inertias expressed in the same frame.
  Inertia operator+(const Inertia& o) const;
  Inertia& operator+=(const Inertia& o) { return *this = *this + o; }
  /// The same inertia expressed in frame a, given aMb with this inertia in b.
  Inertia transformed(const SE3& aMb) const {
    return {mass, aMb.act(lever), aMb.rotation * inertia * aMb.rotation.transpose()};
  }
  Matrix6 matrix() const;
  static Inertia FromMatrix(const Matrix6& M);
  /// Kinetic energy 1/2 m^T I m.
  double kinetic_energy(const Motion& m) const { return 0.5 * (*this * m).dot(m); }
  bool isApprox(const Inertia& o, double tol = 1e-12) const { return (matrix() - o.matrix()).norm() <= tol * (1.0 + matrix().norm()); }
};

/// The same spatial inertia in the form the recursive algorithms sum and transform cheaply
/// (Featherstone 2008, eqs. 2.63 and 2.66): mass m, first moment h = m c and rotational inertia
/// I about the frame origin, I = Ic + m [c]^T [c]. Sums are element-wise; a change of frame is
///   h_a = R h + m p,   I_a = R I R^T - m [p][p] - [p][R h] - [R h][p]          (aMb = (R, p))
///   I [v; w] = [m v - h x w;  I w + h x v]
struct OriginInertia {
  double mass = 0.0;
  Vector3 h = Vector3::Zero();
  Matrix3 I = Matrix3::Zero();

  OriginInertia() = default;
  explicit OriginInertia(const Inertia& Y)
      : mass(Y.mass), h(Y.mass * Y.lever), I(Y.inertia + Y.mass * (Y.lever.squaredNorm() * Matrix3::Identity() - Y.lever * Y.lever.transpose())) {}
  Force operator*(const Motion& m) const { return {mass * m.linear - h.cross(m.angular), I * m.angular + h.cross(m.linear)}; }
  OriginInertia& operator+=(const OriginInertia& o) {
    mass += o.mass;
    h += o.h;
    I += o.I;
    return *this;
  }
  /// This inertia (given in frame b) expressed in frame a.
  OriginInertia transformed(const SE3& aMb) const {
    OriginInertia out;
    const Vector3& p = aMb.translation;
    const Vector3 Rh = aMb.rotation * h;
    out.mass = mass;
    out.h = Rh + mass * p;
    out.I.noalias() = aMb.rotation * I * aMb.rotation.transpose();
    const Matrix3 pRh = p * Rh.transpose();
    out.I -= mass * (p * p.transpose()) + pRh + pRh.transpose();
    out.I.diagonal().array() += mass * p.squaredNorm() + 2.0 * p.dot(Rh);
    return out;
  }
  /// 6x6 matrix [[m 1, -[h]], [[h], I]] acting on [v; w].
  Matrix6 matrix() const {
    Matrix6 M;
    const Matrix3 H = (Matrix3() << 0, -h.z(), h.y(), h.z(), 0, -h.x(), -h.y(), h.x(), 0).finished();
    M.topLeftCorner<3, 3>() = mass * Matrix3::Identity();
    M.topRightCorner<3, 3>() = -H;
    M.bottomLeftCorner<3, 3>() = H;
    M.bottomRightCorner<3, 3>() = I;
    return M;
  }
  Inertia inertia() const {
    if (mass <= 0.0) return {0.0, Vector3::Zero(), I};
    const Vector3 c = h / mass;
    return {mass, c, I - mass * (c.squaredNorm() * Matrix3::Identity() - c * c.transpose())};
  }
};

template <class Rng>
Inertia Inertia::Random(Rng& rng) {
  std::uniform_real_distribution<double> u(0.1, 1.0);
  std::uniform_real_distribution<double> s(-1.0, 1.0);
  const double a = u(rng), b = u(rng), c = u(rng);  // second moments of the mass distribution
  const Vector3 d(b + c, a + c, a + b);             // principal moments: triangle inequality holds
  const Matrix3 R = SE3::Random(rng).rotation;
  return {u(rng) * 5.0, Vector3(s(rng), s(rng), s(rng)), R * d.asDiagonal() * R.transpose()};
}

}  // namespace sinew
