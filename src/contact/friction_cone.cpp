// SPDX-License-Identifier: BSD-3-Clause
// Friction cones, their pyramidal approximations and the contact wrench cone
// (contact/friction_cone.hpp has the formulas and references).
#include "sinew/contact/friction_cone.hpp"

#include <cmath>
#include <string>

#include "sinew/error.hpp"

namespace sinew::contact {

double inscribed_friction(double mu, int facets) noexcept { return mu * std::cos(M_PI / facets); }

FrictionPyramid friction_pyramid(double mu, int facets, PyramidFit fit) {
  if (facets != 4 && facets != 8 && facets != 16)
    throw ArgumentError("friction_pyramid: facets must be 4, 8 or 16, got " + std::to_string(facets));
  if (!(mu >= 0.0)) throw ArgumentError("friction_pyramid: mu must be >= 0");
  FrictionPyramid p;
  p.facets = facets, p.mu = mu;
  const double c = std::cos(M_PI / facets);
  p.edge_mu = fit == PyramidFit::Inscribed ? mu : mu / c;
  p.inscribed_mu = p.edge_mu * c;
  const double phase = fit == PyramidFit::Inscribed ? 0.0 : M_PI / facets;
  for (int i = 0; i < facets; ++i) {
    const double th = 2.0 * M_PI * i / facets + phase;
    p.generators[static_cast<std::size_t>(i)] = Vector3(1.0, p.edge_mu * std::cos(th), p.edge_mu * std::sin(th));
  }
  for (int i = 0; i < facets; ++i) {
    const Vector3& g0 = p.generators[static_cast<std::size_t>(i)];
    const Vector3& g1 = p.generators[static_cast<std::size_t>((i + 1) % facets)];
    Vector3 a = g1.cross(g0);  // points to the axis side for counter-clockwise generators
    if (a.x() < 0.0) a = -a;
    const double len = a.norm();
    // mu = 0: the pyramid is the normal ray; its facet normals are the tangent directions
    p.facet_normals[static_cast<std::size_t>(i)] = len > 0.0 ? Vector3(a / len) : Vector3(0.0, -std::cos(2.0 * M_PI * (i + 0.5) / facets + phase), -std::sin(2.0 * M_PI * (i + 0.5) / facets + phase));
  }
  return p;
}

bool FrictionPyramid::contains(const Vector3& f, double tol) const noexcept {
  for (int i = 0; i < facets; ++i)
    if (facet_normals[static_cast<std::size_t>(i)].dot(f) < -tol) return false;
  return f.x() >= -tol;
}

bool in_friction_cone(const Vector3& f, double mu, double tol) noexcept {
  return std::hypot(f.y(), f.z()) <= mu * f.x() + tol;
}

Vector3 project_friction_cone(const Vector3& f, double mu) noexcept {
  const double t = std::hypot(f.y(), f.z());
  if (t <= mu * f.x()) return f;
  if (mu * t <= -f.x()) return Vector3::Zero();
  const double fn = (f.x() + mu * t) / (1.0 + mu * mu);
  if (t == 0.0) return Vector3(fn, 0.0, 0.0);
  return {fn, mu * fn * f.y() / t, mu * fn * f.z() / t};
}

WrenchConeMatrix contact_wrench_cone(double X, double Y, double mu) {
  if (!(X > 0.0 && Y > 0.0)) throw ArgumentError("contact_wrench_cone: half sides must be > 0");
  if (!(mu >= 0.0)) throw ArgumentError("contact_wrench_cone: mu must be >= 0");
  WrenchConeMatrix U = WrenchConeMatrix::Zero();
  // columns: fx fy fz tx ty tz
  int r = 0;
  for (const double s : {1.0, -1.0}) {
    U.row(r++) << s, 0, -mu, 0, 0, 0;  // s fx <= mu fz
    U.row(r++) << 0, s, -mu, 0, 0, 0;
    U.row(r++) << 0, 0, -Y, s, 0, 0;   // s tx <= Y fz
    U.row(r++) << 0, 0, -X, 0, s, 0;   // s ty <= X fz
  }
  // tau_min <= tz:  -mu (X+Y) fz + a (Y fx - mu tx) + b (X fy - mu ty) - tz <= 0 for a, b = +-1
  // tz <= tau_max:  -mu (X+Y) fz + a (Y fx + mu tx) + b (X fy + mu ty) + tz <= 0
  for (const double a : {1.0, -1.0})
    for (const double b : {1.0, -1.0}) {
      U.row(r++) << a * Y, b * X, -mu * (X + Y), -a * mu, -b * mu, -1.0;
      U.row(r++) << a * Y, b * X, -mu * (X + Y), a * mu, b * mu, 1.0;
    }
  return U;
}

}  // namespace sinew::contact
