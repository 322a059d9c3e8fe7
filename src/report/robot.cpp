// SPDX-License-Identifier: BSD-3-Clause
// A robot drawn with primitive shapes for the replay (include/sinew/report/replay.hpp, add_robot):
// links as cylinders between joint origins, joints as spheres, and the model's own box, cylinder
// and sphere geometries (visual, else collision), each fixed to the body of its joint.
#include <algorithm>

#include "sinew/report/replay.hpp"

namespace sinew::report {

namespace {
// A cylinder along the segment a -> b (both in the body frame); none when they coincide.
void add_segment(Replay& r, int body, const Vector3& a, const Vector3& b, const RobotStyle& st) {
  const Vector3 d = b - a;
  if (d.norm() < 1e-6) return;
  const SE3 X(Quaternion::FromTwoVectors(Vector3::UnitZ(), d).toRotationMatrix(), 0.5 * (a + b));
  r.add_shape(Shape::cylinder(st.link_radius, d.norm(), body, X, st.link_color));
}

void add_geometries(Replay& r, const Model& m, int first, const RobotStyle& st) {
  auto primitive = [](const Geometry& g) { return g.shape != Geometry::Shape::Mesh; };
  const bool any_visual = std::any_of(m.geometries.begin(), m.geometries.end(),
                                      [&](const Geometry& g) { return primitive(g) && !g.collision; });
  for (const Geometry& g : m.geometries) {
    if (!primitive(g) || g.collision == any_visual) continue;
    const int body = first + g.parent_joint;
    switch (g.shape) {
      case Geometry::Shape::Box: r.add_shape(Shape::box(0.5 * g.size, body, g.placement, st.geometry_color)); break;
      case Geometry::Shape::Cylinder:
        r.add_shape(Shape::cylinder(g.size[0], g.size[1], body, g.placement, st.geometry_color));
        break;
      default: r.add_shape(Shape::sphere(g.size[0], body, g.placement, st.geometry_color)); break;
    }
  }
}
}  // namespace

int add_robot(Replay& r, const Model& m, const RobotStyle& st) {
  const int first = r.nbodies();
  for (const JointModel& j : m.joints) r.add_body(j.name);
  std::vector<bool> leaf(m.joints.size(), true);
  for (int i = 1; i < m.njoints(); ++i) {
    const JointModel& j = m.joints[static_cast<std::size_t>(i)];
    leaf[static_cast<std::size_t>(j.parent)] = false;
    add_segment(r, first + j.parent, Vector3::Zero(), j.placement.translation, st);
    r.add_shape(Shape::sphere(st.joint_radius, first + i, SE3(), st.joint_color));
  }
  // leaf joints: a segment to each distinct frame fixed on them (a flange, a tool tip)
  std::vector<std::pair<int, Vector3>> drawn;
  for (const Frame& f : m.frames) {
    if (f.type != FrameType::FixedJoint || f.parent_joint == 0 || !leaf[static_cast<std::size_t>(f.parent_joint)])
      continue;
    const Vector3& p = f.placement.translation;
    const bool seen = std::any_of(drawn.begin(), drawn.end(), [&](const auto& d) {
      return d.first == f.parent_joint && (d.second - p).norm() < 1e-6;
    });
    if (seen) continue;
    drawn.emplace_back(f.parent_joint, p);
    add_segment(r, first + f.parent_joint, Vector3::Zero(), p, st);
  }
  if (st.geometries) add_geometries(r, m, first, st);
  return first;
}

}  // namespace sinew::report
