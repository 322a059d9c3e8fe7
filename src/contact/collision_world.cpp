// SPDX-License-Identifier: BSD-3-Clause
// CollisionWorld: pair filtering, the broad phase and the assembly of ContactPoints
// (contact/collision.hpp). Broad phase: sweep and prune (Baraff 1992; Cohen et al. 1995,
// "I-COLLIDE") on world AABBs along the axis where the geom centres spread most, the order kept
// from the previous call and repaired by insertion sort, so a resting scene costs O(n).
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "sinew/contact/collision.hpp"
#include "sinew/error.hpp"
#include "narrow.hpp"

namespace sinew::contact {

namespace {

std::string geom_label(const Geom& g, std::size_t i) {
  return "geom " + std::to_string(i) + (g.name.empty() ? std::string() : " '" + g.name + "'");
}

double bounding_radius_of(const Geom& g, const std::vector<ConvexMesh>& meshes) {
  const Vector3& s = g.size;
  switch (g.shape) {
    case Shape::Plane: return std::numeric_limits<double>::infinity();
    case Shape::Sphere: return s.x();
    case Shape::Box: return s.norm();
    case Shape::Capsule: return s.x() + s.y();
    case Shape::Cylinder: return std::hypot(s.x(), s.y());
    case Shape::Convex: {
      double r = 0.0;
      for (const Vector3& v : meshes[static_cast<std::size_t>(g.mesh)].vertices) r = std::max(r, v.norm());
      return r;
    }
  }
  return 0.0;
}

// Right-handed frame (n, t1, t2): t1 is the world x axis (y when n is near x) made orthogonal to n.
Matrix3 contact_frame(const Vector3& n) {
  const Vector3 e = std::abs(n.x()) < 0.9 ? Vector3::UnitX() : Vector3::UnitY();
  const Vector3 t1 = (e - e.dot(n) * n).normalized();
  Matrix3 F;
  F.col(0) = n, F.col(1) = t1, F.col(2) = n.cross(t1);
  return F;
}

}  // namespace

CollisionWorld::CollisionWorld(std::vector<Geom> geoms, std::vector<ConvexMesh> meshes, int max_contacts)
    : geoms_(std::move(geoms)), meshes_(std::move(meshes)), max_contacts_(max_contacts) {
  if (max_contacts < 1) throw ArgumentError("CollisionWorld: max_contacts must be at least 1, got " + std::to_string(max_contacts));
  for (std::size_t m = 0; m < meshes_.size(); ++m) {
    std::vector<Vector3>& v = meshes_[m].vertices;
    if (v.empty()) throw ArgumentError("CollisionWorld: mesh " + std::to_string(m) + " '" + meshes_[m].name + "' has no vertices");
    // repeated vertices (an STL lists each one once per triangle) only slow the support search
    auto less = [](const Vector3& a, const Vector3& b) { return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3); };
    std::sort(v.begin(), v.end(), less);
    v.erase(std::unique(v.begin(), v.end(), [](const Vector3& a, const Vector3& b) { return a == b; }), v.end());
  }
  const std::size_t n = geoms_.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Geom& g = geoms_[i];
    if (g.body < 0) throw ArgumentError("CollisionWorld: " + geom_label(g, i) + ": body must be >= 0");
    const int nsize = g.shape == Shape::Sphere ? 1 : g.shape == Shape::Box ? 3 : g.shape == Shape::Plane || g.shape == Shape::Convex ? 0 : 2;
    for (int k = 0; k < nsize; ++k)
      if (!(g.size[k] > 0.0)) throw ArgumentError("CollisionWorld: " + geom_label(g, i) + " (" + shape_name(g.shape) + "): size[" + std::to_string(k) + "] must be > 0");
    if (g.shape == Shape::Convex && (g.mesh < 0 || g.mesh >= static_cast<int>(meshes_.size())))
      throw ArgumentError("CollisionWorld: " + geom_label(g, i) + ": mesh index " + std::to_string(g.mesh) + " is not one of the " + std::to_string(meshes_.size()) + " meshes");
    if (!(g.margin >= 0.0)) throw ArgumentError("CollisionWorld: " + geom_label(g, i) + ": margin must be >= 0");
    if (!(g.gap >= 0.0 && g.gap <= g.margin))
      throw ArgumentError("CollisionWorld: " + geom_label(g, i) + ": gap must be in [0, margin] (got gap " + std::to_string(g.gap) +
                          ", margin " + std::to_string(g.margin) + ")");
    max_body_ = std::max(max_body_, g.body);
    radius_.push_back(bounding_radius_of(g, meshes_));
    (g.shape == Shape::Plane ? planes_ : movable_).push_back(static_cast<int>(i));
  }
  pose_.resize(n), lo_.resize(n), hi_.resize(n);
  for (auto& o : order_) o = movable_;
  build_filter();
}

CollisionWorld::CollisionWorld(const Model& model, std::vector<Geom> geoms, std::vector<ConvexMesh> meshes,
                               int max_contacts, bool filter_parent)
    : CollisionWorld(std::move(geoms), std::move(meshes), max_contacts) {
  set_model(model, filter_parent);
}

void CollisionWorld::set_model(const Model& model, bool filter_parent) {
  for (std::size_t i = 0; i < geoms_.size(); ++i)
    if (geoms_[i].body >= model.njoints())
      throw ArgumentError("CollisionWorld: " + geom_label(geoms_[i], i) + ": body " + std::to_string(geoms_[i].body) + " is not a joint of model '" + model.name + "' (" + std::to_string(model.njoints()) + " joints)");
  parent_body_.clear();
  if (filter_parent) {
    std::vector<bool> carries(static_cast<std::size_t>(model.njoints()), false);
    for (const Geom& g : geoms_) carries[static_cast<std::size_t>(g.body)] = true;
    parent_body_.assign(static_cast<std::size_t>(model.njoints()), 0);
    for (int j = 1; j < model.njoints(); ++j) {
      int p = model.joints[static_cast<std::size_t>(j)].parent;
      while (p > 0 && !carries[static_cast<std::size_t>(p)]) p = model.joints[static_cast<std::size_t>(p)].parent;
      parent_body_[static_cast<std::size_t>(j)] = p;
    }
  }
  build_filter();
}

void CollisionWorld::exclude_body_pair(int a, int b) {
  if (a < 0 || b < 0) throw ArgumentError("exclude_body_pair: body indices must be >= 0");
  excluded_.emplace_back(std::min(a, b), std::max(a, b));
  build_filter();
}

void CollisionWorld::build_filter() {
  const std::size_t n = geoms_.size();
  allowed_.assign(n * n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      const Geom &a = geoms_[i], &b = geoms_[j];
      bool ok = i != j && a.body != b.body && !(a.body == 0 && b.body == 0) &&
                ((a.contype & b.conaffinity) || (b.contype & a.conaffinity));
      const std::pair<int, int> key(std::min(a.body, b.body), std::max(a.body, b.body));
      ok = ok && std::find(excluded_.begin(), excluded_.end(), key) == excluded_.end();
      if (ok && !parent_body_.empty() && a.body > 0 && b.body > 0) {
        const auto pa = static_cast<std::size_t>(a.body), pb = static_cast<std::size_t>(b.body);
        const bool related = (pa < parent_body_.size() && parent_body_[pa] == b.body) ||
                             (pb < parent_body_.size() && parent_body_[pb] == a.body);
        ok = !related;
      }
      allowed_[i * n + j] = ok ? 1 : 0;
    }
  }
}

bool CollisionWorld::may_collide(int i, int j) const {
  const int n = ngeoms();
  if (i < 0 || j < 0 || i >= n || j >= n) throw ArgumentError("may_collide: geom index out of range [0, " + std::to_string(n) + ")");
  return allowed_[static_cast<std::size_t>(i * n + j)] != 0;
}

int CollisionWorld::detect(const Model&, const Data& data, std::span<ContactPoint> out) noexcept {
  return detect(std::span<const SE3>(data.oMi), out);
}

int CollisionWorld::detect(std::span<const SE3> oMi, std::span<ContactPoint> out) noexcept {
  overflow_ = false, narrow_pairs_ = 0;
  bad_input_ = max_body_ >= static_cast<int>(oMi.size());
  if (oMi.empty()) return 0;
  const int cap = std::min(max_contacts_, static_cast<int>(out.size()));
  const std::size_t ng = geoms_.size();
  // world poses and AABBs
  for (std::size_t i = 0; i < ng; ++i) {
    const Geom& g = geoms_[i];
    const SE3& X = g.body < static_cast<int>(oMi.size()) ? oMi[static_cast<std::size_t>(g.body)] : oMi[0];
    pose_[i] = X * g.placement;
    const Vector3& p = pose_[i].translation;
    const Matrix3& R = pose_[i].rotation;
    Vector3 ext;
    switch (g.shape) {
      case Shape::Box: ext = R.cwiseAbs() * g.size; break;
      case Shape::Capsule: ext = g.size.y() * R.col(2).cwiseAbs() + Vector3::Constant(g.size.x()); break;
      case Shape::Cylinder:
        for (int k = 0; k < 3; ++k) {
          const double az = R(k, 2);
          ext[k] = g.size.y() * std::abs(az) + g.size.x() * std::sqrt(std::max(0.0, 1.0 - az * az));
        }
        break;
      default: ext = Vector3::Constant(radius_[i]); break;  // sphere, convex (plane unused)
    }
    ext.array() += g.margin;
    lo_[i] = p - ext, hi_[i] = p + ext;
  }
  int n = 0;
  // planes against everything else
  for (const int ip : planes_) {
    const Vector3 nz = pose_[static_cast<std::size_t>(ip)].rotation.col(2);
    const Vector3& o = pose_[static_cast<std::size_t>(ip)].translation;
    for (const int ig : movable_) {
      if (!allowed_[static_cast<std::size_t>(ip) * ng + static_cast<std::size_t>(ig)]) continue;
      const double margin = std::max(geoms_[static_cast<std::size_t>(ip)].margin, geoms_[static_cast<std::size_t>(ig)].margin);
      if (nz.dot(pose_[static_cast<std::size_t>(ig)].translation - o) - radius_[static_cast<std::size_t>(ig)] >= margin) continue;
      n = narrow(std::min(ip, ig), std::max(ip, ig), out, n, cap);
      if (overflow_) return n;
    }
  }
  // sweep and prune along the axis of largest spread of the centres
  const std::size_t nm = movable_.size();
  if (nm < 2) return n;
  Vector3 mean = Vector3::Zero(), sq = Vector3::Zero();
  for (const int i : movable_) {
    const Vector3 c = 0.5 * (lo_[static_cast<std::size_t>(i)] + hi_[static_cast<std::size_t>(i)]);
    mean += c, sq += c.cwiseProduct(c);
  }
  const Vector3 var = sq / static_cast<double>(nm) - (mean / static_cast<double>(nm)).cwiseAbs2();
  int ax = 0;
  var.maxCoeff(&ax);
  std::vector<int>& ord = order_[ax];
  for (std::size_t k = 1; k < nm; ++k) {  // insertion sort from the previous order
    const int g = ord[k];
    const double key = lo_[static_cast<std::size_t>(g)][ax];
    std::size_t m = k;
    while (m > 0 && lo_[static_cast<std::size_t>(ord[m - 1])][ax] > key) ord[m] = ord[m - 1], --m;
    ord[m] = g;
  }
  for (std::size_t k = 0; k < nm; ++k) {
    const auto i = static_cast<std::size_t>(ord[k]);
    for (std::size_t l = k + 1; l < nm; ++l) {
      const auto j = static_cast<std::size_t>(ord[l]);
      if (lo_[j][ax] > hi_[i][ax]) break;
      if (!allowed_[i * ng + j]) continue;
      if ((lo_[j].array() > hi_[i].array()).any() || (lo_[i].array() > hi_[j].array()).any()) continue;
      n = narrow(static_cast<int>(std::min(i, j)), static_cast<int>(std::max(i, j)), out, n, cap);
      if (overflow_) return n;
    }
  }
  return n;
}

int CollisionWorld::narrow(int i, int j, std::span<ContactPoint> out, int n, int cap) noexcept {
  ++narrow_pairs_;
  const Geom &ga = geoms_[static_cast<std::size_t>(i)], &gb = geoms_[static_cast<std::size_t>(j)];
  auto posed = [&](const Geom& g, int k) {
    detail::Posed p;
    p.shape = g.shape, p.size = g.size;
    p.R = pose_[static_cast<std::size_t>(k)].rotation, p.p = pose_[static_cast<std::size_t>(k)].translation;
    if (g.shape == Shape::Convex) p.vertices = &meshes_[static_cast<std::size_t>(g.mesh)].vertices;
    return p;
  };
  detail::Manifold m;
  detail::collide(posed(ga, i), posed(gb, j), std::max(ga.margin, gb.margin), m);
  detail::reduce_manifold(m);
  if (m.n == 0) return n;
  // combined material of the pair (see the top of collision.hpp); a higher priority wins outright
  const bool a_wins = ga.priority > gb.priority, b_wins = gb.priority > ga.priority;
  const Material &ma = b_wins ? gb.material : ga.material, &mb = a_wins ? ga.material : gb.material;
  const double wsum = ga.solmix + gb.solmix;
  const double w = a_wins ? 1.0 : b_wins ? 0.0 : wsum > 0.0 ? ga.solmix / wsum : 0.5;
  Softness s;
  const Softness &sa = ma.softness, &sb = mb.softness;
  s.time_constant = w * sa.time_constant + (1 - w) * sb.time_constant;
  s.damping_ratio = w * sa.damping_ratio + (1 - w) * sb.damping_ratio;
  s.imp_min = w * sa.imp_min + (1 - w) * sb.imp_min;
  s.imp_max = w * sa.imp_max + (1 - w) * sb.imp_max;
  s.width = w * sa.width + (1 - w) * sb.width;
  s.midpoint = w * sa.midpoint + (1 - w) * sb.midpoint;
  s.power = w * sa.power + (1 - w) * sb.power;
  const Matrix3 F = contact_frame(m.normal);
  for (int k = 0; k < m.n; ++k) {
    if (n == cap) {
      overflow_ = true;
      return n;
    }
    ContactPoint& c = out[static_cast<std::size_t>(n++)];
    c.geom_a = i, c.geom_b = j, c.body_a = ga.body, c.body_b = gb.body;
    c.position = m.pos[k], c.normal = m.normal, c.frame = F, c.depth = m.depth[k];
    c.margin = std::max(ga.margin, gb.margin) - std::max(ga.gap, gb.gap);
    c.mu_static = std::max(ma.mu_static, mb.mu_static);
    c.mu_kinetic = std::max(ma.mu_kinetic, mb.mu_kinetic);
    c.restitution = std::max(ma.restitution, mb.restitution);
    c.softness = s;
  }
  return n;
}

namespace detail {

void collide(const Posed& a, const Posed& b, double margin, Manifold& m) noexcept {
  if (static_cast<int>(a.shape) > static_cast<int>(b.shape)) {
    collide(b, a, margin, m);
    m.normal = -m.normal;
    return;
  }
  switch (a.shape) {
    case Shape::Plane:
      switch (b.shape) {
        case Shape::Plane: return;
        case Shape::Sphere: return plane_sphere(a, b, margin, m);
        case Shape::Box: return plane_box(a, b, margin, m);
        case Shape::Capsule: return plane_capsule(a, b, margin, m);
        case Shape::Cylinder: return plane_cylinder(a, b, margin, m);
        case Shape::Convex: return plane_convex(a, b, margin, m);
      }
      return;
    case Shape::Sphere:
      if (b.shape == Shape::Sphere) return sphere_sphere(a, b, margin, m);
      if (b.shape == Shape::Box) return sphere_box(a, b, margin, m);
      if (b.shape == Shape::Capsule) return sphere_capsule(a, b, margin, m);
      return gjk_epa_pair(a, b, margin, m);
    case Shape::Box:
      if (b.shape == Shape::Box) return box_box(a, b, margin, m);
      return gjk_epa_pair(a, b, margin, m);
    case Shape::Capsule:
      if (b.shape == Shape::Capsule) return capsule_capsule(a, b, margin, m);
      return gjk_epa_pair(a, b, margin, m);
    default: return gjk_epa_pair(a, b, margin, m);
  }
}

}  // namespace detail

}  // namespace sinew::contact
