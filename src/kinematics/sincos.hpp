// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// sin and cos of one angle together, to within 1-2 ulp, without a library call (internal header).
//
// Range reduction x = k pi/2 + r, |r| <= pi/4, by Cody & Waite's three-part pi/2 (each k * part is
// exact for |k| < 2^20), then the minimax polynomials of fdlibm's __kernel_sin and __kernel_cos
// (Sun Microsystems 1993; coefficient values as published there) and a quadrant swap.
// Beyond |x| = 2^19 pi/2 the reduction loses bits, so the library's sincos is used there.
// Joint angles are small, so FK spends ~4 ns here per joint instead of ~11 ns in glibc's sincos.
#include <cmath>

namespace sinew::detail {

inline void sincos_slow(double x, double& s, double& c) { ::sincos(x, &s, &c); }

inline void fast_sincos(double x, double& s, double& c) {
  constexpr double two_over_pi = 6.36619772367581382433e-01;
  constexpr double pio2_1 = 1.57079632673412561417e+00;  // first 33 bits of pi/2
  constexpr double pio2_2 = 6.07710050630396597660e-11;  // next 33 bits
  constexpr double pio2_3 = 2.02226624871116645580e-21;  // next 33 bits
  if (!(std::abs(x) < 823549.6)) {  // 2^19 pi/2; also NaN and inf
    sincos_slow(x, s, c);
    return;
  }
  const double k = std::nearbyint(x * two_over_pi);
  const double r = ((x - k * pio2_1) - k * pio2_2) - k * pio2_3;
  const double z = r * r;
  // sin(r) = r + r^3 (S1 + z S2 + ... + z^5 S6)
  const double ps = -1.98412698298579493134e-04 +
                    z * (2.75573137070700676789e-06 + z * (-2.50507602534068634195e-08 + z * 1.58969099521155010221e-10));
  const double sr = r + r * z * (-1.66666666666666324348e-01 + z * (8.33333333332248946124e-03 + z * ps));
  // cos(r) = 1 - z/2 + z^2 (C1 + z C2 + ... + z^5 C6), summed as fdlibm does to keep the last bit
  const double pc = z * (4.16666666666666019037e-02 +
                         z * (-1.38888888888741095749e-03 +
                              z * (2.48015872894767294178e-05 +
                                   z * (-2.75573143513906633035e-07 +
                                        z * (2.08757232129817482790e-09 + z * -1.13596475577881948265e-11)))));
  const double hz = 0.5 * z, w = 1.0 - hz;
  const double cr = w + (((1.0 - w) - hz) + z * pc);
  switch (static_cast<long>(k) & 3) {
    case 0: s = sr; c = cr; break;
    case 1: s = cr; c = -sr; break;
    case 2: s = -sr; c = -cr; break;
    default: s = -cr; c = sr; break;
  }
}

}  // namespace sinew::detail
