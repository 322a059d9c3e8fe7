// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Friction cones of a point contact and the contact wrench cone of a rectangular surface contact.
// Forces are in the contact frame (normal, t1, t2): f = (f_n, f_t1, f_t2) (contact/types.hpp).
//
// Exact (Coulomb) cone  K = { f : ||(f_t1, f_t2)|| <= mu f_n }.
// Pyramid of k facets (k = 4, 8, 16): k generators g_i = (1, m cos th_i, m sin th_i), th_i = 2 pi i / k
// + phase; its cross-section at f_n = 1 is a regular k-gon of circumradius m and inradius
// m cos(pi / k). Two fits:
//   Inscribed      generators on the cone (m = mu, phase 0: edges along +-t1, +-t2, MuJoCo's
//                  pyramidal cone for k = 4). Inside K; the friction it guarantees in every
//                  direction is mu cos(pi / k): mu / sqrt 2 (4), 0.924 mu (8), 0.981 mu (16).
//   Circumscribed  facets tangent to the cone (m = mu / cos(pi / k), phase pi / k: for k = 4 the
//                  "friction box" |f_t1|, |f_t2| <= mu f_n). Contains K; allows up to m = mu / cos(pi / k)
//                  along its edges (sqrt 2 mu for 4).
// Facet i lies between generators i and i + 1; its unit inward normal a_i is orthogonal to both,
// and f is in the pyramid iff a_i . f >= 0 for every i.
//
// Contact wrench cone (Caron, Pham, Nakamura 2015, "Stability of surface contacts for humanoid
// robots: closed-form formulae of the contact wrench cone for rectangular support areas", ICRA):
// the wrench w = (f_x, f_y, f_z, tau_x, tau_y, tau_z) ([force; torque], at the centre of a rectangle
// |x| <= X, |y| <= Y, contact frame z along the normal) of any forces at points of the rectangle, each in
// the friction box |f_x|, |f_y| <= mu f_z, satisfies U w <= 0 with the 16 rows
//   |f_x| <= mu f_z, |f_y| <= mu f_z                         (friction, 4 rows)
//   |tau_x| <= Y f_z, |tau_y| <= X f_z                       (centre of pressure in the rectangle, 4 rows)
//   tau_min <= tau_z <= tau_max                              (yaw, 8 rows) with
//   tau_min = -mu (X + Y) f_z + |Y f_x - mu tau_x| + |X f_y - mu tau_y|
//   tau_max = +mu (X + Y) f_z - |Y f_x + mu tau_x| - |X f_y + mu tau_y|
// and conversely every such wrench comes from such forces at the 4 corners (the paper's theorem).
#include <array>

#include "sinew/spatial/fwd.hpp"

namespace sinew::contact {

enum class PyramidFit : std::uint8_t { Inscribed, Circumscribed };

struct FrictionPyramid {
  int facets = 4;
  double mu = 0.0;            ///< the exact cone's coefficient
  double edge_mu = 0.0;       ///< slope m of the generators
  double inscribed_mu = 0.0;  ///< slope of the largest circular cone inside: m cos(pi / k)
  std::array<Vector3, 16> generators{};     ///< (1, m cos th_i, m sin th_i), first `facets` used
  std::array<Vector3, 16> facet_normals{};  ///< unit inward normals, first `facets` used
  bool contains(const Vector3& f, double tol = 0.0) const noexcept;
};

/// Throws ArgumentError unless facets is 4, 8 or 16 and mu >= 0.
FrictionPyramid friction_pyramid(double mu, int facets, PyramidFit fit = PyramidFit::Inscribed);

/// mu cos(pi / k): the inscribed pyramid's guaranteed friction (mu / sqrt 2 for k = 4).
double inscribed_friction(double mu, int facets) noexcept;

/// Is f in the exact cone (within tol)?
bool in_friction_cone(const Vector3& f, double mu, double tol = 0.0) noexcept;

/// Euclidean projection of f onto the exact cone: f itself inside; 0 in the polar cone
/// (mu ||f_t|| <= -f_n); otherwise f_n' = (f_n + mu ||f_t||) / (1 + mu^2), f_t' = mu f_n' f_t / ||f_t||.
Vector3 project_friction_cone(const Vector3& f, double mu) noexcept;

using WrenchConeMatrix = Eigen::Matrix<double, 16, 6>;

/// U of the contact wrench cone above (U w <= 0 inside), for a rectangle of half-sides X, Y and
/// friction mu. Throws ArgumentError unless X, Y > 0 and mu >= 0.
WrenchConeMatrix contact_wrench_cone(double half_x, double half_y, double mu);

}  // namespace sinew::contact
