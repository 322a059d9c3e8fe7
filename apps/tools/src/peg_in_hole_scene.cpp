// SPDX-License-Identifier: BSD-3-Clause
// The peg-in-hole scene: the Panda holding a peg, the table and the block with a square hole
// (include/tools/peg_in_hole.hpp).
#include <random>

#include "tools/peg_in_hole.hpp"
#include "sinew/error.hpp"
#include "sinew/sim/urdf_scene.hpp"

namespace sinew::demo {

namespace {
constexpr double kPegHalf = 0.01, kPegHalfLength = 0.05, kBlockHalf = 0.06, kFriction = 0.3;

contact::Geom box(const std::string& name, const Vector3& center, const Vector3& half, int body = 0) {
  contact::Geom g;
  g.name = name;
  g.shape = contact::Shape::Box;
  g.body = body;
  g.placement.translation = center;
  g.size = half;
  g.material.mu_static = g.material.mu_kinetic = kFriction;
  return g;
}
}  // namespace

sim::Scene make_scene(const PegInHoleConfig& c, Vector3* true_hole) {
  if (!(c.clearance > 0) || !(c.block_height > c.required_depth) || !(c.dt > 0) || !(c.duration > 0) || !(c.max_offset >= 0))
    throw ArgumentError("peg in hole: need clearance > 0, block height > required depth, dt > 0, duration > 0");
  sim::UrdfSceneOptions o;
  o.free_flyer = false;
  o.material.mu_static = o.material.mu_kinetic = kFriction;
  sim::Scene s = sim::scene_from_urdf(c.model_path, o);
  const Model& m = s.model;
  const int peg = m.find_frame("peg"), tip = m.find_frame("peg_tip");
  if (peg < 0 || tip < 0) throw ModelError(c.model_path, "frames 'peg', 'peg_tip'", "missing: the demo needs the Panda holding a peg (models/panda_peg.urdf)");
  s.name = "peg in hole";
  // the hole's true centre: the estimate, a seeded offset, and the test's shift
  Vector3 hole = c.hole + c.hole_shift;
  if (c.seed != 0) {
    std::mt19937_64 rng(c.seed);
    std::uniform_real_distribution<double> u(-c.max_offset, c.max_offset);
    hole.x() += u(rng);
    hole.y() += u(rng);
  }
  hole.z() = 0.0;
  if (true_hole) *true_hole = hole;
  // only the peg collides; the ground is the table top
  contact::Geom ground = s.geoms.front();
  ground.material.mu_static = ground.material.mu_kinetic = kFriction;
  ground.contype = ground.conaffinity = 1;
  s.geoms.clear();
  s.geoms.push_back(ground);
  contact::Geom p = box("peg", Vector3::Zero(), Vector3(kPegHalf, kPegHalf, kPegHalfLength), m.frames[peg].parent_joint);
  p.placement = m.frames[peg].placement;
  p.margin = p.gap = 5e-4;  // reported within 0.5 mm, acting at contact (see peg_in_hole.hpp)
  s.geoms.push_back(p);
  const double h = kPegHalf + c.clearance, H = c.block_height, wall = 0.5 * (kBlockHalf - h), mid = 0.5 * (kBlockHalf + h);
  s.geoms.push_back(box("block_px", hole + Vector3(mid, 0, 0.5 * H), Vector3(wall, kBlockHalf, 0.5 * H)));
  s.geoms.push_back(box("block_nx", hole + Vector3(-mid, 0, 0.5 * H), Vector3(wall, kBlockHalf, 0.5 * H)));
  s.geoms.push_back(box("block_py", hole + Vector3(0, mid, 0.5 * H), Vector3(h, wall, 0.5 * H)));
  s.geoms.push_back(box("block_ny", hole + Vector3(0, -mid, 0.5 * H), Vector3(h, wall, 0.5 * H)));
  // the Panda's "ready" posture, at rest; peg vertical above the table
  if (m.nq != 7) throw ModelError(c.model_path, "robot", "the demo needs the 7-joint Panda (models/panda_peg.urdf)");
  s.q0 = VectorX::Zero(m.nq);
  s.q0 << 0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785;
  s.v0 = VectorX::Zero(m.nv);
  s.options.dt = c.dt;
  s.options.solver.type = c.solver;
  s.options.max_contacts = 64;
  s.actuators.clear();
  return s;
}

}  // namespace sinew::demo
