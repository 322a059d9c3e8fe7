// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Contact softness: MuJoCo's solref / solimp (contact/types.hpp, Softness) and its mapping from
// physical units (MuJoCo users cannot set a contact's stiffness in N/m).
//
// The convex solver (contact/solver_convex.cpp) gives every contact the reference acceleration
//   a_ref = -B c - K d(r) r       (r: signed distance, < 0 in penetration; c: normal velocity)
//   time-constant form (solref > 0):  B = 2 / (d_max tau),  K = 1 / (d_max^2 tau^2 zeta^2),
//                                     tau clamped to >= 2 dt (MuJoCo's refsafe)
//   stiffness form (solref < 0):      B = -damping / d_max,  K = -stiffness / d_max^2
// and the regulariser R = (1 - d) / d w, w the contact's scale (SolverOptions::exact_regularizer):
// by default MuJoCo's diagApprox, the sum of the two bodies' inverse weights at the reference
// configuration (SolverWorkspace::body_weight: 1 / mass for a free body), else A_nn. One
// contact on its own with A_nn = w moves as
//   a = d a_ref + (1 - d) a0 = -d B c - d^2 K r + (1 - d) a0          (a0: unconstrained)
// (MuJoCo documentation, "Computation: soft constraints"; Todorov 2014).
//
// Physical units. Take a constant impedance d (solimp d_min = d_max = d) and the contact mass
// m = 1 / w. In the stiffness form
//   solref = (-(1 - d) k / m, -(1 - d) c / m),   solimp = (d, d, ...)
// the reference spring is d^2 K r = (1 - d) k r / m, and at rest (c = 0, contact acceleration 0)
// the soft constraint's force f = R^-1 a_ref satisfies R f = -d K r: f = -k r. The static
// deflection under a load F is exactly F / k, whatever the number of contacts sharing a body:
// a box of mass M resting on four corners of stiffness k / 4 (m = M, its free body's weight)
// sinks M g / k. In motion, for a contact with A_nn = w, the contact is the spring-damper
// m a = m a0 - k r - c c_n with every acceleration scaled by (1 - d): its natural frequency is
// sqrt((1 - d) k / m), 0.5 % below the spring's at the default d = 0.01.
#include "sinew/contact/types.hpp"

namespace sinew::contact {

/// MuJoCo's impedance d(|r|) of solimp (sigmoid from imp_min to imp_max over `width`, with
/// `midpoint` and `power`), clamped to [1e-4, 0.9999] as MuJoCo does.
double impedance(const Softness& s, double r) noexcept;

/// K and B of a_ref = -B c - K d(r) r for a time step dt (refsafe clamp tau >= 2 dt).
struct ReferenceGains {
  double stiffness = 0.0, damping = 0.0;  ///< K (1/s^2), B (1/s)
};
ReferenceGains reference_gains(const Softness& s, double dt) noexcept;

/// Softness of a contact behaving as a spring k (N/m) and damper c (N s/m) on the contact mass
/// m = 1 / w (kg; the body's mass for a free body on the ground, 1 / body_weight for a link), with the constant impedance d (see the top of this file). Throws ArgumentError for
/// k <= 0, c < 0, m <= 0 or d outside (0, 1).
Softness softness_from_spring(double k, double c, double m, double d = 0.01);
/// Same from the penetration under a given load (k = load / penetration) and a damping ratio
/// (c = 2 zeta sqrt(k m)).
Softness softness_from_penetration(double load, double penetration, double damping_ratio, double m,
                                   double d = 0.01);

}  // namespace sinew::contact
