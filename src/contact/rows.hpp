// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Sparse products with the contact Jacobian of a SolverWorkspace: contact k's three rows are
// nonzero only on its supporting dofs ws.dofs[2 nv k ...] (filled by assemble).
#include <algorithm>

#include "sinew/contact/problem.hpp"
#include "sinew/dynamics/cholesky.hpp"

namespace sinew::contact::detail {

/// Contact k's rows of J on its dofs (ws.Jc): column i belongs to dof ws.dofs[2 nv k + i].
inline Eigen::Map<const Eigen::Matrix<double, 3, Eigen::Dynamic>> compact_rows(const SolverWorkspace& ws, int k) {
  return {ws.Jc.data() + 6 * ws.nv * k, 3, ws.ndofs[k]};
}

/// Whether contacts k and l touch a common kinematic tree (else their block of A is zero).
inline bool share_tree(const SolverWorkspace& ws, int k, int l) {
  const int a = ws.tree_a[k], b = ws.tree_b[k];
  return (a != 0 && (a == ws.tree_a[l] || a == ws.tree_b[l])) || (b != 0 && (b == ws.tree_a[l] || b == ws.tree_b[l]));
}

/// J_k x (3 rows of contact k).
inline Vector3 rows_times(const SolverWorkspace& ws, int k, const VectorX& x) {
  const int* d = ws.dofs.data() + 2 * ws.nv * k;
  const double* j = ws.Jc.data() + 6 * ws.nv * k;
  Vector3 r = Vector3::Zero();
  for (int i = 0; i < ws.ndofs[k]; ++i) r += Eigen::Map<const Vector3>(j + 3 * i) * x[d[i]];
  return r;
}

/// out += J_k^T f.
inline void add_rows_transpose(const SolverWorkspace& ws, int k, const Vector3& f, VectorX& out) {
  const int* d = ws.dofs.data() + 2 * ws.nv * k;
  const double* j = ws.Jc.data() + 6 * ws.nv * k;
  for (int i = 0; i < ws.ndofs[k]; ++i) out[d[i]] += Eigen::Map<const Vector3>(j + 3 * i).dot(f);
}

/// ws.dv = M^-1 J^T lambda for the nc contacts (one solve with the factor of M in data).
inline void impulse_to_velocity(const Model& model, const Data& data, SolverWorkspace& ws) {
  ws.dv.setZero();
  if (!ws.assembled) return;  // A given by the caller: no velocities
  for (int k = 0; k < ws.nc; ++k) add_rows_transpose(ws, k, ws.lambda.segment<3>(3 * k), ws.dv);
  solve_mass_matrix(model, data, ws.dv);
}

/// Friction coefficient of contact k this step: kinetic if it was sliding (|c_t| > 1 mm/s at
/// the start of the step), static otherwise.
inline double friction_coefficient(const SolverWorkspace& ws, int k) {
  const ContactPoint& cp = ws.contacts[k];
  return ws.c.segment<2>(3 * k + 1).norm() > 1e-3 ? cp.mu_kinetic : cp.mu_static;
}

/// Normal velocity target of the hard-contact LCP solvers, c_n+ >= target:
///   min(erp (depth - slop) / dt, max_correction_velocity)  (Baumgarte on velocity, capped so that
///   the push-out of an impact's penetration does not launch the body; a gap, depth < 0, allows
///   approach up to closing it in one step), and Newton restitution -e c_n- when the approach
///   speed -c_n- (at the start of the step) exceeds restitution_threshold.
inline double normal_target(const SolverOptions& o, const SolverWorkspace& ws, int k) {
  const ContactPoint& cp = ws.contacts[k];
  const double depth = cp.depth + cp.margin;  // the contact surface sits at a gap of `margin`
  double t = depth > o.slop ? std::min(o.erp * (depth - o.slop) / ws.dt, o.max_correction_velocity)
                            : (depth < 0.0 ? depth / ws.dt : 0.0);
  const double cn = ws.c[3 * k];
  if (cp.restitution > 0.0 && -cn > o.restitution_threshold) t = std::max(t, -cp.restitution * cn);
  return t;
}

}  // namespace sinew::contact::detail
