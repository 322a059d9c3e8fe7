// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The contract between the contact layer's three parts:
//   geometry + collision  (contact/geometry.hpp, contact/collision.hpp)  -> ContactPoint list
//   problem + solvers     (contact/problem.hpp, contact/solvers)         -> impulses, v+
//   the simulator         (sim/)                                          -> calls both each step
//
// Sign conventions, used everywhere in contact and sim:
// - A contact is between geom a and geom b. `normal` is a unit vector in the world frame that
//   points from a to b; `depth` > 0 is penetration, depth < 0 a gap (reported within a margin).
// - `frame` has columns (normal, tangent1, tangent2), a right-handed orthonormal world basis.
// - The contact velocity c = frame^T (v_b(p) - v_a(p)) is the velocity of b relative to a at the
//   contact point, in `frame`: c_n > 0 separates. The impulse lambda (normal, t1, t2) acts on b
//   as +frame * lambda and on a as its opposite, so the generalised impulse is J^T lambda with
//   J = frame^T (J_b(p) - J_a(p)) (3 rows per contact, nv columns).
#include <cstdint>

#include "sinew/spatial/fwd.hpp"

namespace sinew::contact {

/// Softness of a contact in the manner of MuJoCo's solref / solimp (MuJoCo documentation,
/// "Computation: solver parameters"): reference acceleration a_ref = -b v - k r with
/// b = 2 / (d_max tau), k = d(r) / (d_max^2 tau^2 zeta^2), impedance d(r) from imp_min to imp_max
/// over `width` of penetration. Negative time_constant / damping_ratio mean (-stiffness, -damping)
/// as in MuJoCo. The physical-units constructors live with the solvers (contact/softness.hpp).
struct Softness {
  double time_constant = 0.02, damping_ratio = 1.0;  ///< solref
  double imp_min = 0.9, imp_max = 0.95, width = 0.001, midpoint = 0.5, power = 2.0;  ///< solimp
};

/// Material of a geom; a pair combines them (friction: max as MuJoCo, restitution: max).
struct Material {
  double mu_static = 0.5, mu_kinetic = 0.5;  ///< Coulomb coefficients (LCP solvers use both)
  double restitution = 0.0;                  ///< Newton coefficient e (impact solvers)
  Softness softness;                         ///< convex soft-contact solver
};

/// One contact point, produced by collision, consumed by the problem assembly.
struct ContactPoint {
  int geom_a = -1, geom_b = -1;  ///< indices into the scene's geom list
  int body_a = 0, body_b = 0;    ///< sinew joint index carrying each geom (0: the world)
  Vector3 position = Vector3::Zero();  ///< world frame, midway between the two surfaces
  Vector3 normal = Vector3::UnitZ();   ///< world frame, unit, from a to b
  Matrix3 frame = Matrix3::Identity(); ///< columns: normal, tangent1, tangent2
  double depth = 0.0;                  ///< penetration (> 0) or gap (< 0)
  /// MuJoCo's includemargin, the pair's margin - gap (max of each over the two geoms): every
  /// solver treats the contact as touching at a gap of `margin`, i.e. acts on depth + margin
  /// (MuJoCo: distance - margin in the impedance and the reference).
  double margin = 0.0;
  double mu_static = 0.5, mu_kinetic = 0.5, restitution = 0.0;  ///< combined pair values
  Softness softness;                                           ///< combined pair values
};

/// Friction cone used by a solver.
enum class ConeType : std::uint8_t { Elliptic, Pyramid4, Pyramid8, Pyramid16 };

/// Status every contact solver returns; the simulator turns anything but Converged or
/// MaxIterations into a stopped run naming the step.
enum class SolveStatus : std::uint8_t { Converged, MaxIterations, Infeasible, NumericalFailure, TooManyContacts };
const char* to_string(SolveStatus s);

}  // namespace sinew::contact
