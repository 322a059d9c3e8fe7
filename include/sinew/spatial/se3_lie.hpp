// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// SE(3) exponential and logarithm with their Jacobians, twists ordered [v; w].
//
// exp6([v; w]) = (exp3(w), Jl3(w) v);  log6 is its inverse with |w| in [0, pi].
// Right Jacobian (xi = [v; w]):  Jr6(xi) = [[Jr3(w), Qr(v, w)], [0, Jr3(w)]],  Qr(v, w) = Q(-v, -w),
// Q(v, w) = 1/2 [v] + c1 ([w][v] + [v][w] + [w][v][w]) + c2 ([w][w][v] + [v][w][w] - 3 [w][v][w])
//         + c3 ([w][v][w][w] + [w][w][v][w]),
// c1 = (t - sin t)/t^3, c2 = (t^2 + 2 cos t - 2)/(2 t^4), c3 = (2t - 3 sin t + t cos t)/(2 t^5).
// Jexp6 = Jr6; Jlog6(M) = Jr6(log6 M)^-1: log6(M exp6(d)) = log6(M) + Jlog6(M) d.
// Reference: Barfoot 2017, section 7.1.5 (eq. 7.86, with [v; w] ordering); Sola et al. 2018, app. D.
#include "sinew/spatial/se3.hpp"

namespace sinew {

SE3 exp6(const Motion& xi);
Motion log6(const SE3& M);
Matrix6 Jr6(const Motion& xi);
Matrix6 Jr6_inv(const Motion& xi);
inline Matrix6 Jl6(const Motion& xi) { return Jr6(-xi); }
inline Matrix6 Jl6_inv(const Motion& xi) { return Jr6_inv(-xi); }
inline Matrix6 Jexp6(const Motion& xi) { return Jr6(xi); }
inline Matrix6 Jlog6(const SE3& M) { return Jr6_inv(log6(M)); }

/// Geodesic interpolation M0 exp6(u log6(M0^-1 M1)), u in [0, 1].
SE3 interpolate(const SE3& M0, const SE3& M1, double u);

}  // namespace sinew
