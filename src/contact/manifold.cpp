// SPDX-License-Identifier: BSD-3-Clause
// Contact manifolds of flat contacts: clipping of the incident feature against the reference
// face (Sutherland and Hodgman 1974, "Reentrant polygon clipping"), as in the box-box routine of
// ODE and Box2D, and the reduction of a manifold to kMaxPairContacts points that keeps the
// deepest point and maximises the area of the support polygon (as Bullet's contact cache does).
#include <algorithm>
#include <cmath>

#include "sinew/contact/collision.hpp"
#include "narrow.hpp"

namespace sinew::contact::detail {

namespace {
constexpr int kMaxPoly = 2 * kMaxManifold;
}

int clip_incident(const Vector3* ref, int nref, const Vector3& n, const Vector3* inc, int ninc, double r_inc,
                  double margin, Manifold& m) noexcept {
  Vector3 buf[2][kMaxPoly];
  int cnt = std::min(ninc, kMaxPoly);
  for (int i = 0; i < cnt; ++i) buf[0][i] = inc[i];
  Vector3 centroid = Vector3::Zero();
  for (int k = 0; k < nref; ++k) centroid += ref[k];
  centroid /= nref;
  int cur = 0;
  // a segment (2 points) is clipped as an open polyline, a polygon as a closed one
  const bool closed = cnt > 2;
  for (int k = 0; k < nref && cnt > 0 && nref > 2; ++k) {
    const Vector3& v0 = ref[k];
    Vector3 side = (ref[(k + 1) % nref] - v0).cross(n);  // outward if the centroid is behind it
    if (side.dot(centroid - v0) > 0.0) side = -side;
    const Vector3* in = buf[cur];
    Vector3* out = buf[1 - cur];
    int nout = 0;
    const int nedges = closed ? cnt : cnt - 1;
    if (cnt == 1) {
      if (side.dot(in[0] - v0) <= 0.0) out[nout++] = in[0];
    }
    for (int e = 0; e < nedges; ++e) {
      const Vector3& a = in[e];
      const Vector3& b = in[(e + 1) % cnt];
      const double da = side.dot(a - v0), db = side.dot(b - v0);
      const bool ina = da <= 0.0, inb = db <= 0.0;
      if (ina && (closed || e == 0) && nout < kMaxPoly) out[nout++] = a;
      if (ina != inb && nout < kMaxPoly) out[nout++] = a + (da / (da - db)) * (b - a);
      if (!closed && inb && nout < kMaxPoly) out[nout++] = b;
    }
    cnt = nout;
    cur = 1 - cur;
  }
  double href = n.dot(ref[0]);
  for (int k = 1; k < nref; ++k) href = std::max(href, n.dot(ref[k]));
  int added = 0;
  for (int i = 0; i < cnt; ++i) {
    const Vector3 ps = buf[cur][i] - r_inc * n;  // incident surface point
    const double depth = href - n.dot(ps);
    if (depth > -margin) {
      if (m.n == kMaxManifold) reduce_manifold(m);
      m.add(ps + 0.5 * depth * n, depth), ++added;
    }
  }
  return added;
}

void reduce_manifold(Manifold& m) noexcept {
  if (m.n <= kMaxPairContacts) return;
  const Vector3& n = m.normal;
  int i0 = 0;
  for (int i = 1; i < m.n; ++i)
    if (m.depth[i] > m.depth[i0]) i0 = i;
  int i1 = i0 == 0 ? 1 : 0;
  double best = -1.0;
  for (int i = 0; i < m.n; ++i) {
    const Vector3 d = m.pos[i] - m.pos[i0];
    const double d2 = (d - d.dot(n) * n).squaredNorm();
    if (i != i0 && d2 > best) best = d2, i1 = i;
  }
  // the points giving the largest triangle on either side of the line i0-i1
  int i2 = -1, i3 = -1;
  double amax = 0.0, amin = 0.0;
  const Vector3 e = m.pos[i1] - m.pos[i0];
  for (int i = 0; i < m.n; ++i) {
    if (i == i0 || i == i1) continue;
    const double area = e.cross(m.pos[i] - m.pos[i0]).dot(n);
    if (area > amax) amax = area, i2 = i;
    if (area < amin) amin = area, i3 = i;
  }
  int keep[kMaxPairContacts] = {i0, i1, i2, i3};
  int nk = 0;
  Vector3 pos[kMaxPairContacts];
  double depth[kMaxPairContacts];
  for (int k = 0; k < kMaxPairContacts; ++k)
    if (keep[k] >= 0) pos[nk] = m.pos[keep[k]], depth[nk] = m.depth[keep[k]], ++nk;
  // collinear points: fill up with the next deepest ones not kept yet
  for (int i = 0; i < m.n && nk < kMaxPairContacts; ++i) {
    bool kept = false;
    for (int k = 0; k < kMaxPairContacts; ++k) kept = kept || keep[k] == i;
    if (!kept) pos[nk] = m.pos[i], depth[nk] = m.depth[i], ++nk;
  }
  for (int k = 0; k < nk; ++k) m.pos[k] = pos[k], m.depth[k] = depth[k];
  m.n = nk;
}

}  // namespace sinew::contact::detail
