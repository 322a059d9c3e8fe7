// SPDX-License-Identifier: BSD-3-Clause
// Replay: bodies, shapes and recorded poses as one self-contained page (include/sinew/report/replay.hpp).
// The data block read by web/src/replay.js:
//   {kind: "replay", title, bodies: [name], shapes: [{type, size: [3], body, position: [3],
//    quaternion: [x, y, z, w], color, opacity}], phases: [{name, t_start, t_end}], t: base64 float64 (frames),
//    poses: base64 float32 (frames x bodies x [x, y, z, qx, qy, qz, qw])}
#include "sinew/report/replay.hpp"

#include <cmath>
#include <limits>

#include "page.hpp"
#include "sinew/error.hpp"
#include "sinew/report/report.hpp"

namespace sinew::report {

const char* shape_type_name(Shape::Type t) {
  switch (t) {
    case Shape::Type::Box: return "box";
    case Shape::Type::Sphere: return "sphere";
    case Shape::Type::Cylinder: return "cylinder";
    case Shape::Type::Capsule: return "capsule";
    case Shape::Type::Plane: return "plane";
  }
  return "?";
}

namespace {
Shape make(Shape::Type type, const Vector3& size, int body, const SE3& placement, std::string color) {
  Shape s;
  s.type = type, s.size = size, s.body = body, s.placement = placement, s.color = std::move(color);
  return s;
}
}  // namespace

Shape Shape::box(const Vector3& half_extents, int body, const SE3& placement, std::string color) {
  return make(Type::Box, half_extents, body, placement, std::move(color));
}
Shape Shape::sphere(double radius, int body, const SE3& placement, std::string color) {
  return make(Type::Sphere, {radius, 0.0, 0.0}, body, placement, std::move(color));
}
Shape Shape::cylinder(double radius, double length, int body, const SE3& placement, std::string color) {
  return make(Type::Cylinder, {radius, length, 0.0}, body, placement, std::move(color));
}
Shape Shape::capsule(double radius, double length, int body, const SE3& placement, std::string color) {
  return make(Type::Capsule, {radius, length, 0.0}, body, placement, std::move(color));
}
Shape Shape::plane(double half_x, double half_y, int body, const SE3& placement, std::string color) {
  return make(Type::Plane, {half_x, half_y, 0.0}, body, placement, std::move(color));
}

namespace {
Vector4 xyzw(const Matrix3& R) {
  Quaternion q(R);
  q.normalize();
  return q.coeffs();  // Eigen stores (x, y, z, w)
}

bool is_colour(const std::string& c) {
  if (c.size() != 7 || c[0] != '#') return false;
  for (std::size_t i = 1; i < 7; ++i)
    if (!std::isxdigit(static_cast<unsigned char>(c[i]))) return false;
  return true;
}

// Components of Shape::size each type uses; all must be > 0 (a capsule's length may be 0).
int used_sizes(Shape::Type t) {
  switch (t) {
    case Shape::Type::Box: return 3;
    case Shape::Type::Sphere: return 1;
    default: return 2;
  }
}
}  // namespace

Replay::Replay(std::string title, double max_rate) : title_(std::move(title)) {
  if (!(max_rate > 0.0) || !std::isfinite(max_rate)) throw ArgumentError("replay: max_rate must be finite and > 0");
  min_dt_ = 1.0 / max_rate;
}

int Replay::add_body(std::string name) {
  if (nframes() > 0) throw ArgumentError("replay: body '" + name + "' added after the first frame");
  bodies_.push_back(std::move(name));
  return nbodies() - 1;
}

void Replay::add_shape(const Shape& s) {
  const std::string what = std::string("replay: ") + shape_type_name(s.type) + " shape";
  if (s.body < -1 || s.body >= nbodies())
    throw ArgumentError(what + " on body " + std::to_string(s.body) + ", but there are " + std::to_string(nbodies()) +
                        " bodies (-1 is the world)");
  for (int i = 0; i < used_sizes(s.type); ++i) {
    const bool zero_ok = s.type == Shape::Type::Capsule && i == 1;
    if (!std::isfinite(s.size[i]) || s.size[i] < 0.0 || (s.size[i] == 0.0 && !zero_ok))
      throw ArgumentError(what + ": size[" + std::to_string(i) + "] must be finite and > 0");
  }
  if (!is_colour(s.color)) throw ArgumentError(what + ": colour '" + s.color + "' is not #rrggbb");
  if (!(s.opacity > 0.0 && s.opacity <= 1.0)) throw ArgumentError(what + ": opacity must be in (0, 1]");
  if (!s.placement.rotation.allFinite() || !s.placement.translation.allFinite())
    throw ArgumentError(what + ": placement must be finite");
  shapes_.push_back(s);
}

void Replay::add_phase(std::string name, double t_start, double t_end) {
  Phase p{std::move(name), t_start, t_end};
  detail::check_phase(p);
  phases_.push_back(std::move(p));
}

void Replay::push(double t, const float* pose, bool keep) {
  const std::size_t n = 7 * bodies_.size();
  if (keep) {
    t_.push_back(t);
    poses_.insert(poses_.end(), pose, pose + n);
    has_pending_ = false;
  } else {
    pending_.assign(pose, pose + n);
    pending_t_ = t;
    has_pending_ = true;
  }
}

void Replay::add_frame(double t, const Eigen::Ref<const VectorX>& poses) {
  if (poses.size() != 7 * nbodies())
    throw ArgumentError("replay: a frame has " + std::to_string(poses.size()) + " pose values, expected 7 x " +
                        std::to_string(nbodies()) + " bodies");
  detail::check_finite(t, "replay: frame time");
  if (!poses.allFinite()) throw ArgumentError("replay: frame at t = " + std::to_string(t) + " has a non-finite pose");
  const double last = has_pending_ ? pending_t_ : (t_.empty() ? -std::numeric_limits<double>::infinity() : t_.back());
  if (t < last) throw ArgumentError("replay: frame time " + std::to_string(t) + " is before the previous one");
  scratch_.resize(static_cast<std::size_t>(poses.size()));
  for (Eigen::Index i = 0; i < poses.size(); ++i) scratch_[static_cast<std::size_t>(i)] = static_cast<float>(poses[i]);
  // keep it when it is at least 1 / max_rate after the last kept frame (1e-9 s of rounding allowed)
  push(t, scratch_.data(), t_.empty() || t - t_.back() >= min_dt_ - 1e-9);
}

void Replay::add_frame(double t, std::span<const SE3> poses) {
  if (poses.size() != bodies_.size())
    throw ArgumentError("replay: a frame has " + std::to_string(poses.size()) + " poses for " +
                        std::to_string(nbodies()) + " bodies");
  VectorX flat(7 * nbodies());
  for (std::size_t b = 0; b < poses.size(); ++b) {
    flat.segment<3>(static_cast<Eigen::Index>(7 * b)) = poses[b].translation;
    flat.segment<4>(static_cast<Eigen::Index>(7 * b + 3)) = xyzw(poses[b].rotation);
  }
  add_frame(t, flat);
}

std::string Replay::html() const {
  nlohmann::json shapes = nlohmann::json::array();
  for (const Shape& s : shapes_) {
    const Vector3& p = s.placement.translation;
    const Vector4 q = xyzw(s.placement.rotation);
    shapes.push_back({{"type", shape_type_name(s.type)}, {"size", {s.size[0], s.size[1], s.size[2]}}, {"body", s.body},
                      {"position", {p[0], p[1], p[2]}}, {"quaternion", {q[0], q[1], q[2], q[3]}},
                      {"color", s.color}, {"opacity", s.opacity}});
  }
  std::vector<double> t = t_;
  std::vector<float> poses = poses_;
  if (has_pending_) {
    t.push_back(pending_t_);
    poses.insert(poses.end(), pending_.begin(), pending_.end());
  }
  const nlohmann::json data = {{"kind", "replay"}, {"title", title_}, {"bodies", bodies_}, {"shapes", shapes},
                               {"phases", detail::phases_json(phases_)},
                               {"t", detail::base64_f64(t)}, {"poses", detail::base64_f32(poses)}};
  return detail::page(title_, data, "replay.bundle.js");
}

void Replay::write(const std::string& path) const { detail::write_file(path, html()); }

}  // namespace sinew::report
