// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Damping that gives every mode of  M x'' + D x' + K x = 0  the damping ratio zeta: the matrix
// form of D = 2 zeta sqrt(M K), by double diagonalisation (Albu-Schaffer, Ott, Frese, Hirzinger
// 2003, "Cartesian impedance control of redundant robots: recent results with the DLR-light-
// weight-arms", ICRA):
//   M = L L^T (Cholesky),   L^-1 K L^-T = V Omega^2 V^T (symmetric eigenproblem),
//   D = 2 zeta L V Omega V^T L^T
// In the modal coordinates y = V^T L^T x the system is y_i'' + 2 zeta w_i y_i' + w_i^2 y_i = 0.
// For scalars it is 2 zeta sqrt(m k); when M and K commute, 2 zeta M^1/2 K^1/2. M must be
// symmetric positive definite, K symmetric positive semi-definite (a zero stiffness gets zero
// damping in its mode). Used with the task inertia Lambda(q) at every tick, so the 6 x 6 form is
// noexcept and allocation-free.
#include "sinew/spatial/fwd.hpp"

namespace sinew::control {

/// D for a 6 x 6 task (e.g. Lambda(q) and a Cartesian stiffness). Returns false (D untouched)
/// when M is not positive definite or zeta is negative.
bool critical_damping(const Matrix6& M, const Matrix6& K, double zeta, Matrix6& D) noexcept;
/// Same for any size (joint space); throws ArgumentError on sizes, a non-definite M or zeta < 0.
MatrixX critical_damping(const MatrixX& M, const MatrixX& K, double zeta = 1.0);

}  // namespace sinew::control
