#pragma once
// Contact softness: MuJoCo's solref / solimp (contact/types.hpp, Softness) and its mapping from
// physical units (LESSONS.md 15: MuJoCo users cannot set a contact's stiffness in N/m).
//
// The convex solver (contact/solver_convex.cpp) gives every contact the reference acceleration
//   a_ref = -B c - K d(r) r       (r: signed distance, < 0 in penetration; c: normal velocity)
//   time-constant form (solref > 0):  B = 2 / (d_max tau),  K = 1 / (d_max^2 tau^2 zeta^2),
//                                     tau clamped to >= 2 dt (MuJoCo's refsafe)
//   stiffness form (solref < 0):      B = -damping / d_max,  K = -stiffness / d_max^2
// and the regulariser R = (1 - d) / d A_nn, so that one contact on its own moves as
//   a = d a_ref + (1 - d) a0 = -d B c - d^2 K r + (1 - d) a0          (a0: unconstrained)
// (MuJoCo documentation, "Computation: soft constraints"; Todorov 2014).
//
// Physical units. Take a constant impedance d (solimp d_min = d_max = d) and a contact of
// effective mass m = 1 / A_nn (a body of mass M resting on n symmetric contacts: m = M / n for
// the corners of a box). Then the motion above is a = (1 - d) (a0 - (k / m) r - (c / m) c_n),
// the physical spring-damper m a = m a0 - k r - c c_n with every acceleration scaled by (1 - d),
// if d^2 K = (1 - d) k / m and d B = (1 - d) c / m, i.e. in the stiffness form
//   solref = (-(1 - d) k / m, -(1 - d) c / m),   solimp = (d, d, ...)
// The static deflection under a load F is then exactly F / k (a resting box of mass M on four
// contacts of stiffness k / 4 sinks M g / k), and the contact's natural frequency is
// sqrt((1 - d) k / m): 0.5 % below the spring's at the default d = 0.01.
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

/// Softness of a contact behaving as a spring k (N/m) and damper c (N s/m) on an effective mass
/// m (kg), with the constant impedance d (see the top of this file). Throws ArgumentError for
/// k <= 0, c < 0, m <= 0 or d outside (0, 1).
Softness softness_from_spring(double k, double c, double m, double d = 0.01);
/// Same from the penetration under a given load (k = load / penetration) and a damping ratio
/// (c = 2 zeta sqrt(k m)).
Softness softness_from_penetration(double load, double penetration, double damping_ratio, double m,
                                   double d = 0.01);

}  // namespace sinew::contact
