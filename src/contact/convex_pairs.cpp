// SPDX-License-Identifier: BSD-3-Clause
// Pairs without a dedicated routine (anything with a cylinder or a convex mesh, box-capsule):
// GJK / EPA on the cores (gjk_epa.cpp) gives the normal n (from a to b), the deepest point and
// the depth (core penetration or minus the core distance, plus the radii of spheres and
// capsules). Then the manifold: each shape's feature touching the other (along +n for a, -n for
// b) is found within a 0.02 rad tolerance: a box face, a cylinder cap (8 rim points) or side
// line, a capsule's segment, the mesh vertices within the tolerance band (their 2-D convex hull
// when they form a face). When one of the features is a face, the other is clipped against it
// (Sutherland-Hodgman, manifold.cpp) and every clipped point gets its own depth along n, so a box
// lying on a mesh face or a capsule lying on a box gets 2 to 4 points; otherwise the single
// deepest point is reported, or, for two parallel segments (capsule / cylinder sides), both ends of
// their overlap.
#include <algorithm>
#include <cmath>

#include "gjk_epa.hpp"

namespace sinew::contact::detail {

namespace {

constexpr double kFeatureTol = 0.02;  // rad: a feature within this angle of n is a face / side
constexpr int kMaxFeature = 32;

struct Feature {
  int n = 0;
  bool face = false;  // ordered convex polygon of >= 3 points, its normal within kFeatureTol of d
  double align = 0.0;  // cosine between the face's normal and d
  Vector3 p[kMaxFeature];
};

// 2-D convex hull (Andrew's monotone chain) of the points in f, in the plane orthogonal to d.
void order_polygon(Feature& f, const Vector3& d) {
  const Vector3 e = std::abs(d.x()) < 0.9 ? Vector3::UnitX() : Vector3::UnitY();
  const Vector3 u = (e - e.dot(d) * d).normalized(), v = d.cross(u);
  int idx[kMaxFeature];
  for (int i = 0; i < f.n; ++i) idx[i] = i;
  auto x = [&](int i) { return f.p[i].dot(u); };
  auto y = [&](int i) { return f.p[i].dot(v); };
  std::sort(idx, idx + f.n, [&](int a, int b) { return x(a) < x(b) || (x(a) == x(b) && y(a) < y(b)); });
  auto cross = [&](int o, int a, int b) { return (x(a) - x(o)) * (y(b) - y(o)) - (y(a) - y(o)) * (x(b) - x(o)); };
  int h[2 * kMaxFeature];
  int k = 0;
  for (int i = 0; i < f.n; ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], idx[i]) <= 0) --k;
    h[k++] = idx[i];
  }
  for (int i = f.n - 2, t = k + 1; i >= 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], idx[i]) <= 0) --k;
    h[k++] = idx[i];
  }
  const int nh = std::max(1, k - 1);
  Vector3 tmp[kMaxFeature];
  for (int i = 0; i < nh; ++i) tmp[i] = f.p[h[i]];
  for (int i = 0; i < nh; ++i) f.p[i] = tmp[i];
  f.n = nh;
  f.face = nh >= 3;
  Vector3 nn = Vector3::Zero();  // Newell's normal of the polygon
  for (int i = 0; i < nh; ++i) nn += f.p[i].cross(f.p[(i + 1) % nh]);
  f.align = nn.norm() > 0.0 ? std::abs(nn.normalized().dot(d)) : 0.0;
}

// The feature of g's core that supports direction d (unit, world).
Feature feature(const Posed& g, const Vector3& d) {
  Feature f;
  const double s = std::sin(kFeatureTol), c = std::cos(kFeatureTol);
  switch (g.shape) {
    case Shape::Sphere: f.p[f.n++] = g.p; break;
    case Shape::Capsule: {
      const Vector3 a = g.axis();
      const double h = g.size.y(), da = a.dot(d);
      if (std::abs(da) < s) f.p[f.n++] = g.p - h * a, f.p[f.n++] = g.p + h * a;
      else f.p[f.n++] = g.p + (da > 0 ? h : -h) * a;
      break;
    }
    case Shape::Box: {
      const Vector3 dl = g.R.transpose() * d;
      int i = 0;
      dl.cwiseAbs().maxCoeff(&i);
      if (std::abs(dl[i]) >= c) {  // a face: its 4 corners in order
        const int u = (i + 1) % 3, v = (i + 2) % 3;
        const Vector3 ctr = g.p + (dl[i] > 0 ? g.size[i] : -g.size[i]) * g.R.col(i);
        const Vector3 du = g.size[u] * g.R.col(u), dv = g.size[v] * g.R.col(v);
        f.p[0] = ctr + du + dv, f.p[1] = ctr - du + dv, f.p[2] = ctr - du - dv, f.p[3] = ctr + du - dv;
        f.n = 4, f.face = true, f.align = std::abs(dl[i]);
        break;
      }
      // an edge (one component near zero) or a corner
      int zero = -1;
      for (int k = 0; k < 3; ++k)
        if (std::abs(dl[k]) < s) zero = k;
      Vector3 corner;
      for (int k = 0; k < 3; ++k) corner[k] = dl[k] >= 0 ? g.size[k] : -g.size[k];
      if (zero >= 0) {
        Vector3 c0 = corner, c1 = corner;
        c0[zero] = -g.size[zero], c1[zero] = g.size[zero];
        f.p[f.n++] = g.p + g.R * c0, f.p[f.n++] = g.p + g.R * c1;
      } else {
        f.p[f.n++] = g.p + g.R * corner;
      }
      break;
    }
    case Shape::Cylinder: {
      const Vector3 a = g.axis();
      const double r = g.size.x(), h = g.size.y(), da = a.dot(d);
      if (std::abs(da) >= c) {  // the cap: 8 rim points
        const Vector3 ctr = g.p + (da > 0 ? h : -h) * a;
        for (int k = 0; k < 8; ++k) {
          const double t = k * M_PI / 4;
          f.p[f.n++] = ctr + r * (std::cos(t) * g.R.col(0) + std::sin(t) * g.R.col(1));
        }
        f.face = true, f.align = std::abs(da);
      } else {
        const Vector3 perp = (d - da * a).normalized();
        if (std::abs(da) < s) f.p[f.n++] = g.p - h * a + r * perp, f.p[f.n++] = g.p + h * a + r * perp;
        else f.p[f.n++] = g.p + (da > 0 ? h : -h) * a + r * perp;
      }
      break;
    }
    case Shape::Convex: {
      const Vector3 dl = g.R.transpose() * d;
      const std::vector<Vector3>& vs = *g.vertices;
      double hmax = -INFINITY, rb = 0.0;
      for (const Vector3& x : vs) hmax = std::max(hmax, dl.dot(x)), rb = std::max(rb, x.norm());
      for (const Vector3& x : vs)
        if (hmax - dl.dot(x) <= s * rb && f.n < kMaxFeature) f.p[f.n++] = g.p + g.R * x;
      if (f.n >= 3) order_polygon(f, d);
      break;
    }
    case Shape::Plane: break;
  }
  return f;
}

// Two parallel segments (capsule or cylinder sides lying along each other): both ends of the
// overlap of b's segment projected on a's, each with its own depth along n.
int parallel_segments(const Feature& fa, const Feature& fb, const Vector3& n, double ra, double rb, double margin,
                      Manifold& m) {
  const Vector3 da = fa.p[1] - fa.p[0], db = fb.p[1] - fb.p[0];
  const double la = da.norm(), lb = db.norm();
  if (la <= 0.0 || lb <= 0.0 || da.cross(db).norm() > std::sin(kFeatureTol) * la * lb) return 0;
  const Vector3 ua = da / la;
  const double t0 = (fb.p[0] - fa.p[0]).dot(ua), t1 = (fb.p[1] - fa.p[0]).dot(ua);
  const double lo = std::max(0.0, std::min(t0, t1)), hi = std::min(la, std::max(t0, t1));
  if (hi <= lo) return 0;
  int added = 0;
  for (const double t : {lo, hi}) {
    const Vector3 pa = fa.p[0] + t * ua;
    const Vector3 pb = fb.p[0] + std::clamp((pa - fb.p[0]).dot(db) / (lb * lb), 0.0, 1.0) * db;
    const double depth = ra + rb - (pb - pa).dot(n);
    if (depth > -margin) m.add(0.5 * ((pa + ra * n) + (pb - rb * n)), depth), ++added;
  }
  return added;
}

}  // namespace

void gjk_epa_pair(const Posed& a, const Posed& b, double margin, Manifold& m) noexcept {
  const Penetration pen = gjk_epa(a, b);
  if (!pen.valid) return;
  const double ra = core_radius(a), rb = core_radius(b);
  const double depth = ra + rb - pen.distance;
  if (depth <= -margin) return;
  const Vector3& n = pen.normal;
  m.normal = n;
  const Feature fa = feature(a, n), fb = feature(b, -n);
  // the reference is the face better aligned with n; the other feature is clipped against it
  if (fa.face && (!fb.face || fa.align >= fb.align)) {
    if (clip_incident(fa.p, fa.n, n, fb.p, fb.n, rb, margin, m) > 0) return;
  } else if (fb.face) {
    if (clip_incident(fb.p, fb.n, -n, fa.p, fa.n, ra, margin, m) > 0) return;
  } else if (fa.n == 2 && fb.n == 2 && parallel_segments(fa, fb, n, ra, rb, margin, m) > 0) {
    return;
  }
  m.n = 0;
  m.add(0.5 * ((pen.pa + ra * n) + (pen.pb - rb * n)), depth);
}

}  // namespace sinew::contact::detail
