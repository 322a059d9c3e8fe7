// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Joint acceleration bounds that keep position and velocity limits viable in discrete time
// (Del Prete 2018, "Joint position and velocity bounds in discrete-time acceleration/torque
// control of robot manipulators", IEEE RA-L 3(1)).
//
// With the acceleration a held over one period dt from (q, v):
//   v+ = v + dt a,   q+ = q + dt v + dt^2 a / 2.
// The bounds on a are the intersection of
//   velocity:    v_min <= v+ <= v_max
//   position:    q_min <= q+ <= q_max
//   viability:   from (q+, v+) the joint can still stop inside [q_min, q_max] braking with a_max:
//                v+^2 <= 2 a_max (q_max - q+) when v+ >= 0 (and the mirror image), which is
//                dt^2 a^2 + (2 v dt + a_max dt^2) a + v^2 - 2 a_max (q_max - q - dt v) <= 0,
//                a quadratic whose larger root is the bound
//   effort:      |a| <= a_max.
// When the state is already outside the viable set the intersection may be empty; then the
// velocity bound is dropped, and if still empty the bound is the hardest braking a_max allows
// (the paper's priority: position, then velocity).
namespace sinew::wbc {

/// Lower and upper acceleration bounds for one joint (infinite limits are allowed).
void viable_acceleration_bounds(double q, double v, double q_min, double q_max, double v_max, double a_max,
                                double dt, double& lo, double& hi) noexcept;

}  // namespace sinew::wbc
