// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A tiny fixed-step simulator for the contact-solver tests, independent of collision and sim:
// free-flyer cubes and spheres built with ModelBuilder, hand-written contacts (the 8 corners of
// each cube against a plane through the origin or against the cube below it, the lowest point of
// a sphere), semi-implicit Euler with the calling sequence of contact/problem.hpp.
#include <array>
#include <cmath>
#include <vector>

#include "sinew/contact/problem.hpp"
#include "sinew/dynamics/cholesky.hpp"
#include "sinew/dynamics/crba.hpp"
#include "sinew/dynamics/rnea.hpp"
#include "sinew/kinematics/forward.hpp"
#include "sinew/kinematics/jacobian.hpp"
#include "sinew/model/builder.hpp"

namespace sinew::contact::test {

constexpr double kG = 9.81;
constexpr double kTouch = 1e-9;  // touching within round-off counts as a contact

struct Scene {
  enum class Kind { Box, Sphere };
  Kind kind = Kind::Box;
  int n = 1;                 // bodies (stacked cubes)
  double half = 0.05, mass = 1.0;
  Vector3 normal = Vector3::UnitZ(), tangent = Vector3::UnitX();  // the plane (through 0)
  ContactPoint material;     // friction, restitution and softness of every contact
};

inline Model make_model(const Scene& s) {
  ModelBuilder b("bodies");
  for (int i = 0; i < s.n; ++i) {
    b.add_joint(0, JointType::FreeFlyer, "body" + std::to_string(i), SE3::Identity());
    const double I = s.kind == Scene::Kind::Box ? s.mass * (2 * s.half) * (2 * s.half) / 6.0
                                                : 0.4 * s.mass * s.half * s.half;
    b.add_inertia(b.find_frame("body" + std::to_string(i)), Inertia(s.mass, Vector3::Zero(), I * Matrix3::Identity()));
  }
  return b.build();
}

struct Sim {
  Sim(const Scene& s, const SolverOptions& o, int max_contacts = 48)
      : scene(s), model(make_model(s)), data(model), ws(model, max_contacts), options(o) {
    q = VectorX::Zero(model.nq), v = VectorX::Zero(model.nv), v_free = v, tmp = v, qn = q;
    contacts.resize(max_contacts);
    frame.col(0) = s.normal;
    frame.col(1) = s.tangent;
    frame.col(2) = s.normal.cross(s.tangent);
    // resting placement: cube i on the plane (or on cube i - 1), aligned with the plane
    const Quaternion qb(rotation_to_normal());
    for (int i = 0; i < s.n; ++i) {
      q.segment<3>(7 * i) = (s.half + 2 * s.half * i) * s.normal;
      q.segment<4>(7 * i + 3) = qb.coeffs();
    }
  }
  Matrix3 rotation_to_normal() const {  // rotation about world y taking z to the plane normal
    const double th = std::atan2(scene.normal.x(), scene.normal.z());
    return Eigen::AngleAxisd(th, Vector3::UnitY()).toRotationMatrix();
  }

  Vector3 position(int i) const { return q.segment<3>(7 * i); }
  Matrix3 rotation(int i) const { return Quaternion(q.segment<4>(7 * i + 3)).toRotationMatrix(); }
  /// World linear velocity of body i's centre (v is in the body frame).
  Vector3 velocity(int i) const { return rotation(i) * v.segment<3>(6 * i); }
  void set_velocity(int i, const Vector3& world) { v.segment<3>(6 * i) = rotation(i).transpose() * world; }

  void add(int& nc, int body_a, int body_b, const Vector3& p, const Vector3& n, const Vector3& t, double depth) {
    ContactPoint c = scene.material;
    c.geom_a = body_a, c.geom_b = body_b, c.body_a = body_a, c.body_b = body_b;
    c.normal = n;
    c.frame.col(0) = n, c.frame.col(1) = t, c.frame.col(2) = n.cross(t);
    c.position = p + 0.5 * depth * n;
    c.depth = depth;
    contacts[nc++] = c;
  }

  int detect() {
    int nc = 0;
    const Vector3 n = scene.normal, t = scene.tangent;
    for (int i = 0; i < scene.n; ++i) {
      const Vector3 c = position(i);
      if (scene.kind == Scene::Kind::Sphere) {
        const double depth = scene.half - n.dot(c);
        if (depth >= -kTouch) add(nc, 0, i + 1, c - scene.half * n, n, t, depth);
        continue;
      }
      const Matrix3 R = rotation(i);
      for (int k = 0; k < 8; ++k) {
        const Vector3 corner(k & 1 ? scene.half : -scene.half, k & 2 ? scene.half : -scene.half,
                             k & 4 ? scene.half : -scene.half);
        const Vector3 p = c + R * corner;
        if (i == 0) {  // against the plane
          const double depth = -n.dot(p);
          if (depth >= -kTouch) add(nc, 0, 1, p, n, t, depth);
        } else {  // bottom corners of cube i against the top face of cube i - 1
          const Matrix3 Rb = rotation(i - 1);
          const Vector3 nb = Rb.col(2), local = Rb.transpose() * (p - position(i - 1));
          const double depth = scene.half - local.z();
          if (depth >= -kTouch && std::abs(local.x()) <= scene.half + 1e-9 && std::abs(local.y()) <= scene.half + 1e-9)
            add(nc, i, i + 1, p, nb, Rb.col(0), depth);
        }
      }
    }
    return nc;
  }

  SolveStatus step() {
    forward_kinematics(model, data, q);
    compute_joint_jacobians(model, data);
    crba(model, data, q);
    factorize_mass_matrix(model, data);
    tmp = -nonlinear_effects(model, data, q, v);
    solve_mass_matrix(model, data, tmp);
    v_free = v + dt * tmp;
    const int nc = detect();
    SolveStatus st = assemble(model, data, std::span<const ContactPoint>(contacts.data(), nc), v, v_free, dt, ws);
    if (st == SolveStatus::Converged) st = solve(model, data, options, ws);
    v = v_free + ws.dv;
    tmp = dt * v;
    integrate(model, q, tmp, qn);
    q = qn;
    max_iterations = std::max(max_iterations, ws.iterations);
    return st;
  }

  Scene scene;
  Model model;
  Data data;
  SolverWorkspace ws;
  SolverOptions options;
  double dt = 1e-3;
  VectorX q, v, v_free, tmp, qn;
  Matrix3 frame;
  std::vector<ContactPoint> contacts;
  int max_iterations = 0;
};

/// Least-squares slope of y(x).
inline double slope(const std::vector<double>& x, const std::vector<double>& y) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) sx += x[i], sy += y[i], sxx += x[i] * x[i], sxy += x[i] * y[i];
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

}  // namespace sinew::contact::test
