// SPDX-License-Identifier: BSD-3-Clause
// Box-box contact by the separating axis theorem (Gottschalk, Lin, Manocha 1996, "OBBTree"):
// the 15 candidate axes are the 3 face normals of each box and the 9 cross products of their
// edge directions. For an axis L the separation is |T . L| - r_a(L) - r_b(L) with r the
// projected half-widths; the pair touches when every separation is below the margin, and the
// axis of largest separation gives the contact normal and the depth (minus that separation).
// A face axis gives a manifold: the incident face (the face of the other box most anti-parallel
// to the normal) is clipped against the reference face (Sutherland-Hodgman, manifold.cpp), up to
// 8 points, reduced to the 4 that keep the deepest and the largest area. An edge axis gives one
// point, midway between the closest points of the two edges. Face axes win ties: an edge axis is
// taken only when its separation is larger by 1e-5 of the boxes' size, so resting faces do not
// flicker into edge contacts. For separated boxes (a gap within the margin) the largest axis
// separation only bounds the distance from below (two corners), so that case goes to GJK, which
// gives the exact distance and the same face-clipped manifold (convex_pairs.cpp).
#include <cmath>

#include "narrow.hpp"

namespace sinew::contact::detail {

namespace {

// The 4 corners of the face of box b whose outward normal is s * R.col(i), in order.
void face_corners(const Posed& b, int i, double s, Vector3* out) {
  const int u = (i + 1) % 3, v = (i + 2) % 3;
  const Vector3 c = b.p + s * b.size[i] * b.R.col(i);
  const Vector3 du = b.size[u] * b.R.col(u), dv = b.size[v] * b.R.col(v);
  out[0] = c + du + dv, out[1] = c - du + dv, out[2] = c - du - dv, out[3] = c + du - dv;
}

// Face contact: reference face of `ref` with outward normal n (towards `inc`).
void face_contact(const Posed& ref, int i, double s, const Posed& inc, const Vector3& n, double margin,
                  Manifold& m) {
  Vector3 rf[4], in[4];
  face_corners(ref, i, s, rf);
  int j = 0;
  double best = -1.0;
  for (int k = 0; k < 3; ++k) {
    const double c = std::abs(n.dot(inc.R.col(k)));
    if (c > best) best = c, j = k;
  }
  face_corners(inc, j, n.dot(inc.R.col(j)) > 0.0 ? -1.0 : 1.0, in);
  clip_incident(rf, 4, n, in, 4, 0.0, margin, m);
  reduce_manifold(m);
}

}  // namespace

void box_box(const Posed& a, const Posed& b, double margin, Manifold& m) noexcept {
  const Matrix3 C = a.R.transpose() * b.R;  // b's axes in a's frame
  const Vector3 T = a.R.transpose() * (b.p - a.p);
  const Vector3& ea = a.size;
  const Vector3& eb = b.size;
  const Matrix3 Cabs = C.cwiseAbs();
  double best = -INFINITY;
  int axis = -1;  // 0-2: a's faces, 3-5: b's faces, 6-14: edge (i, j) = 6 + 3 i + j
  for (int i = 0; i < 3; ++i) {
    const double sep = std::abs(T[i]) - (ea[i] + eb.dot(Cabs.row(i)));
    if (sep > margin) return;
    if (sep > best) best = sep, axis = i;
  }
  for (int j = 0; j < 3; ++j) {
    const double sep = std::abs(T.dot(C.col(j))) - (ea.dot(Cabs.col(j)) + eb[j]);
    if (sep > margin) return;
    if (sep > best) best = sep, axis = 3 + j;
  }
  const double tie = 1e-5 * (ea.maxCoeff() + eb.maxCoeff());
  double best_edge = -INFINITY;
  int edge = -1;
  Vector3 Ledge;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const Vector3 L = Vector3::Unit(i).cross(C.col(j));  // in a's frame
      const double len = L.norm();
      if (len < 1e-6) continue;  // parallel edges: covered by the face axes
      const double ra = ea.dot(L.cwiseAbs()), rb = eb.dot((C.transpose() * L).cwiseAbs());
      const double sep = (std::abs(T.dot(L)) - ra - rb) / len;
      if (sep > margin) return;
      if (sep > best_edge) best_edge = sep, edge = 3 * i + j, Ledge = L / len;
    }
  }
  if (std::max(best, best_edge) > 0.0) return gjk_epa_pair(a, b, margin, m);
  if (edge >= 0 && best_edge > best + tie) {
    // edge-edge: the supporting edges of a (along +n) and b (along -n)
    Vector3 L = T.dot(Ledge) < 0.0 ? Vector3(-Ledge) : Ledge;  // a's frame, from a to b
    const int i = edge / 3, j = edge % 3;
    Vector3 pa = Vector3::Zero();  // a's edge midpoint, a's frame
    for (int k = 0; k < 3; ++k)
      if (k != i) pa[k] = L[k] > 0.0 ? ea[k] : -ea[k];
    const Vector3 Lb = C.transpose() * L;  // in b's frame
    Vector3 pb = Vector3::Zero();
    for (int k = 0; k < 3; ++k)
      if (k != j) pb[k] = Lb[k] > 0.0 ? -eb[k] : eb[k];
    const Vector3 wa = a.p + a.R * pa, wb = b.p + b.R * pb;
    const Vector3 da = ea[i] * a.R.col(i), db = eb[j] * b.R.col(j);
    double s = 0.0, t = 0.0;
    closest_segment_segment(wa - da, wa + da, wb - db, wb + db, s, t);
    const Vector3 ca = wa - da + 2.0 * s * da, cb = wb - db + 2.0 * t * db;
    m.normal = a.R * L;
    m.add(0.5 * (ca + cb), -best_edge);
    return;
  }
  if (axis < 3) {
    const double s = T[axis] >= 0.0 ? 1.0 : -1.0;
    const Vector3 n = s * a.R.col(axis);
    m.normal = n;
    face_contact(a, axis, s, b, n, margin, m);
  } else {
    const int j = axis - 3;
    const double s = T.dot(C.col(j)) >= 0.0 ? -1.0 : 1.0;  // b's face towards a
    const Vector3 n = s * b.R.col(j);                       // from b to a
    m.normal = -n;
    face_contact(b, j, s, a, n, margin, m);
  }
  // overlapping, but the incident face clipped away (the deepest corner just outside the reference
  // face, a near tie with an edge axis): GJK / EPA decides
  if (m.n == 0) gjk_epa_pair(a, b, margin, m);
}

}  // namespace sinew::contact::detail
