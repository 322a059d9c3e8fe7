// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Rigid transforms SE(3), acting on points, motions and forces.
//
// aMb = (R, p) maps coordinates in frame b to frame a: x_a = R x_b + p.
// Motion action (adjoint):  aMb.act([v; w]) = [R v + p x R w;  R w]
// Force action (dual):      aMb.act([f; n]) = [R f;  R n + p x R f]
// Reference: Featherstone 2008, section 2.8; Murray, Li, Sastry 1994, section 2.4.
#include <random>

#include "sinew/spatial/motion.hpp"

namespace sinew {

struct SE3 {
  Matrix3 rotation = Matrix3::Identity();
  Vector3 translation = Vector3::Zero();

  SE3() = default;
  SE3(const Matrix3& R, const Vector3& p) : rotation(R), translation(p) {}
  explicit SE3(const Matrix4& H) : rotation(H.topLeftCorner<3, 3>()), translation(H.topRightCorner<3, 1>()) {}
  static SE3 Identity() { return SE3(); }
  /// Uniformly random rotation, translation uniform in [-1, 1]^3, from a std random engine.
  template <class Rng>
  static SE3 Random(Rng& rng);

  SE3 operator*(const SE3& o) const { return {rotation * o.rotation, rotation * o.translation + translation}; }
  SE3 inverse() const { return {rotation.transpose(), -(rotation.transpose() * translation)}; }
  /// this^-1 * o without forming the inverse.
  SE3 actInv(const SE3& o) const {
    return {rotation.transpose() * o.rotation, rotation.transpose() * (o.translation - translation)};
  }
  Vector3 act(const Vector3& x) const { return rotation * x + translation; }
  Vector3 actInv(const Vector3& x) const { return rotation.transpose() * (x - translation); }

  Motion act(const Motion& m) const {
    const Vector3 w = rotation * m.angular;
    return {rotation * m.linear + translation.cross(w), w};
  }
  Motion actInv(const Motion& m) const {
    return {rotation.transpose() * (m.linear - translation.cross(m.angular)), rotation.transpose() * m.angular};
  }
  Force act(const Force& f) const {
    const Vector3 fa = rotation * f.linear;
    return {fa, rotation * f.angular + translation.cross(fa)};
  }
  Force actInv(const Force& f) const {
    return {rotation.transpose() * f.linear, rotation.transpose() * (f.angular - translation.cross(f.linear))};
  }

  Matrix4 homogeneous() const {
    Matrix4 H = Matrix4::Identity();
    H.topLeftCorner<3, 3>() = rotation;
    H.topRightCorner<3, 1>() = translation;
    return H;
  }
  /// 6x6 adjoint Ad such that act(m).vector() == Ad * m.vector().
  Matrix6 action_matrix() const;
  /// 6x6 dual adjoint such that act(f).vector() == Ad* f.vector(); equals Ad^-T.
  Matrix6 dual_action_matrix() const;

  bool isApprox(const SE3& o, double tol = 1e-12) const {
    return (rotation - o.rotation).norm() <= tol && (translation - o.translation).norm() <= tol * (1.0 + translation.norm());
  }
};

template <class Rng>
SE3 SE3::Random(Rng& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::normal_distribution<double> g(0.0, 1.0);
  Eigen::Quaterniond quat(g(rng), g(rng), g(rng), g(rng));
  quat.normalize();
  return {quat.toRotationMatrix(), Vector3(u(rng), u(rng), u(rng))};
}

}  // namespace sinew
