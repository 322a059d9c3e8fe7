// SPDX-License-Identifier: BSD-3-Clause
// The time-stepping simulator (include/sinew/sim/simulator.hpp): one step of semi-implicit Euler
// with contacts (Stewart and Trinkle 1996; Anitescu and Potra 1997; the contact problem of
// contact/problem.hpp), and RK4 / implicit-in-velocity steps for contact-free scenes.
#include "sinew/sim/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "sinew/dynamics/aba.hpp"
#include "sinew/dynamics/cholesky.hpp"
#include "sinew/dynamics/crba.hpp"
#include "sinew/dynamics/energy.hpp"
#include "sinew/dynamics/rnea.hpp"
#include "sinew/dynamics/rnea_derivatives.hpp"
#include "sinew/error.hpp"
#include "sinew/kinematics/forward.hpp"
#include "sinew/kinematics/jacobian.hpp"

namespace sinew::sim {

const char* to_string(StepStatus s) {
  switch (s) {
    case StepStatus::Running: return "running";
    case StepStatus::NonFinite: return "non-finite state";
    case StepStatus::MassMatrix: return "mass matrix not positive definite";
    case StepStatus::EnergyGrowth: return "energy growth";
    case StepStatus::SolverFailure: return "contact solver failure";
    case StepStatus::TooManyContacts: return "too many contacts";
    case StepStatus::DeepPenetration: return "deep penetration";
  }
  return "?";
}

namespace {
int nonzero_or(int n, int fallback) { return n > 0 ? n : fallback; }

double size_of(const contact::Geom& g, const std::vector<contact::ConvexMesh>& meshes) {
  switch (g.shape) {
    case contact::Shape::Plane: return std::numeric_limits<double>::infinity();
    case contact::Shape::Sphere:
    case contact::Shape::Capsule: return g.size[0];
    case contact::Shape::Cylinder: return std::min(g.size[0], g.size[1]);
    case contact::Shape::Box: return g.size.minCoeff();
    case contact::Shape::Convex: {
      if (g.mesh < 0 || g.mesh >= static_cast<int>(meshes.size())) break;
      const auto& vs = meshes[static_cast<std::size_t>(g.mesh)].vertices;
      if (vs.empty()) break;
      Vector3 lo = vs.front(), hi = vs.front();
      for (const Vector3& x : vs) lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
      return 0.5 * (hi - lo).minCoeff();
    }
  }
  return std::numeric_limits<double>::infinity();
}
}  // namespace

Simulator::Simulator(Scene scene)
    : scene_((scene.validate(), std::move(scene))),
      data_(scene_.model),
      world_(scene_.model, scene_.geoms, scene_.meshes, nonzero_or(scene_.options.max_contacts, 1), scene_.filter_parent),
      ws_(scene_.model, scene_.options.max_contacts),
      stepper_(scene_.model) {
  const Model& m = scene_.model;
  for (const auto& [a, b] : scene_.excluded_bodies) world_.exclude_body_pair(a, b);
  if (scene_.q_ref.size() == m.nq) contact::set_reference_configuration(m, scene_.q_ref, ws_);
  // joint dry friction as constraints of the convex solver (SolverOptions::joint_friction)
  const contact::SolverOptions& so = scene_.options.solver;
  solver_friction_ = scene_.options.integrator == Integrator::Euler && so.type == contact::SolverType::Convex &&
                     so.joint_friction && !ws_.friction_dofs.empty();
  if (scene_.options.contacts)
    for (int i = 0; i < world_.ngeoms() && !collide_; ++i)
      for (int j = i + 1; j < world_.ngeoms() && !collide_; ++j) collide_ = world_.may_collide(i, j);
  if (collide_ && scene_.options.integrator != Integrator::Euler)
    throw ModelError(scene_.source.empty() ? scene_.name : scene_.source, "options",
                     std::string("the ") + integrator_name(scene_.options.integrator) +
                         " integrator is for contact-free scenes; this one has colliding geoms (use euler)");
  contacts_.resize(static_cast<std::size_t>(scene_.options.max_contacts));
  for (int i = 1; i < m.njoints(); ++i) {
    const JointModel& j = m.joints[static_cast<std::size_t>(i)];
    if (j.nv == 1 && j.nq == 1) scalar_dofs_.emplace_back(j.idx_v, j.idx_q);
  }
  for (const contact::Geom& g : scene_.geoms) geom_size_.push_back(size_of(g, scene_.meshes));
  const int nv = m.nv, nq = m.nq;
  ctrl_ = VectorX::Zero(static_cast<Eigen::Index>(scene_.actuators.size()));
  tau_user_ = VectorX::Zero(nv);
  f_.resize(nv), D_.resize(nv), v_free_.resize(nv), dv_.resize(nv), q_next_.resize(nq);
  v_next_.resize(nv), a0_.resize(nv);
  A_.resize(nv, nv);
  lu_ = Eigen::PartialPivLU<MatrixX>(nv);
  // soft joint limits act on the joint's diagonal mass at the initial configuration
  limit_mass_ = crba(m, data_, scene_.q0).diagonal();
  reset();
}

Simulator::~Simulator() = default;

void Simulator::reset() {
  q_ = scene_.q0;
  v_ = scene_.v0;
  ctrl_.setZero();
  tau_user_.setZero();
  t_ = 0.0;
  steps_ = 0, failed_step_ = -1, total_contacts_ = 0, nc_ = 0;
  max_penetration_ = 0.0;
  deep_a_ = deep_b_ = -1, deep_depth_ = 0.0;
  status_ = StepStatus::Running;
  ws_.nc = 0, ws_.nc_prev = 0;
  energy0_ = energy();
  energy_bound_ = scene_.options.energy_growth *
                  (std::abs(energy0_) + scene_.model.total_mass() * scene_.model.gravity.linear.norm() * 1.0);
}

void Simulator::set_state(ConstVectorRef q, ConstVectorRef v, double t) {
  const Model& m = scene_.model;
  m.check_q(q.size());
  m.check_v(v.size(), "v");
  const auto joint_of = [&](Eigen::Index i, bool in_q) -> std::string {
    for (int k = 1; k < m.njoints(); ++k) {
      const JointModel& j = m.joints[static_cast<std::size_t>(k)];
      const int start = in_q ? j.idx_q : j.idx_v, n = in_q ? j.nq : j.nv;
      if (i >= start && i < start + n) return " (joint '" + m.joints[static_cast<std::size_t>(k)].name + "')";
    }
    return "";
  };
  const auto number = [](double x) {
    char buf[40];
    std::snprintf(buf, sizeof(buf), "%g", x);
    return std::string(buf);
  };
  for (Eigen::Index i = 0; i < q.size(); ++i)
    if (!std::isfinite(q[i]))
      throw ArgumentError("set_state: q[" + std::to_string(i) + "] is " + number(q[i]) + joint_of(i, true) + ", not a finite number");
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i]))
      throw ArgumentError("set_state: v[" + std::to_string(i) + "] is " + number(v[i]) + joint_of(i, false) + ", not a finite number");
  if (!std::isfinite(t)) throw ArgumentError("set_state: t is " + number(t) + ", not a finite number");
  VectorX qn = q;
  for (int k = 1; k < m.njoints(); ++k) {
    const JointModel& j = m.joints[static_cast<std::size_t>(k)];
    if (j.type != JointType::FreeFlyer && j.type != JointType::Spherical) continue;
    const int at = j.idx_q + (j.type == JointType::FreeFlyer ? 3 : 0);
    const double n = qn.segment<4>(at).norm();
    if (!(std::abs(n - 1.0) <= kQuaternionTolerance))
      throw ArgumentError("set_state: q[" + std::to_string(at) + ".." + std::to_string(at + 3) + "], the quaternion of joint '" +
                          m.joints[static_cast<std::size_t>(k)].name + "', has norm " + number(n) + ", not 1 (within " +
                          number(kQuaternionTolerance) + ")");
    qn.segment<4>(at) /= n;
  }
  q_ = qn, v_ = v, t_ = t;
  status_ = StepStatus::Running, failed_step_ = -1;
  energy0_ = energy();
}

bool Simulator::passive() const noexcept { return scene_.actuators.empty() && tau_user_.isZero(0.0); }

StepStatus Simulator::fail(StepStatus s) noexcept {
  status_ = s;
  failed_step_ = steps_ + 1;
  return s;
}

std::string Simulator::status_message() const {
  if (status_ == StepStatus::Running) return "running";
  char buf[200];
  std::snprintf(buf, sizeof(buf), "%s at step %ld (t = %.6g s)", to_string(status_), failed_step_,
                static_cast<double>(failed_step_) * scene_.options.dt);
  std::string s = buf;
  if (status_ == StepStatus::SolverFailure) s += std::string(": ") + contact::to_string(solve_status_);
  if (status_ == StepStatus::TooManyContacts)
    s += solve_status_ == contact::SolveStatus::TooManyContacts ? " (beyond the contact solver's capacity)"
                                                                : " (beyond SimOptions::max_contacts)";
  if (status_ == StepStatus::DeepPenetration && deep_a_ >= 0) {
    std::snprintf(buf, sizeof(buf), ": geoms '%s' and '%s' overlap by %.4g m (bound %.4g m: SimOptions::max_penetration_ratio %g of %.4g m)",
                  scene_.geoms[static_cast<std::size_t>(deep_a_)].name.c_str(),
                  scene_.geoms[static_cast<std::size_t>(deep_b_)].name.c_str(), deep_depth_, penetration_bound(deep_a_, deep_b_),
                  scene_.options.max_penetration_ratio, std::min(geom_size(deep_a_), geom_size(deep_b_)));
    s += buf;
  }
  if (status_ == StepStatus::EnergyGrowth) s += ": a passive scene gained more energy than SimOptions::energy_growth allows";
  return s;
}

// f_ = tau_user + actuators + springs + soft limits - damping v - friction(v) (h not included);
// D_ = the diagonal of -df/dv for the implicit treatment of those terms.
void Simulator::applied_forces(ConstVectorRef q, ConstVectorRef v) noexcept {
  const Model& m = scene_.model;
  const SimOptions& o = scene_.options;
  f_ = tau_user_;
  f_.noalias() -= m.damping.cwiseProduct(v);
  D_ = m.damping;
  const double vs = o.friction_smoothing;
  for (int i = 0; i < m.nv; ++i) {
    const double fc = m.friction[i];
    if (fc == 0.0 || solver_friction_) continue;  // else the convex solver's friction rows
    const double th = std::tanh(v[i] / vs);
    f_[i] -= fc * th;
    D_[i] += fc / vs * (1.0 - th * th);
  }
  const double k_lim = 1.0 / (o.limit_time_constant * o.limit_time_constant * o.limit_damping_ratio * o.limit_damping_ratio);
  const double b_lim = 2.0 / o.limit_time_constant;
  for (const auto& [dof, iq] : scalar_dofs_) {
    f_[dof] -= scene_.stiffness[dof] * (q[iq] - scene_.q_spring[iq]);
    if (!o.joint_limits) continue;
    const double lo = m.lower_position_limit[iq], hi = m.upper_position_limit[iq];
    double a = 0.0;  // reference acceleration pushing back into the range
    if (q[iq] > hi) a = std::min(0.0, -k_lim * (q[iq] - hi) - b_lim * v[dof]);
    else if (q[iq] < lo) a = std::max(0.0, k_lim * (lo - q[iq]) - b_lim * v[dof]);
    if (a != 0.0) {
      f_[dof] += limit_mass_[dof] * a;
      D_[dof] += limit_mass_[dof] * b_lim;
    }
  }
  for (std::size_t i = 0; i < scene_.actuators.size(); ++i) {
    const Actuator& a = scene_.actuators[i];
    const double u = std::clamp(ctrl_[static_cast<Eigen::Index>(i)], a.ctrl_min, a.ctrl_max);
    const double x = a.gear * q[a.idx_q], xd = a.gear * v[a.dof];
    double f = 0.0, df = 0.0;  // force and -df/d(xd)
    switch (a.type) {
      case Actuator::Type::Torque: f = u; break;
      case Actuator::Type::Position: f = a.kp * (u - x) - a.kd * xd, df = a.kd; break;
      case Actuator::Type::Velocity: f = a.kd * (u - xd), df = a.kd; break;
    }
    const double fc = std::clamp(f, a.force_min, a.force_max);
    f_[a.dof] += a.gear * fc;
    if (fc == f) D_[a.dof] += a.gear * a.gear * df;
  }
}

StepStatus Simulator::step(ConstVectorRef ctrl) noexcept {
  ctrl_ = ctrl;
  return step();
}

StepStatus Simulator::step() noexcept {
  if (status_ != StepStatus::Running) return status_;
  StepStatus s = StepStatus::Running;
  switch (scene_.options.integrator) {
    case Integrator::Euler: s = step_euler(); break;
    case Integrator::RK4: s = step_rk4(); break;
    case Integrator::Implicit: s = step_implicit(); break;
  }
  if (s != StepStatus::Running) return s;
  if (!q_next_.allFinite() || !v_.allFinite()) return fail(StepStatus::NonFinite);
  q_ = q_next_;
  t_ += scene_.options.dt;
  ++steps_;
  if (scene_.options.energy_growth > 0 && steps_ % 10 == 0 && passive() && energy() - energy0_ > energy_bound_) {
    failed_step_ = steps_;
    status_ = StepStatus::EnergyGrowth;
    return status_;
  }
  return StepStatus::Running;
}

// Semi-implicit Euler with contacts; leaves v+ in v_ and q+ in q_next_.
StepStatus Simulator::step_euler() noexcept {
  const Model& m = scene_.model;
  const double dt = scene_.options.dt;
  compute_joint_jacobians(m, data_, q_);
  crba(m, data_, q_);
  nonlinear_effects(m, data_, q_, v_);
  applied_forces(q_, v_);
  f_ -= data_.nle;
  data_.M.diagonal().noalias() += dt * D_;
  if (!factorize_mass_matrix(m, data_)) return fail(StepStatus::MassMatrix);
  dv_ = dt * f_;
  solve_mass_matrix(m, data_, dv_);
  v_free_ = v_ + dv_;
  nc_ = 0;
  solve_status_ = contact::SolveStatus::Converged;
  if (collide_) {
    nc_ = world_.detect(m, data_, contacts_);
    if (world_.overflowed()) return fail(StepStatus::TooManyContacts);
    total_contacts_ += nc_;
    for (int k = 0; k < nc_; ++k) max_penetration_ = std::max(max_penetration_, contacts_[static_cast<std::size_t>(k)].depth);
    if (scene_.options.max_penetration_ratio > 0)
      for (int k = 0; k < nc_; ++k) {
        const contact::ContactPoint& c = contacts_[static_cast<std::size_t>(k)];
        if (c.depth > penetration_bound(c.geom_a, c.geom_b)) {
          deep_a_ = c.geom_a, deep_b_ = c.geom_b, deep_depth_ = c.depth;
          return fail(StepStatus::DeepPenetration);
        }
      }
  }
  if (nc_ > 0 || solver_friction_) {
    const std::span<const contact::ContactPoint> cs(contacts_.data(), static_cast<std::size_t>(nc_));
    contact::SolveStatus st = contact::assemble(m, data_, cs, v_, v_free_, dt, ws_);
    if (st == contact::SolveStatus::Converged) st = contact::solve(m, data_, scene_.options.solver, ws_);
    solve_status_ = st;
    if (st == contact::SolveStatus::TooManyContacts) return fail(StepStatus::TooManyContacts);
    if (st != contact::SolveStatus::Converged && st != contact::SolveStatus::MaxIterations) return fail(StepStatus::SolverFailure);
    v_free_ += ws_.dv;
  }
  v_ = v_free_;
  dv_ = dt * v_;
  integrate(m, q_, dv_, q_next_);
  return StepStatus::Running;
}

// RK4 with ABA (integrators.hpp), the applied forces evaluated at each stage.
StepStatus Simulator::step_rk4() noexcept {
  const Model& m = scene_.model;
  const auto accel = [&](ConstVectorRef q, ConstVectorRef v, VectorX& qdd) {
    applied_forces(q, v);
    qdd = aba(m, data_, q, v, f_);
  };
  stepper_.step(Integrator::RK4, m, q_, v_, scene_.options.dt, accel, q_next_, v_next_, a0_);
  v_ = v_next_;
  nc_ = 0;
  return StepStatus::Running;
}

// Implicit in velocity: (M + dt (dh/dv + D)) (v+ - v) = dt f, then q+ = q (+) dt v+.
StepStatus Simulator::step_implicit() noexcept {
  const Model& m = scene_.model;
  const double dt = scene_.options.dt;
  crba(m, data_, q_);
  dv_.setZero();
  rnea_derivatives(m, data_, q_, v_, dv_);  // dtau_dv = dh/dv (independent of a)
  nonlinear_effects(m, data_, q_, v_);
  applied_forces(q_, v_);
  f_ -= data_.nle;
  A_ = data_.M;
  A_.noalias() += dt * data_.derivatives->dtau_dv;
  A_.diagonal().noalias() += dt * D_;
  lu_.compute(A_);
  dv_ = dt * f_;
  v_free_ = lu_.solve(dv_);
  if (!v_free_.allFinite()) return fail(StepStatus::MassMatrix);
  v_ += v_free_;
  dv_ = dt * v_;
  integrate(m, q_, dv_, q_next_);
  nc_ = 0;
  return StepStatus::Running;
}

double Simulator::penetration_bound(int a, int b) const {
  const double r = scene_.options.max_penetration_ratio;
  if (!(r > 0)) return std::numeric_limits<double>::infinity();
  return r * std::min(geom_size(a), geom_size(b));
}

StepStatus Simulator::run(double duration) {
  if (!std::isfinite(duration) || duration < 0) {
    char buf[160];
    std::snprintf(buf, sizeof(buf), "Simulator::run: duration %g s is not a finite number >= 0", duration);
    throw ArgumentError(buf);
  }
  const double steps = std::round(duration / scene_.options.dt);
  if (!(steps <= static_cast<double>(kMaxRunSteps))) {
    char buf[200];
    std::snprintf(buf, sizeof(buf), "Simulator::run: duration %g s at dt %g s is %.3g steps, more than kMaxRunSteps (%ld)",
                  duration, scene_.options.dt, steps, kMaxRunSteps);
    throw ArgumentError(buf);
  }
  const long n = static_cast<long>(steps);
  for (long k = 0; k < n; ++k)
    if (step() != StepStatus::Running) break;
  return status_;
}

Vector3 Simulator::contact_force(int k) const {
  const auto& c = contacts_[static_cast<std::size_t>(k)];
  return c.frame * ws_.lambda.segment<3>(3 * k) / scene_.options.dt;
}

double Simulator::energy() {
  const Model& m = scene_.model;
  double e = kinetic_energy(m, data_, q_, v_) + potential_energy(m, data_, q_);
  for (const auto& [dof, iq] : scalar_dofs_) {
    const double d = q_[iq] - scene_.q_spring[iq];
    e += 0.5 * scene_.stiffness[dof] * d * d;
  }
  return e;
}

void Simulator::body_state(int b, SE3& pose, Vector3& linear, Vector3& angular) {
  const Model& m = scene_.model;
  forward_kinematics(m, data_, q_, v_);
  const int f = scene_.body_frames[static_cast<std::size_t>(b)];
  pose = update_frame_placement(m, data_, f);
  const Motion vel = frame_velocity(m, data_, f, ReferenceFrame::LocalWorldAligned);
  linear = vel.linear;
  angular = vel.angular;
}

}  // namespace sinew::sim
