// SPDX-License-Identifier: BSD-3-Clause
// Scene helpers (include/sinew/sim/scene.hpp).
#include "sinew/sim/scene.hpp"

#include <cmath>

#include "sinew/error.hpp"

namespace sinew::sim {

const char* integrator_name(Integrator i) {
  switch (i) {
    case Integrator::Euler: return "euler";
    case Integrator::RK4: return "rk4";
    case Integrator::Implicit: return "implicit";
  }
  return "?";
}

Integrator integrator_from_name(const std::string& n) {
  for (Integrator i : {Integrator::Euler, Integrator::RK4, Integrator::Implicit})
    if (n == integrator_name(i)) return i;
  throw ArgumentError("unknown integrator '" + n + "' (euler, rk4, implicit)");
}

contact::SolverType solver_from_name(const std::string& n) {
  for (contact::SolverType t : {contact::SolverType::Convex, contact::SolverType::PGS, contact::SolverType::Lemke})
    if (n == contact::solver_type_name(t)) return t;
  throw ArgumentError("unknown solver '" + n + "' (convex, pgs, lemke)");
}

const char* actuator_type_name(Actuator::Type t) {
  switch (t) {
    case Actuator::Type::Torque: return "torque";
    case Actuator::Type::Position: return "position";
    case Actuator::Type::Velocity: return "velocity";
  }
  return "?";
}

int Scene::find_geom(const std::string& n) const {
  for (std::size_t i = 0; i < geoms.size(); ++i)
    if (geoms[i].name == n) return static_cast<int>(i);
  return -1;
}

int Scene::find_body(const std::string& n) const {
  for (std::size_t i = 0; i < body_names.size(); ++i)
    if (body_names[i] == n) return static_cast<int>(i);
  return -1;
}

VectorX Scene::apply_keyframe(const std::string& n) {
  for (const Keyframe& k : keyframes)
    if (k.name == n) {
      q0 = k.q, v0 = k.v;
      return k.ctrl;
    }
  std::string names;
  for (const Keyframe& k : keyframes) names += (names.empty() ? "" : ", ") + k.name;
  throw ArgumentError("scene '" + name + "' has no keyframe '" + n + "' (keyframes: " + (names.empty() ? "none" : names) + ")");
}

namespace {
// The free joint carrying a scene body, its rotation at q0 and the body frame's placement in it.
const JointModel& free_joint(const Scene& s, const std::string& body, Matrix3& R, const Frame*& f) {
  const int b = s.find_body(body);
  if (b < 0) throw ArgumentError("scene '" + s.name + "' has no body '" + body + "'");
  f = &s.model.frames[static_cast<std::size_t>(s.body_frames[static_cast<std::size_t>(b)])];
  const JointModel& j = s.model.joints[static_cast<std::size_t>(f->parent_joint)];
  if (j.type != JointType::FreeFlyer || j.parent != 0)
    throw ArgumentError("body '" + body + "' is not a free body (its velocity is set through its joints)");
  const VectorX& q0 = s.q0;
  R = Quaternion(q0[j.idx_q + 6], q0[j.idx_q + 3], q0[j.idx_q + 4], q0[j.idx_q + 5]).normalized().toRotationMatrix();
  return j;
}
}  // namespace

void Scene::body_velocity(const std::string& body, Vector3& lin, Vector3& ang) const {
  Matrix3 R;
  const Frame* f = nullptr;
  const JointModel& j = free_joint(*this, body, R, f);
  ang = R * v0.segment<3>(j.idx_v + 3);
  lin = R * v0.segment<3>(j.idx_v) + ang.cross(R * f->placement.translation);
}

void Scene::set_body_velocity(const std::string& body, const Vector3& lin, const Vector3& ang) {
  Matrix3 R;
  const Frame* pf = nullptr;
  const JointModel& j = free_joint(*this, body, R, pf);
  const Frame& f = *pf;
  // velocity of the joint origin, from the body frame origin's: v_j = v_b + w x (p_j - p_b)
  const Vector3 v_joint = lin + ang.cross(-(R * f.placement.translation));
  v0.segment<3>(j.idx_v) = R.transpose() * v_joint;
  v0.segment<3>(j.idx_v + 3) = R.transpose() * ang;
}

void Scene::validate() const {
  const std::string src = source.empty() ? name : source;
  if (q0.size() != model.nq) throw ModelError(src, "initial state", "q0 has " + std::to_string(q0.size()) + " entries, nq is " + std::to_string(model.nq));
  if (v0.size() != model.nv) throw ModelError(src, "initial state", "v0 has " + std::to_string(v0.size()) + " entries, nv is " + std::to_string(model.nv));
  if (q_ref.size() != 0 && q_ref.size() != model.nq)
    throw ModelError(src, "q_ref", "has " + std::to_string(q_ref.size()) + " entries, nq is " + std::to_string(model.nq));
  if (!q0.allFinite() || !v0.allFinite()) throw ModelError(src, "initial state", "q0 or v0 is not finite");
  if (stiffness.size() != model.nv || q_spring.size() != model.nq) throw ModelError(src, "joint springs", "sizes differ from nv / nq");
  if (!(options.dt > 0) || !std::isfinite(options.dt)) throw ModelError(src, "options", "the time step must be positive");
  if (options.max_contacts < 1) throw ModelError(src, "options", "the contact capacity must be at least 1");
  for (const Actuator& a : actuators) {
    if (a.dof < 0 || a.dof >= model.nv) throw ModelError(src, "actuator '" + a.name + "'", "dof out of range");
    if (a.ctrl_min > a.ctrl_max || a.force_min > a.force_max) throw ModelError(src, "actuator '" + a.name + "'", "empty range");
  }
  for (const contact::Geom& g : geoms) {
    const std::string e = "geom '" + g.name + "'";
    if (g.body < 0 || g.body >= model.njoints()) throw ModelError(src, e, "body out of range");
    if (!g.size.allFinite() || !g.placement.translation.allFinite() || !g.placement.rotation.allFinite())
      throw ModelError(src, e, "size or placement is not finite");
    const contact::Material& m = g.material;
    if (!(m.mu_static >= 0) || !(m.mu_kinetic >= 0) || !std::isfinite(m.mu_static) || !std::isfinite(m.mu_kinetic))
      throw ModelError(src, e, "friction must be a finite number >= 0");
    if (!(m.restitution >= 0) || !std::isfinite(m.restitution)) throw ModelError(src, e, "restitution must be a finite number >= 0");
    const contact::Softness& k = m.softness;
    for (double x : {k.time_constant, k.damping_ratio})
      if (!std::isfinite(x)) throw ModelError(src, e, "solref is not finite");
    for (double x : {k.imp_min, k.imp_max, k.width, k.midpoint, k.power})
      if (!std::isfinite(x)) throw ModelError(src, e, "solimp is not finite");
  }
  for (int j = 1; j < model.njoints(); ++j) {
    const JointModel& jm = model.joints[static_cast<std::size_t>(j)];
    if (!jm.placement.translation.allFinite() || !jm.placement.rotation.allFinite() || !jm.axis.allFinite())
      throw ModelError(src, "joint '" + jm.name + "'", "placement or axis is not finite");
    const Inertia& I = model.inertias[static_cast<std::size_t>(j)];
    if (!std::isfinite(I.mass) || !I.lever.allFinite() || !I.inertia.allFinite())
      throw ModelError(src, "joint '" + jm.name + "'", "the body's inertia is not finite");
  }
  if (body_names.size() != body_frames.size()) throw ModelError(src, "bodies", "names and frames differ in number");
}

}  // namespace sinew::sim
