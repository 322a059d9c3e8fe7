// SPDX-License-Identifier: BSD-3-Clause
// GJK and EPA on support functions.
//   GJK (Gilbert, Johnson, Keerthi 1988; van den Bergen 2003, "Collision Detection in Interactive
//   3D Environments", 4.3): the point v of the Minkowski difference A - B nearest the origin, by
//   iterating w = s_A(-v) - s_B(v) and reducing the simplex to the feature nearest the origin
//   (Ericson 2005, 5.1.5-5.1.6), until |v|^2 - v.w <= 1e-12 |v|^2.
//   EPA (van den Bergen 2001, "Proximity queries and penetration depth computation on 3D game
//   objects"): when the origin is inside A - B, grow a polytope from GJK's tetrahedron towards the
//   boundary face nearest the origin; its distance is the penetration depth, its normal (pointing
//   from A to B) the contact normal, and the barycentric coordinates of the origin's projection
//   give the witness points. Fixed-size storage (no allocation), 128 vertices at most.
#include "gjk_epa.hpp"

#include <cmath>

namespace sinew::contact::detail {

Vector3 core_support(const Posed& g, const Vector3& d) noexcept {
  switch (g.shape) {
    case Shape::Sphere: return g.p;
    case Shape::Capsule: return g.p + (g.axis().dot(d) >= 0.0 ? g.size.y() : -g.size.y()) * g.axis();
    case Shape::Box: {
      const Vector3 dl = g.R.transpose() * d;
      return g.p + g.R * Vector3(dl.x() >= 0 ? g.size.x() : -g.size.x(), dl.y() >= 0 ? g.size.y() : -g.size.y(),
                                 dl.z() >= 0 ? g.size.z() : -g.size.z());
    }
    case Shape::Cylinder: {
      const Vector3 a = g.axis();
      const double da = a.dot(d);
      Vector3 s = g.p + (da >= 0.0 ? g.size.y() : -g.size.y()) * a;
      const Vector3 perp = d - da * a;
      const double pn = perp.norm();
      if (pn > 1e-12 * d.norm()) s += (g.size.x() / pn) * perp;
      return s;
    }
    case Shape::Convex: {
      const Vector3 dl = g.R.transpose() * d;
      const std::vector<Vector3>& v = *g.vertices;
      std::size_t best = 0;
      double bd = dl.dot(v[0]);
      for (std::size_t i = 1; i < v.size(); ++i) {
        const double x = dl.dot(v[i]);
        if (x > bd) bd = x, best = i;
      }
      return g.p + g.R * v[best];
    }
    case Shape::Plane: return g.p;
  }
  return g.p;
}

double core_radius(const Posed& g) noexcept {
  return g.shape == Shape::Sphere || g.shape == Shape::Capsule ? g.size.x() : 0.0;
}

namespace {

struct Vert {
  Vector3 w, a, b;  // w = a - b
};

struct Support {
  const Posed& A;
  const Posed& B;
  Vert operator()(const Vector3& d) const {  // support of A - B in direction d
    Vert v;
    v.a = core_support(A, d), v.b = core_support(B, -d), v.w = v.a - v.b;
    return v;
  }
};

// Closest point to the origin of a simplex (1-4 vertices): reduces s to the supporting feature,
// fills its barycentric coordinates lam and returns the point; inside = origin in a tetrahedron.
Vector3 closest_on_simplex(Vert* s, int& n, double* lam, bool& inside);

Vector3 closest_segment(Vert* s, int& n, double* lam) {
  const Vector3 ab = s[1].w - s[0].w;
  const double t = -s[0].w.dot(ab), den = ab.squaredNorm();
  if (t <= 0.0 || den <= 0.0) {
    n = 1, lam[0] = 1.0;
    return s[0].w;
  }
  if (t >= den) {
    s[0] = s[1], n = 1, lam[0] = 1.0;
    return s[0].w;
  }
  lam[1] = t / den, lam[0] = 1.0 - lam[1];
  return s[0].w + lam[1] * ab;
}

// Ericson 2005, ClosestPtPointTriangle, with the origin as the point
Vector3 closest_triangle(Vert* s, int& n, double* lam) {
  const Vector3 a = s[0].w, b = s[1].w, c = s[2].w;
  const Vector3 ab = b - a, ac = c - a, ap = -a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) {
    n = 1, lam[0] = 1;
    return a;
  }
  const Vector3 bp = -b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) {
    s[0] = s[1], n = 1, lam[0] = 1;
    return b;
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double v = d1 / (d1 - d3);
    n = 2, lam[0] = 1 - v, lam[1] = v;
    return a + v * ab;
  }
  const Vector3 cp = -c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) {
    s[0] = s[2], n = 1, lam[0] = 1;
    return c;
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double w = d2 / (d2 - d6);
    s[1] = s[2], n = 2, lam[0] = 1 - w, lam[1] = w;
    return a + w * ac;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    s[0] = s[1], s[1] = s[2], n = 2, lam[0] = 1 - w, lam[1] = w;
    return b + w * (c - b);
  }
  const double den = 1.0 / (va + vb + vc);
  const double v = vb * den, w = vc * den;
  n = 3, lam[0] = 1 - v - w, lam[1] = v, lam[2] = w;
  return a + ab * v + ac * w;
}

Vector3 closest_on_simplex(Vert* s, int& n, double* lam, bool& inside) {
  inside = false;
  if (n == 1) {
    lam[0] = 1;
    return s[0].w;
  }
  if (n == 2) return closest_segment(s, n, lam);
  if (n == 3) return closest_triangle(s, n, lam);
  // tetrahedron: the nearest of the faces the origin lies outside of
  static constexpr int faces[4][4] = {{0, 1, 2, 3}, {0, 3, 1, 2}, {0, 2, 3, 1}, {1, 3, 2, 0}};
  double best = INFINITY;
  Vert bs[3];
  int bn = 0;
  double bl[3] = {};
  Vector3 bp = Vector3::Zero();
  bool any = false;
  for (const auto& f : faces) {
    const Vector3 nf = (s[f[1]].w - s[f[0]].w).cross(s[f[2]].w - s[f[0]].w);
    const double so = -nf.dot(s[f[0]].w), sd = nf.dot(s[f[3]].w - s[f[0]].w);
    if (so * sd >= 0.0 && sd != 0.0) continue;  // origin on the same side as the 4th vertex
    any = true;
    Vert t[3] = {s[f[0]], s[f[1]], s[f[2]]};
    int tn = 3;
    double tl[3];
    const Vector3 p = closest_triangle(t, tn, tl);
    if (p.squaredNorm() < best) {
      best = p.squaredNorm(), bp = p, bn = tn;
      for (int k = 0; k < tn; ++k) bs[k] = t[k], bl[k] = tl[k];
    }
  }
  if (!any) {
    inside = true;
    return Vector3::Zero();
  }
  n = bn;
  for (int k = 0; k < bn; ++k) s[k] = bs[k], lam[k] = bl[k];
  return bp;
}

constexpr int kMaxV = 128, kMaxF = 256, kMaxE = 384;

struct Face {
  int v[3];
  Vector3 n;
  double d;
  bool alive;
};

bool make_face(const Vert* V, int i, int j, int k, Face& f) {
  const Vector3 n = (V[j].w - V[i].w).cross(V[k].w - V[i].w);
  const double len = n.norm();
  if (len < 1e-30) return false;
  f.v[0] = i, f.v[1] = j, f.v[2] = k, f.n = n / len, f.d = f.n.dot(V[i].w), f.alive = true;
  return true;
}

// Completes a GJK simplex that touches the origin to a tetrahedron enclosing it (as far as the
// shapes allow). Returns false when no full-dimensional tetrahedron exists.
bool grow_to_tetrahedron(const Support& sup, Vert* s, int& n) {
  static const Vector3 dirs[6] = {Vector3::UnitX(), -Vector3::UnitX(), Vector3::UnitY(), -Vector3::UnitY(), Vector3::UnitZ(), -Vector3::UnitZ()};
  if (n == 1) {
    for (const Vector3& d : dirs) {
      const Vert v = sup(d);
      if ((v.w - s[0].w).squaredNorm() > 1e-24) {
        s[n++] = v;
        break;
      }
    }
    if (n == 1) return false;
  }
  if (n == 2) {
    const Vector3 e = (s[1].w - s[0].w).normalized();
    Vector3 u = std::abs(e.x()) < 0.9 ? e.cross(Vector3::UnitX()) : e.cross(Vector3::UnitY());
    u.normalize();
    const Vector3 v = e.cross(u);
    for (int k = 0; k < 6 && n == 2; ++k) {
      const double t = k * M_PI / 3;
      const Vert c = sup(std::cos(t) * u + std::sin(t) * v);
      if ((c.w - s[0].w).cross(e).squaredNorm() > 1e-24) s[n++] = c;
    }
    if (n == 2) return false;
  }
  if (n == 3) {
    const Vector3 nf = (s[1].w - s[0].w).cross(s[2].w - s[0].w);
    for (const double sg : {1.0, -1.0}) {
      const Vert c = sup(sg * nf);
      if (std::abs(nf.normalized().dot(c.w - s[0].w)) > 1e-12) {
        s[n++] = c;
        break;
      }
    }
    if (n == 3) return false;
  }
  return true;
}

}  // namespace

Penetration gjk_epa(const Posed& A, const Posed& B) noexcept {
  const Support sup{A, B};
  Penetration r;
  Vert s[4];
  double lam[4] = {1, 0, 0, 0};
  int n = 1;
  Vector3 d0 = A.p - B.p;
  if (d0.squaredNorm() < 1e-24) d0 = Vector3::UnitX();
  s[0] = sup(-d0);
  Vector3 v = s[0].w;
  bool inside = false;
  const double scale = 1.0 + (A.size.norm() + B.size.norm());
  for (int it = 0; it < 64; ++it) {
    const double vv = v.squaredNorm();
    if (vv < 1e-24 * scale * scale) {
      inside = true;
      break;
    }
    const Vert w = sup(-v);
    if (vv - v.dot(w.w) <= 1e-12 * vv) break;  // no progress: v is the nearest point
    bool dup = false;
    for (int k = 0; k < n; ++k) dup = dup || (s[k].w - w.w).squaredNorm() < 1e-30;
    if (dup) break;
    s[n++] = w;
    v = closest_on_simplex(s, n, lam, inside);
    if (inside) break;
  }
  if (!inside) {
    r.valid = true;
    r.pa.setZero(), r.pb.setZero();
    for (int k = 0; k < n; ++k) r.pa += lam[k] * s[k].a, r.pb += lam[k] * s[k].b;
    r.distance = v.norm();
    r.normal = -v / r.distance;
    return r;
  }
  // ---- EPA ----
  if (n < 4 && !grow_to_tetrahedron(sup, s, n)) {
    // flat Minkowski difference (degenerate cores): touching, no direction to report
    return r;
  }
  Vert V[kMaxV];
  Face F[kMaxF];
  int nv = 4, nf = 0;
  for (int k = 0; k < 4; ++k) V[k] = s[k];
  const Vector3 centre = 0.25 * (V[0].w + V[1].w + V[2].w + V[3].w);
  static constexpr int tf[4][3] = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
  for (const auto& t : tf) {
    Face f;
    if (!make_face(V, t[0], t[1], t[2], f)) return r;
    if (f.n.dot(V[t[0]].w - centre) < 0.0) make_face(V, t[0], t[2], t[1], f);
    F[nf++] = f;
  }
  int best = 0;
  for (int it = 0; it < kMaxV; ++it) {
    best = -1;
    for (int k = 0; k < nf; ++k)
      if (F[k].alive && (best < 0 || F[k].d < F[best].d)) best = k;
    if (best < 0) return r;
    const Face& fb = F[best];
    const Vert w = sup(fb.n);
    const double gain = fb.n.dot(w.w) - fb.d;
    if (gain <= 1e-10 * scale || nv == kMaxV) break;
    // faces seen from w go; their boundary (the horizon) is joined to w
    int edges[kMaxE][2];
    int ne = 0;
    for (int k = 0; k < nf; ++k) {
      Face& f = F[k];
      if (!f.alive || f.n.dot(w.w - V[f.v[0]].w) <= 0.0) continue;
      f.alive = false;
      for (int e = 0; e < 3; ++e) {
        const int a = f.v[e], b = f.v[(e + 1) % 3];
        int found = -1;
        for (int q = 0; q < ne; ++q)
          if (edges[q][0] == b && edges[q][1] == a) found = q;
        if (found >= 0) {
          edges[found][0] = edges[ne - 1][0], edges[found][1] = edges[ne - 1][1], --ne;
        } else if (ne < kMaxE) {
          edges[ne][0] = a, edges[ne][1] = b, ++ne;
        }
      }
    }
    V[nv] = w;
    const int iw = nv++;
    for (int q = 0; q < ne; ++q) {
      Face f;
      if (!make_face(V, edges[q][0], edges[q][1], iw, f)) continue;
      int slot = -1;
      for (int k = 0; k < nf && slot < 0; ++k)
        if (!F[k].alive) slot = k;
      if (slot < 0) {
        if (nf == kMaxF) break;
        slot = nf++;
      }
      F[slot] = f;
    }
  }
  best = -1;
  for (int k = 0; k < nf; ++k)
    if (F[k].alive && (best < 0 || F[k].d < F[best].d)) best = k;
  if (best < 0) return r;
  const Face& f = F[best];
  // barycentric coordinates of the origin's projection f.d n on the face
  const Vector3 p = f.d * f.n;
  const Vector3 &a = V[f.v[0]].w, &b = V[f.v[1]].w, &c = V[f.v[2]].w;
  const Vector3 v0 = b - a, v1 = c - a, v2 = p - a;
  const double d00 = v0.dot(v0), d01 = v0.dot(v1), d11 = v1.dot(v1), d20 = v2.dot(v0), d21 = v2.dot(v1);
  const double den = d00 * d11 - d01 * d01;
  const double l1 = den != 0.0 ? (d11 * d20 - d01 * d21) / den : 0.0, l2 = den != 0.0 ? (d00 * d21 - d01 * d20) / den : 0.0;
  const double l0 = 1.0 - l1 - l2;
  r.valid = true, r.overlap = true;
  r.distance = -f.d;
  r.normal = f.n;
  r.pa = l0 * V[f.v[0]].a + l1 * V[f.v[1]].a + l2 * V[f.v[2]].a;
  r.pb = l0 * V[f.v[0]].b + l1 * V[f.v[1]].b + l2 * V[f.v[2]].b;
  return r;
}

}  // namespace sinew::contact::detail
