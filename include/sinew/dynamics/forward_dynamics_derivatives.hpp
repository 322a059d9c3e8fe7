// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Analytic partial derivatives of forward dynamics qdd = FD(q, v, tau). Differentiating
// ID(q, v, FD(q, v, tau)) = tau (Carpentier and Mansard, RSS 2018, section IV-C):
//   d qdd / d q = -M^-1 d ID / d q,   d qdd / d v = -M^-1 d ID / d v,   d qdd / d tau = M^-1,
// with the RNEA derivatives taken at (q, v, qdd). M^-1 comes from the sparse L^T D L factor
// (cholesky.hpp), qdd = M^-1 (tau - h) from it, and the products are dense (nv^3, vectorised).
#include "sinew/model/configuration.hpp"
#include "sinew/model/data.hpp"

namespace sinew {

/// data.ddq = FD(q, v, tau), data.derivatives->ddq_dq and ddq_dv (nv x nv), data.Minv = d qdd / d tau.
/// The derivative buffers are made on the first call unless reserve_derivatives made them.
/// Returns false (outputs NaN) if M is not positive definite.
bool forward_dynamics_derivatives(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v, ConstVectorRef tau) noexcept;

}  // namespace sinew
