// SPDX-License-Identifier: BSD-3-Clause
// A biped on flat ground in sinew's simulator, and the scenario-independent pieces of its loop
// (tools/biped_scene.hpp).
#include "tools/biped_scene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sinew/error.hpp"
#include "sinew/kinematics/center_of_mass.hpp"
#include "sinew/kinematics/forward.hpp"
#include "sinew/kinematics/jacobian.hpp"
#include "sinew/locomotion/zmp.hpp"
#include "sinew/model/configuration.hpp"
#include "sinew/model/srdf.hpp"
#include "sinew/sim/mjcf.hpp"
#include "sinew/sim/urdf_scene.hpp"
#include "sinew/spatial/se3_lie.hpp"

namespace sinew::tools {
namespace {

using Vector2 = Eigen::Vector2d;

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// The extreme points of a geom towards -z (world): the points of its surface that can be lowest.
// Sphere: its bottom; capsule: the bottoms of its two end spheres; box: its corners; cylinder: 16
// points of each rim; convex: its vertices. Planes have none.
void lowest_candidates(const contact::Geom& g, const SE3& X, const std::vector<contact::ConvexMesh>& meshes,
                       std::vector<Vector3>& out) {
  const Vector3 down(0, 0, -1), axis = X.rotation.col(2);
  switch (g.shape) {
    case contact::Shape::Plane: break;
    case contact::Shape::Sphere: out.push_back(X.translation + g.size[0] * down); break;
    case contact::Shape::Capsule:
      for (int s = -1; s <= 1; s += 2) out.push_back(X.translation + s * g.size[1] * axis + g.size[0] * down);
      break;
    case contact::Shape::Box:
      for (int i = 0; i < 8; ++i)
        out.push_back(X.act(Vector3((i & 1 ? 1 : -1) * g.size[0], (i & 2 ? 1 : -1) * g.size[1], (i & 4 ? 1 : -1) * g.size[2])));
      break;
    case contact::Shape::Cylinder:
      for (int s = -1; s <= 1; s += 2)
        for (int k = 0; k < 16; ++k) {
          const double a = 2.0 * 3.14159265358979323846 * k / 16;
          out.push_back(X.act(Vector3(g.size[0] * std::cos(a), g.size[0] * std::sin(a), s * g.size[1])));
        }
      break;
    case contact::Shape::Convex:
      if (g.mesh >= 0 && g.mesh < static_cast<int>(meshes.size()))
        for (const Vector3& v : meshes[static_cast<std::size_t>(g.mesh)].vertices) out.push_back(X.act(v));
      break;
  }
}

// The lowest candidate points of the geoms carried by joint `body` at the placements d.oMi.
std::vector<Vector3> body_low_points(const std::vector<contact::Geom>& geoms, const std::vector<contact::ConvexMesh>& meshes,
                                     const Data& d, int body) {
  std::vector<Vector3> pts;
  for (const contact::Geom& g : geoms)
    if (g.body == body && g.body != 0) lowest_candidates(g, d.oMi[static_cast<std::size_t>(g.body)] * g.placement, meshes, pts);
  return pts;
}

double min_z(const std::vector<Vector3>& pts) {
  double z = std::numeric_limits<double>::infinity();
  for (const Vector3& p : pts) z = std::min(z, p.z());
  return z;
}

// Bends the legs: the base lowered by dz (world z) with both feet held at their poses, in 20 steps
// of damped Gauss-Newton on the legs' joints (those supporting one foot only: the joints above both,
// such as a waist, and the base stay), kept in their limits. From straight legs, a singular start,
// small steps keep the knees bending the way their limits allow. False when the feet cannot be held
// (residual above 1e-8).
bool lower_base(const Model& m, VectorX& q, const int frames[2], double dz) {
  Data d(m);
  forward_kinematics(m, d, q);
  const SE3 target[2] = {update_frame_placement(m, d, frames[0]), update_frame_placement(m, d, frames[1])};
  MatrixX J(12, m.nv), Ji(6, m.nv);
  VectorX e(12);
  VectorX leg = VectorX::Zero(m.nv);  // 1 on the dofs of a joint that supports one foot only
  const int foot_joint[2] = {m.frames[static_cast<std::size_t>(frames[0])].parent_joint,
                             m.frames[static_cast<std::size_t>(frames[1])].parent_joint};
  for (int k = 0; k < 2; ++k) {
    const std::vector<int>& mine = m.supports[static_cast<std::size_t>(foot_joint[k])];
    const std::vector<int>& other = m.supports[static_cast<std::size_t>(foot_joint[1 - k])];
    for (int j : mine)
      if (std::find(other.begin(), other.end(), j) == other.end()) {
        const JointModel& jm = m.joints[static_cast<std::size_t>(j)];
        leg.segment(jm.idx_v, jm.nv).setOnes();
      }
  }
  const int steps = 20;
  for (int step = 1; step <= steps; ++step) {
    q[2] -= dz / steps;
    for (int it = 0; it < 100; ++it) {
      compute_joint_jacobians(m, d, q);
      for (int k = 0; k < 2; ++k) {
        const SE3 M = update_frame_placement(m, d, frames[k]);
        e.segment<6>(6 * k) = log6(target[k].actInv(M)).vector();
        Ji.setZero();
        frame_jacobian(m, d, frames[k], ReferenceFrame::Local, Ji);
        J.middleRows<6>(6 * k) = Ji;
      }
      if (e.norm() < 1e-10) break;
      J = J * leg.asDiagonal();
      const MatrixX A = J * J.transpose() + 1e-6 * MatrixX::Identity(12, 12);
      const VectorX dv = -J.transpose() * A.ldlt().solve(e);
      q = integrate(m, q, dv);
      q = q.cwiseMax(m.lower_position_limit).cwiseMin(m.upper_position_limit);
    }
  }
  return e.norm() < 1e-8;
}

}  // namespace

std::string find_body_containing(const sim::Scene& scene, const std::string& part, const std::string& option) {
  std::string found;
  for (const std::string& b : scene.body_names)
    if (b.find(part) != std::string::npos) {
      if (!found.empty())
        throw ArgumentError(option + ": bodies '" + found + "' and '" + b + "' both contain '" + part + "': name one");
      found = b;
    }
  if (found.empty()) throw ArgumentError(option + ": no body of " + scene.source + " has '" + part + "' in its name: name one");
  return found;
}


BipedScene build_biped_scene(const BipedSceneConfig& c) {
  const bool mjcf = ends_with(c.robot, ".xml");
  sim::Scene scene;
  VectorX q0;
  BipedFoot feet[2];
  std::string foot_names[2] = {c.left_foot, c.right_foot};
  const char* foot_option[2] = {"--left-foot", "--right-foot"};
  double ground_z = 0.0;
  if (mjcf) {
    sim::MjcfOptions mo;
    mo.keyframe = c.posture;
    scene = sim::load_mjcf(c.robot, mo);
    if (scene.model.njoints() < 2 || scene.model.joints[1].type != JointType::FreeFlyer)
      throw ArgumentError(c.robot + ": the robot's root must be a free joint");
    q0 = scene.q0;
    if (foot_names[0].empty()) foot_names[0] = find_body_containing(scene, "left_foot", "--left-foot");
    if (foot_names[1].empty()) foot_names[1] = find_body_containing(scene, "right_foot", "--right-foot");
    // the ground: the highest horizontal plane of the world
    bool have_ground = false;
    for (const contact::Geom& g : scene.geoms)
      if (g.body == 0 && g.shape == contact::Shape::Plane && g.placement.rotation.col(2).z() > 1.0 - 1e-9) {
        ground_z = have_ground ? std::max(ground_z, g.placement.translation.z()) : g.placement.translation.z();
        have_ground = true;
      }
    if (!have_ground) throw ArgumentError(c.robot + ": no horizontal ground plane (a plane geom of the world, normal +z)");
    // effort limits from the actuators; the loop drives the torques through them
    Model& m = scene.model;
    m.effort_limit = VectorX::Zero(m.nv);
    std::vector<int> per_dof(static_cast<std::size_t>(m.nv), 0);
    for (const sim::Actuator& a : scene.actuators) {
      if (a.type != sim::Actuator::Type::Torque)
        throw ArgumentError(c.robot + ": actuator '" + a.name + "' is a " + sim::actuator_type_name(a.type) +
                            " servo; the whole-body controller drives motor (torque) actuators only");
      if (++per_dof[static_cast<std::size_t>(a.dof)] > 1)
        throw ArgumentError(c.robot + ": actuator '" + a.name + "' shares its joint with another; one motor per joint");
      const double u = std::min(std::max(std::abs(a.ctrl_min), std::abs(a.ctrl_max)),
                                std::max(std::abs(a.force_min), std::abs(a.force_max)));
      m.effort_limit[a.dof] = std::abs(a.gear) * u;
    }
    if (!std::isfinite(m.effort_limit.tail(m.nv - 6).maxCoeff()))
      throw ArgumentError(c.robot + ": an actuator without a control or force range: its torque limit is unknown");
  } else {
    sim::UrdfSceneOptions so;
    so.free_flyer = true;
    so.material.mu_static = so.material.mu_kinetic = 1.0;
    so.material.softness.time_constant = 0.005;  // a stiff floor (MuJoCo's smallest advised solref at 1 ms is 2 dt)
    scene = sim::scene_from_urdf(c.robot, so);
    const Model& m0 = scene.model;
    q0 = c.srdf.empty() ? neutral(m0) : srdf_configuration(m0, c.srdf, c.posture.empty() ? "half_sitting" : c.posture);
    if (foot_names[0].empty()) foot_names[0] = "left_sole_link";
    if (foot_names[1].empty()) foot_names[1] = "right_sole_link";
    contact::Geom ground = scene.geoms.front();
    ground_z = ground.placement.translation.z();
    scene.geoms.clear();
    scene.meshes.clear();
    scene.geoms.push_back(ground);
    const double hz = 0.005;
    for (int i = 0; i < 2; ++i) {
      feet[i].frame = m0.frame_id(foot_names[i]);
      const Frame& f = m0.frames[static_cast<std::size_t>(feet[i].frame)];
      contact::Geom g;
      g.name = foot_names[i] + "_sole";
      g.shape = contact::Shape::Box;
      g.body = f.parent_joint;
      g.placement = f.placement * SE3(Matrix3::Identity(), Vector3(0, 0, hz));  // bottom face on the sole plane
      g.size = Vector3(c.sole_half_x, c.sole_half_y, hz);
      g.material = so.material;
      g.contype = 1, g.conaffinity = 2;
      scene.geoms.push_back(g);
      feet[i].half = Vector2(c.sole_half_x, c.sole_half_y);
    }
  }
  Model& m0 = scene.model;
  if (foot_names[0] == foot_names[1]) throw ArgumentError("--left-foot and --right-foot both name '" + foot_names[0] + "'");
  for (int i = 0; i < 2; ++i) {
    const int f = m0.find_frame(foot_names[i]);
    if (f < 0) m0.frame_id(foot_names[i]);  // throws, naming the closest frames
    feet[i].body = m0.frames[static_cast<std::size_t>(f)].parent_joint;
    if (feet[i].body == 0) throw ArgumentError(std::string(foot_option[i]) + ": '" + foot_names[i] + "' is fixed to the world");
  }
  {  // the start posture: lowered until the lower foot touches the ground; both must touch it
    Data d(m0);
    forward_kinematics(m0, d, q0);
    double low[2];
    for (int i = 0; i < 2; ++i) {
      low[i] = min_z(body_low_points(scene.geoms, scene.meshes, d, feet[i].body)) - ground_z;
      if (!std::isfinite(low[i]))
        throw ArgumentError(std::string(foot_option[i]) + ": body '" + foot_names[i] + "' has no collision geometry");
    }
    const double drop = std::min(low[0], low[1]);
    q0[2] -= drop;
    const double touch = 1e-3;  // m
    for (int i = 0; i < 2; ++i)
      if (low[i] - drop > touch)
        throw ArgumentError(std::string(foot_option[i]) + ": body '" + foot_names[i] + "' is " + std::to_string(low[i] - drop) +
                            " m above the ground at the start posture (a contact must touch it, within 1 mm) while '" +
                            foot_names[1 - i] + "' touches it");
    forward_kinematics(m0, d, q0);
    if (mjcf)  // the soles: the bounding rectangles of the feet's lowest points
      for (int i = 0; i < 2; ++i) {
        const int ff = m0.find_frame(foot_names[i]);
        const SE3 Mf = update_frame_placement(m0, d, ff);
        Vector3 x = Mf.rotation.col(0);
        x.z() = 0;
        if (x.norm() < 1e-6) throw ArgumentError(std::string(foot_option[i]) + ": body '" + foot_names[i] + "' has its x axis vertical");
        x.normalize();
        Matrix3 R;
        R << x, Vector3::UnitZ().cross(x), Vector3::UnitZ();
        Vector2 lo = Vector2::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
        for (const Vector3& p : body_low_points(scene.geoms, scene.meshes, d, feet[i].body)) {
          if (p.z() - ground_z > touch) continue;
          const Vector3 l = R.transpose() * p;
          lo = lo.cwiseMin(l.head<2>()), hi = hi.cwiseMax(l.head<2>());
        }
        feet[i].half = 0.5 * (hi - lo);
        if (!(feet[i].half.minCoeff() > c.cop_margin))
          throw ArgumentError(std::string(foot_option[i]) + ": body '" + foot_names[i] + "' touches the ground on a " +
                              std::to_string(2 * feet[i].half.x()) + " x " + std::to_string(2 * feet[i].half.y()) +
                              " m patch, too small for a sole (each side must exceed 2 x the 0.01 m CoP margin)");
        const Vector2 mid = 0.5 * (lo + hi);
        Vector3 centre = R * Vector3(mid.x(), mid.y(), 0.0);
        centre.z() = ground_z;  // on the contact plane
        const SE3 S(R, centre);
        Frame sole;
        sole.name = foot_names[i] + "_sole";
        sole.type = FrameType::Operational;
        sole.parent_joint = feet[i].body;
        sole.parent_frame = ff;
        sole.placement = d.oMi[static_cast<std::size_t>(feet[i].body)].actInv(S);
        m0.frames.push_back(sole);
        foot_names[i] = sole.name;
      }
  }
  for (int i = 0; i < 2; ++i) feet[i].frame = m0.frame_id(foot_names[i]);
  double fraction = 0.0;
  {
    // Straight legs (a joint between the base and a foot within 0.1 rad of a position limit, as
    // straight knees are) cannot lower the CoM and leave the joint no room: the start posture is
    // then bent first, the base lowered by crouch (default 5 %) of the CoM height, feet in place.
    bool straight = false;
    for (const BipedFoot& f : feet)
      for (int j : m0.supports[static_cast<std::size_t>(f.body)]) {
        const JointModel& jm = m0.joints[static_cast<std::size_t>(j)];
        if (jm.nq != 1) continue;
        const double qj = q0[jm.idx_q];
        if (qj - m0.lower_position_limit[jm.idx_q] < 0.1 || m0.upper_position_limit[jm.idx_q] - qj < 0.1) straight = true;
      }
    fraction = c.crouch >= 0 ? c.crouch : straight ? 0.05 : 0.0;
    if (fraction > 0) {
      Data d(m0);
      center_of_mass(m0, d, q0);
      const int frames[2] = {feet[0].frame, feet[1].frame};
      if (!lower_base(m0, q0, frames, fraction * (d.com[0].z() - ground_z)))
        throw ArgumentError("--crouch: cannot lower the base by " + std::to_string(fraction) +
                            " of the CoM height with the feet in place (the legs' joints cannot reach)");
    }
  }
  scene.q0 = q0, scene.v0 = VectorX::Zero(m0.nv);
  scene.options.dt = c.dt;
  BipedScene out;
  out.scene = std::move(scene);
  for (int i = 0; i < 2; ++i) out.feet[i] = feet[i], out.foot_names[i] = foot_names[i];
  out.ground_z = ground_z, out.mjcf = mjcf, out.crouch = fraction;
  return out;
}

BipedActuation::BipedActuation(const sim::Simulator& sim) {
  const Model& model = sim.model();
  mjcf_ = !sim.scene().actuators.empty();
  for (const sim::Actuator& a : sim.scene().actuators) motor_.emplace_back(a.dof, a.gear);
  for (int j = 1; j < model.njoints(); ++j) {
    const JointModel& jm = model.joints[static_cast<std::size_t>(j)];
    if (jm.nv == 1 && jm.nq == 1) passive_.emplace_back(jm.idx_v, jm.idx_q);
  }
  stiffness_ = sim.scene().stiffness.size() == model.nv ? sim.scene().stiffness : VectorX::Zero(model.nv);
  q_spring_ = sim.scene().q_spring.size() == model.nq ? sim.scene().q_spring : sim.scene().q0;
  effort_ = model.effort_limit, damping_ = model.damping;
  passive_tau_ = VectorX::Zero(model.nv - 6), cmd_ = VectorX::Zero(model.nv - 6);
}

void BipedActuation::before_tick(const sim::Simulator& sim, Model& cm) noexcept {
  for (const auto& [dof, iq] : passive_) {
    const double p = stiffness_[dof] * (sim.q()[iq] - q_spring_[iq]) + damping_[dof] * sim.v()[dof];
    passive_tau_[dof - 6] = p;
    cm.effort_limit[dof] = std::max(effort_[dof] - std::abs(p), 0.01 * effort_[dof]);
  }
}

void BipedActuation::apply(sim::Simulator& sim, const VectorX& tau) noexcept {
  const long na = cmd_.size();
  cmd_ = tau + passive_tau_;
  for (long j = 0; j < na; ++j) {
    const double lim = effort_[6 + j];
    cmd_[j] = std::clamp(cmd_[j], -lim, lim);
    if (lim > 0) torque_ratio_max = std::max(torque_ratio_max, std::abs(tau[j]) / lim);
    else if (tau[j] != 0.0) torque_ratio_max = std::numeric_limits<double>::infinity();
  }
  sim.joint_torque().setZero();
  if (mjcf_) {  // through the motors, which clamp to their ranges
    for (std::size_t u = 0; u < motor_.size(); ++u)
      sim.controls()[static_cast<Eigen::Index>(u)] = cmd_[motor_[u].first - 6] / motor_[u].second;
  } else {
    sim.joint_torque().tail(na) = cmd_;
  }
}

void push_base(sim::Simulator& sim, const Vector3& force) noexcept {
  const Quaternion qb(sim.q()[6], sim.q()[3], sim.q()[4], sim.q()[5]);
  sim.joint_torque().head<3>() += qb.toRotationMatrix().transpose() * force;
}

double body_normal_force(const sim::Simulator& sim, int body) noexcept {
  double fz = 0;
  for (int j = 0; j < sim.ncontacts(); ++j) {
    const contact::ContactPoint& cp = sim.contacts()[static_cast<std::size_t>(j)];
    const Vector3 f = sim.contact_force(j);  // on geom b
    if (cp.body_b == body) fz += f.z();
    else if (cp.body_a == body) fz -= f.z();
  }
  return fz;
}

void add_collision_shapes(report::Replay& rep, const std::vector<contact::Geom>& geoms, int first) {
  for (const contact::Geom& g : geoms) {
    if (g.body == 0) continue;
    const int b = first + g.body;
    report::Shape sh;
    switch (g.shape) {
      case contact::Shape::Box: sh = report::Shape::box(g.size, b, g.placement, "#455a64"); break;
      case contact::Shape::Sphere: sh = report::Shape::sphere(g.size[0], b, g.placement, "#455a64"); break;
      case contact::Shape::Capsule: sh = report::Shape::capsule(g.size[0], 2 * g.size[1], b, g.placement, "#455a64"); break;
      case contact::Shape::Cylinder: sh = report::Shape::cylinder(g.size[0], 2 * g.size[1], b, g.placement, "#455a64"); break;
      default: continue;  // planes, convex meshes: not drawn
    }
    sh.opacity = 0.5;
    rep.add_shape(sh);
  }
}

double hull_margin(const std::vector<Vector2>& pts, const Vector2& p) {
  locomotion::SupportPolygon s;
  s.set_hull(pts.data(), static_cast<int>(std::min<std::size_t>(pts.size(), locomotion::SupportPolygon::kMaxPoints)));
  return s.margin(p);
}

double percentile(std::vector<double> x, double p) {
  if (x.empty()) return 0.0;
  std::sort(x.begin(), x.end());
  return x[static_cast<std::size_t>(std::min<double>(static_cast<double>(x.size() - 1), p * static_cast<double>(x.size() - 1)))];
}

}  // namespace sinew::tools
