// SPDX-License-Identifier: BSD-3-Clause
// ZMP from the centroidal momentum rate and from contact forces; the support polygon
// (locomotion/zmp.hpp).
#include "sinew/locomotion/zmp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sinew/dynamics/centroidal.hpp"

namespace sinew::locomotion {

using Vector2 = Eigen::Vector2d;

bool zmp_from_momentum_rate(const Vector3& com, const Vector3& dl, const Vector3& dk, double mass, const Vector3& gravity,
                            double z0, Vector3& p, double min_fz) noexcept {
  const Vector3 f = dl - mass * gravity;  // total contact force
  if (!(f.z() >= min_fz)) return false;
  const double h = com.z() - z0;
  p = Vector3(com.x() - (h * f.x() + dk.y()) / f.z(), com.y() - (h * f.y() - dk.x()) / f.z(), z0);
  return true;
}

bool multibody_zmp(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v, ConstVectorRef a, double z0, Vector3& p,
                   double min_fz) noexcept {
  const Force& drift = centroidal_momentum_time_variation(model, data, q, v);
  Vector6 dh = drift.vector();
  dh.noalias() += data.Ag * a;
  return zmp_from_momentum_rate(data.com[0], dh.head<3>(), dh.tail<3>(), data.mass[0], model.gravity.linear, z0, p, min_fz);
}

bool zmp_from_contact_forces(const Vector3* points, const Vector3* forces, int n, double z0, Vector3& p,
                             double min_fz) noexcept {
  double fz = 0, nx = 0, ny = 0;
  for (int i = 0; i < n; ++i) {
    const Vector3& r = points[i];
    const Vector3& f = forces[i];
    fz += f.z();
    nx += r.x() * f.z() - (r.z() - z0) * f.x();
    ny += r.y() * f.z() - (r.z() - z0) * f.y();
  }
  if (!(fz >= min_fz)) return false;
  p = Vector3(nx / fz, ny / fz, z0);
  return true;
}

bool zmp_from_wrenches(const Vector3* origins, const Vector6* wrenches, int n, double z0, Vector3& p,
                       double min_fz) noexcept {
  // The moment about p' = (p_x, p_y, z0) of a wrench [f; tau] at r is tau + (r - p') x f; its x and
  // y components summed over the wrenches vanish at the ZMP:
  //   sum tau_x + (r_y - p_y) f_z - (r_z - z0) f_y = 0,   sum tau_y - (r_x - p_x) f_z + (r_z - z0) f_x = 0
  double fz = 0, sx = 0, sy = 0;
  for (int i = 0; i < n; ++i) {
    const Vector3& r = origins[i];
    const Vector6& w = wrenches[i];
    fz += w[2];
    sx += r.x() * w[2] - (r.z() - z0) * w[0] - w[4];
    sy += r.y() * w[2] - (r.z() - z0) * w[1] + w[3];
  }
  if (!(fz >= min_fz)) return false;
  p = Vector3(sx / fz, sy / fz, z0);
  return true;
}

namespace {
double cross(const Vector2& o, const Vector2& a, const Vector2& b) noexcept {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}
}  // namespace

bool SupportPolygon::add_point(const Vector2& p) noexcept {
  if (npts_ >= kMaxPoints) return false;
  pts_[static_cast<std::size_t>(npts_++)] = p;
  return true;
}

bool SupportPolygon::add_sole(const SE3& M, double hx, double hy) noexcept {
  if (npts_ + 4 > kMaxPoints) return false;
  for (int sx = -1; sx <= 1; sx += 2)
    for (int sy = -1; sy <= 1; sy += 2) add_point(M.act(Vector3(sx * hx, sy * hy, 0.0)).head<2>());
  return true;
}

bool SupportPolygon::set_hull(const Vector2* points, int n) noexcept {
  clear();
  if (n > kMaxPoints) return false;
  for (int i = 0; i < n; ++i) pts_[static_cast<std::size_t>(i)] = points[i];
  npts_ = n;
  hull();
  return true;
}

void SupportPolygon::hull() noexcept {
  n_ = 0;
  if (npts_ == 0) return;
  auto* first = pts_.data();
  std::sort(first, first + npts_, [](const Vector2& a, const Vector2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  if (npts_ == 1) {
    v_[0] = pts_[0], n_ = 1;
    return;
  }
  // Andrew's monotone chain into v_ (at most npts_ + 1 entries while building, the last repeated).
  std::array<Vector2, 2 * kMaxPoints> h;
  int k = 0;
  for (int i = 0; i < npts_; ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], pts_[i]) <= 0) --k;
    h[k++] = pts_[i];
  }
  for (int i = npts_ - 2, t = k + 1; i >= 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], pts_[i]) <= 0) --k;
    h[k++] = pts_[i];
  }
  n_ = std::max(1, k - 1);
  if (n_ == 2 && (h[0] - h[1]).squaredNorm() == 0.0) n_ = 1;  // all points equal
  for (int i = 0; i < n_; ++i) v_[static_cast<std::size_t>(i)] = h[static_cast<std::size_t>(i)];
}

double SupportPolygon::margin(const Vector2& p) const noexcept {
  if (n_ == 0) return -std::numeric_limits<double>::infinity();
  if (n_ == 1) return -(p - v_[0]).norm();
  double dist = std::numeric_limits<double>::infinity();
  bool in = n_ >= 3;
  for (int i = 0; i < n_; ++i) {
    const Vector2 a = v_[static_cast<std::size_t>(i)], b = v_[static_cast<std::size_t>((i + 1) % n_)], e = b - a;
    if (cross(a, b, p) < 0) in = false;
    const double u = std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
    dist = std::min(dist, (a + u * e - p).norm());
  }
  return in ? dist : -dist;
}

Vector2 SupportPolygon::project(const Vector2& p) const noexcept {
  if (n_ == 0) return p;
  if (n_ == 1) return v_[0];
  if (margin(p) >= 0) return p;
  Vector2 best = v_[0];
  double dist = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n_; ++i) {
    const Vector2 a = v_[static_cast<std::size_t>(i)], b = v_[static_cast<std::size_t>((i + 1) % n_)], e = b - a;
    const double u = std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
    const Vector2 c = a + u * e;
    if ((c - p).norm() < dist) dist = (c - p).norm(), best = c;
  }
  return best;
}

double SupportPolygon::area() const noexcept {
  double s = 0;
  for (int i = 0; i < n_; ++i) {
    const Vector2& a = v_[static_cast<std::size_t>(i)];
    const Vector2& b = v_[static_cast<std::size_t>((i + 1) % n_)];
    s += a.x() * b.y() - a.y() * b.x();
  }
  return 0.5 * s;
}

}  // namespace sinew::locomotion
