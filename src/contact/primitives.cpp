// SPDX-License-Identifier: BSD-3-Clause
// Analytic narrow-phase pairs: the plane against every shape, and the round shapes (sphere,
// capsule) against each other and against a box. Each is closed-form geometry:
//   plane-X        signed height h = n . (x - o) of X's lowest points (sphere: centre - r;
//                  box: its 8 corners; capsule: both end spheres; cylinder: the lowest rim point
//                  of each end disc, plus 3 more points of the lower rim at 90 degree steps, so an
//                  upright cylinder stands on 4 points; convex: every vertex); depth = -h.
//   sphere-sphere  |c_b - c_a| - r_a - r_b along the line of centres.
//   sphere-capsule the sphere against the closest point of the capsule's segment.
//   capsule-capsule closest points of the two segments (Ericson 2005, "Real-Time Collision
//                  Detection", 5.1.9); when the segments are parallel, both ends of their overlap.
//   sphere-box     the centre clamped into the box (outside), or the nearest face (inside).
#include <algorithm>
#include <cmath>

#include "narrow.hpp"

namespace sinew::contact::detail {

namespace {

// A point at height h above the plane (unit normal n): the contact is at the midpoint between
// the point and its projection on the plane.
void add_plane_point(const Vector3& n, const Vector3& x, double h, double margin, Manifold& m) {
  if (h < margin) m.add(x - 0.5 * h * n, -h);
}

// Two spheres (centres ca, cb, radii ra, rb): normal from a to b.
void spheres(const Vector3& ca, double ra, const Vector3& cb, double rb, double margin, Manifold& m,
             const Vector3& fallback) {
  const Vector3 d = cb - ca;
  const double len = d.norm();
  const double gap = len - ra - rb;
  if (gap >= margin) return;
  const Vector3 n = len > 1e-12 ? Vector3(d / len) : fallback;
  m.normal = n;
  m.add(0.5 * ((ca + ra * n) + (cb - rb * n)), -gap);
}

Vector3 any_perpendicular(const Vector3& a) {
  const Vector3 e = std::abs(a.x()) < 0.9 ? Vector3::UnitX() : Vector3::UnitY();
  return (e - e.dot(a) * a).normalized();
}

}  // namespace

void closest_segment_segment(const Vector3& p0, const Vector3& p1, const Vector3& q0, const Vector3& q1,
                             double& s, double& t) noexcept {
  const Vector3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  constexpr double eps = 1e-24;
  if (a <= eps && e <= eps) {
    s = t = 0.0;
    return;
  }
  if (a <= eps) {
    s = 0.0, t = std::clamp(f / e, 0.0, 1.0);
    return;
  }
  const double c = d1.dot(r);
  if (e <= eps) {
    t = 0.0, s = std::clamp(-c / a, 0.0, 1.0);
    return;
  }
  const double b = d1.dot(d2), denom = a * e - b * b;
  s = denom > 1e-14 * a * e ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
  t = (b * s + f) / e;
  if (t < 0.0) {
    t = 0.0, s = std::clamp(-c / a, 0.0, 1.0);
  } else if (t > 1.0) {
    t = 1.0, s = std::clamp((b - c) / a, 0.0, 1.0);
  }
}

void plane_sphere(const Posed& plane, const Posed& s, double margin, Manifold& m) noexcept {
  const Vector3 n = plane.axis();
  m.normal = n;
  const Vector3 low = s.p - s.size.x() * n;
  add_plane_point(n, low, n.dot(low - plane.p), margin, m);
}

void plane_box(const Posed& plane, const Posed& b, double margin, Manifold& m) noexcept {
  const Vector3 n = plane.axis();
  m.normal = n;
  const Vector3 hx = b.size.x() * b.R.col(0), hy = b.size.y() * b.R.col(1), hz = b.size.z() * b.R.col(2);
  const double h0 = n.dot(b.p - plane.p), ex = n.dot(hx), ey = n.dot(hy), ez = n.dot(hz);
  // the box cannot reach the plane: its lowest corner is at h0 - |ex| - |ey| - |ez|
  if (h0 - std::abs(ex) - std::abs(ey) - std::abs(ez) >= margin) return;
  for (int k = 0; k < 8; ++k) {
    const double sx = (k & 1) ? 1.0 : -1.0, sy = (k & 2) ? 1.0 : -1.0, sz = (k & 4) ? 1.0 : -1.0;
    const double h = h0 + sx * ex + sy * ey + sz * ez;
    if (h < margin) add_plane_point(n, b.p + sx * hx + sy * hy + sz * hz, h, margin, m);
  }
}

void plane_capsule(const Posed& plane, const Posed& c, double margin, Manifold& m) noexcept {
  const Vector3 n = plane.axis(), a = c.axis();
  m.normal = n;
  const double r = c.size.x(), h = c.size.y();
  for (const double sgn : {-1.0, 1.0}) {
    const Vector3 low = c.p + sgn * h * a - r * n;
    add_plane_point(n, low, n.dot(low - plane.p), margin, m);
  }
}

void plane_cylinder(const Posed& plane, const Posed& c, double margin, Manifold& m) noexcept {
  const Vector3 n = plane.axis(), a = c.axis();
  m.normal = n;
  const double r = c.size.x(), h = c.size.y();
  // lowest rim direction: -(n projected on the disc plane); any disc direction when upright
  Vector3 u = -(n - n.dot(a) * a);
  const double un = u.norm();
  u = un > 1e-9 ? Vector3(u / un) : Vector3(c.R.col(0));
  const Vector3 v = a.cross(u);
  const double sl = n.dot(a) > 0.0 ? -1.0 : 1.0;  // end disc nearer the plane
  const Vector3 lower = c.p + sl * h * a, upper = c.p - sl * h * a;
  const Vector3 rim[4] = {r * u, r * v, -r * u, -r * v};
  for (const Vector3& w : rim) add_plane_point(n, lower + w, n.dot(lower + w - plane.p), margin, m);
  add_plane_point(n, upper + rim[0], n.dot(upper + rim[0] - plane.p), margin, m);
}

void plane_convex(const Posed& plane, const Posed& c, double margin, Manifold& m) noexcept {
  const Vector3 n = plane.axis();
  m.normal = n;
  const Vector3 nl = c.R.transpose() * n;  // plane normal in the mesh frame
  const double h0 = n.dot(c.p - plane.p);
  for (const Vector3& x : *c.vertices) {
    const double h = h0 + nl.dot(x);
    if (h < margin) {
      if (m.n == kMaxManifold) reduce_manifold(m);
      add_plane_point(n, c.p + c.R * x, h, margin, m);
    }
  }
}

void sphere_sphere(const Posed& a, const Posed& b, double margin, Manifold& m) noexcept {
  spheres(a.p, a.size.x(), b.p, b.size.x(), margin, m, Vector3::UnitZ());
}

void sphere_capsule(const Posed& s, const Posed& c, double margin, Manifold& m) noexcept {
  const Vector3 a = c.axis(), e0 = c.p - c.size.y() * a;
  const double t = std::clamp((s.p - e0).dot(a), 0.0, 2.0 * c.size.y());
  spheres(s.p, s.size.x(), e0 + t * a, c.size.x(), margin, m, any_perpendicular(a));
}

void capsule_capsule(const Posed& a, const Posed& b, double margin, Manifold& m) noexcept {
  const Vector3 aa = a.axis(), ab = b.axis();
  const double ha = a.size.y(), hb = b.size.y(), ra = a.size.x(), rb = b.size.x();
  const Vector3 p0 = a.p - ha * aa, p1 = a.p + ha * aa, q0 = b.p - hb * ab, q1 = b.p + hb * ab;
  Vector3 fallback = aa.cross(ab);
  fallback = fallback.norm() > 1e-9 ? Vector3(fallback.normalized()) : any_perpendicular(aa);
  if (fallback.dot(b.p - a.p) < 0.0) fallback = -fallback;
  if (aa.cross(ab).squaredNorm() < 1e-12 && ha > 0.0) {
    // parallel: both ends of the overlap of b's projection on a's line [-ha, ha]
    const double t0 = (q0 - a.p).dot(aa), t1 = (q1 - a.p).dot(aa);
    const double lo = std::max(-ha, std::min(t0, t1)), hi = std::min(ha, std::max(t0, t1));
    if (hi > lo + 1e-9 * ha) {
      for (const double t : {lo, hi}) {
        const Vector3 pa = a.p + t * aa;
        const double u = std::clamp((pa - q0).dot(ab), 0.0, 2.0 * hb);
        spheres(pa, ra, q0 + u * ab, rb, margin, m, fallback);
      }
      return;
    }
  }
  double s = 0.0, t = 0.0;
  closest_segment_segment(p0, p1, q0, q1, s, t);
  spheres(p0 + s * (p1 - p0), ra, q0 + t * (q1 - q0), rb, margin, m, fallback);
}

void sphere_box(const Posed& s, const Posed& b, double margin, Manifold& m) noexcept {
  const double r = s.size.x();
  const Vector3 x = b.R.transpose() * (s.p - b.p);  // centre in the box frame
  const Vector3 q = x.cwiseMax(-b.size).cwiseMin(b.size);
  const Vector3 d = x - q;
  const double dn = d.norm();
  Vector3 n_bs;       // unit, from the box towards the sphere centre, world
  Vector3 on_box;     // box surface point, world
  double gap;
  if (dn > 1e-12) {
    gap = dn - r;
    n_bs = b.R * (d / dn);
    on_box = b.p + b.R * q;
  } else {  // centre inside: leave through the nearest face
    int i = 0;
    double best = b.size.x() - std::abs(x.x());
    for (int k = 1; k < 3; ++k) {
      const double f = b.size[k] - std::abs(x[k]);
      if (f < best) best = f, i = k;
    }
    gap = -best - r;
    n_bs = (x[i] >= 0.0 ? 1.0 : -1.0) * b.R.col(i);
    on_box = s.p + best * n_bs;
  }
  if (gap >= margin) return;
  m.normal = -n_bs;  // from the sphere to the box
  m.add(0.5 * (on_box + (s.p - r * n_bs)), -gap);
}

}  // namespace sinew::contact::detail
