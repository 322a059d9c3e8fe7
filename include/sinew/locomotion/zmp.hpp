// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The zero-moment point (ZMP) and the support polygon.
//
// The ZMP p on the horizontal plane z = z0 is the point about which the contact wrench has no
// horizontal moment (Vukobratovic; Kajita et al., "Introduction to Humanoid Robotics", 3.3). With
// f the total contact force and n_G its moment about the centre of mass G (world axes),
//   f = dl/dt - m g,   n_G = dk_G/dt              (centroidal dynamics, dynamics/centroidal.hpp)
//   p_x = G_x - ((G_z - z0) f_x + n_G,y) / f_z,   p_y = G_y - ((G_z - z0) f_y - n_G,x) / f_z
// which for a point mass (n_G = 0) is the cart-table formula p = G - (G_z - z0) G'' / (G_z'' + g).
// From measured contact forces f_i at points r_i (the simulator's, or sole force-torque sensors
// resolved to points), p is the centre of pressure: the f_z-weighted mean of the r_i on the plane
// (exact when the contacts are on that plane; otherwise the moment formula about the points is used).
//
// The support polygon is the convex hull of the contact points (or sole corners) of the stance;
// its margin at p is the signed distance from p to its boundary, positive inside.
#include <array>

#include "sinew/model/configuration.hpp"
#include "sinew/model/data.hpp"
#include "sinew/model/model.hpp"

namespace sinew::locomotion {

/// ZMP on the plane z = z0 from the centre of mass G, the rate of the linear momentum dl and of
/// the angular momentum about G dk (world axes), the mass and gravity. False (p untouched) when the
/// vertical contact force f_z is below min_fz (the robot is not supported).
bool zmp_from_momentum_rate(const Vector3& com, const Vector3& dl, const Vector3& dk, double mass, const Vector3& gravity,
                            double z0, Vector3& p, double min_fz = 1.0) noexcept;

/// The exact multibody ZMP of the motion (q, v, a) of a floating-base model: the momentum rate
/// A_G a + Adot_G v (dynamics/centroidal.hpp) into zmp_from_momentum_rate with the model's gravity.
/// Uses data's centroidal fields. No allocation.
bool multibody_zmp(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v, ConstVectorRef a, double z0, Vector3& p,
                   double min_fz = 1.0) noexcept;

/// ZMP on z = z0 of point contact forces: forces[i] (world) applied at points[i] (world), n of them.
/// Moment of all forces about p set to zero horizontally:
///   p_x = sum(x_i f_iz - (z_i - z0) f_ix) / sum f_iz,  p_y = sum(y_i f_iz - (z_i - z0) f_iy) / sum f_iz
/// False when sum f_iz < min_fz.
bool zmp_from_contact_forces(const Vector3* points, const Vector3* forces, int n, double z0, Vector3& p,
                             double min_fz = 1.0) noexcept;

/// ZMP on z = z0 of contact wrenches [f; tau] given in world axes about world points (a sole's
/// force-torque sensor, or wbc::Controller::world_wrench about the sole frame's origin).
bool zmp_from_wrenches(const Vector3* origins, const Vector6* wrenches, int n, double z0, Vector3& p,
                       double min_fz = 1.0) noexcept;

/// A convex polygon in the x-y plane, counter-clockwise, at most kMaxVertices vertices; built
/// without allocation (control path).
class SupportPolygon {
 public:
  static constexpr int kMaxPoints = 64;
  static constexpr int kMaxVertices = kMaxPoints;
  SupportPolygon() = default;
  /// The convex hull of n points (Andrew's monotone chain); false when n > kMaxPoints (the
  /// polygon is then left empty). Collinear and repeated points are dropped.
  bool set_hull(const Eigen::Vector2d* points, int n) noexcept;
  /// Incremental form: clear(), add points or the four corners of rectangular soles of
  /// half-sides (hx, hy) at placement M (the corners of the sole's x-y rectangle, projected on
  /// the ground plane), then hull(). add_* return false when the point set is full.
  void clear() noexcept { npts_ = 0, n_ = 0; }
  bool add_point(const Eigen::Vector2d& p) noexcept;
  bool add_sole(const SE3& M, double hx, double hy) noexcept;
  void hull() noexcept;
  int size() const noexcept { return n_; }
  const Eigen::Vector2d& vertex(int i) const noexcept { return v_[static_cast<std::size_t>(i)]; }
  /// Signed distance from p to the boundary: positive inside, negative outside; -inf when empty.
  /// A polygon of one or two vertices (a point or a segment) has no inside: minus the distance.
  double margin(const Eigen::Vector2d& p) const noexcept;
  bool contains(const Eigen::Vector2d& p, double tolerance = 0.0) const noexcept { return margin(p) >= -tolerance; }
  /// The point of the polygon closest to p (p itself when inside).
  Eigen::Vector2d project(const Eigen::Vector2d& p) const noexcept;
  double area() const noexcept;

 private:
  std::array<Eigen::Vector2d, kMaxPoints> pts_{};
  std::array<Eigen::Vector2d, kMaxVertices + 1> v_{};
  int npts_ = 0, n_ = 0;
};

}  // namespace sinew::locomotion
