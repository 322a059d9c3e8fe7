// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Replay: one self-contained HTML page showing a scene of primitive shapes in 3-D (three.js, bundled
// by the sinew_web target from web/src/replay.js), moved by recorded body poses, with play / pause,
// a time slider and an orbit camera. World frame z up (REP-103).
//
//   sinew::report::Replay r("UR5 joint step");
//   const int first = sinew::report::add_robot(r, model);  // body first + i is joint i (see below)
//   const int peg = r.add_body("peg");
//   r.add_shape(Shape::cylinder(0.01, 0.1, peg));                             // radius, length, body
//   r.add_shape(Shape::box({0.3, 0.3, 0.02}, -1, SE3(), "#b08d57"));          // static: half-extents
//   poses = data.oMi, then the peg's pose;   r.add_frame(t, poses);   // every sample
//   r.write("out/replay.html");
//
// Frames closer in time than 1 / max_rate (default 60 per second of recorded time) are dropped as
// they come (the last one is kept), so a 1 kHz run can add every tick. Poses are stored as float32.
#include <span>
#include <string>
#include <vector>

#include "sinew/model/model.hpp"
#include "sinew/report/report.hpp"

namespace sinew::report {

struct Shape {
  enum class Type : std::uint8_t { Box, Sphere, Cylinder, Capsule, Plane };
  Type type = Type::Box;
  /// box: half-extents; sphere: (radius, -, -); cylinder and capsule (along z, centred):
  /// (radius, length of the straight part, -); plane (the x-y plane of its frame): (half x, half y, -).
  Vector3 size = Vector3::Zero();
  int body = -1;              ///< index of the body it is fixed to, -1 for the world (static)
  SE3 placement;              ///< pose in the body frame (in the world when static)
  std::string color = "#9aa5b1";  ///< "#rrggbb"
  double opacity = 1.0;       ///< (0, 1]

  static Shape box(const Vector3& half_extents, int body = -1, const SE3& placement = {}, std::string color = "#9aa5b1");
  static Shape sphere(double radius, int body = -1, const SE3& placement = {}, std::string color = "#9aa5b1");
  static Shape cylinder(double radius, double length, int body = -1, const SE3& placement = {},
                        std::string color = "#9aa5b1");
  static Shape capsule(double radius, double length, int body = -1, const SE3& placement = {},
                       std::string color = "#9aa5b1");
  static Shape plane(double half_x, double half_y, int body = -1, const SE3& placement = {},
                     std::string color = "#9aa5b1");
};
const char* shape_type_name(Shape::Type t);

class Replay {
 public:
  explicit Replay(std::string title, double max_rate = 60.0);
  /// A new body; returns its index (0, 1, ...).
  int add_body(std::string name);
  int nbodies() const { return static_cast<int>(bodies_.size()); }
  /// Checks the shape (ArgumentError: unknown body, bad size, colour or opacity) and adds it.
  void add_shape(const Shape& shape);
  /// The world pose of every body at time t (seconds, non-decreasing), in body order.
  void add_frame(double t, std::span<const SE3> poses);
  /// Same, poses flat: for each body x, y, z, qx, qy, qz, qw (7 nbodies values).
  void add_frame(double t, const Eigen::Ref<const VectorX>& poses);

  /// A named interval of time, shown next to the time read-out while it lasts.
  void add_phase(std::string name, double t_start, double t_end);

  int nframes() const { return static_cast<int>(t_.size()) + (has_pending_ ? 1 : 0); }
  /// The whole page. Throws Error when the bundle is missing.
  std::string html() const;
  void write(const std::string& path) const;

 private:
  void push(double t, const float* pose, bool keep);
  std::string title_;
  double min_dt_;
  std::vector<std::string> bodies_;
  std::vector<Shape> shapes_;
  std::vector<Phase> phases_;
  std::vector<double> t_;
  std::vector<float> poses_;  ///< per kept frame, 7 nbodies floats
  std::vector<float> pending_, scratch_;
  double pending_t_ = 0.0;
  bool has_pending_ = false;
};

/// How add_robot draws a robot.
struct RobotStyle {
  double link_radius = 0.025;   ///< cylinder from each joint origin to its child's origin
  double joint_radius = 0.04;   ///< sphere at each joint origin
  std::string link_color = "#f28e2b", joint_color = "#4e79a7", geometry_color = "#9aa5b1";
  /// Also the box, cylinder and sphere geometries of the model: its visual ones, or its collision
  /// ones when it has no visual primitive (meshes are not drawn).
  bool geometries = true;
};

/// Adds one body per joint of the model (joint 0, the world, included) and returns the index of the
/// first, so that body first + i is joint i: data.oMi (after forward kinematics) is then the poses
/// of those bodies in order. Draws a cylinder from each joint origin to each child joint's origin
/// (and to the frames fixed on a leaf joint, such as a tool flange) and a sphere at each joint.
int add_robot(Replay& replay, const Model& model, const RobotStyle& style = {});

}  // namespace sinew::report
