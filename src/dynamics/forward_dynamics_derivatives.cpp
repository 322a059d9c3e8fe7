// SPDX-License-Identifier: BSD-3-Clause
// Analytic derivatives of forward dynamics; equations in include/sinew/dynamics/forward_dynamics_derivatives.hpp.
#include "sinew/dynamics/forward_dynamics_derivatives.hpp"

#include <limits>

#include "sinew/dynamics/rnea.hpp"
#include "sinew/dynamics/cholesky.hpp"
#include "sinew/dynamics/crba.hpp"
#include "sinew/dynamics/rnea_derivatives.hpp"

#include "sinew/detail/check.hpp"

namespace sinew {

bool forward_dynamics_derivatives(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v, ConstVectorRef tau) noexcept {
  DerivativeData& D = data.reserve_derivatives(model);
  SINEW_CHECK_STATE(model, data, q, v, tau);
  // qdd = M^-1 (tau - h) with the M^-1 needed anyway: cheaper than a separate ABA pass
  nonlinear_effects(model, data, q, v);
  crba(model, data, q);
  if (!factorize_mass_matrix(model, data)) {
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    D.ddq_dq.setConstant(nan);
    D.ddq_dv.setConstant(nan);
    data.Minv.setConstant(nan);
    return false;
  }
  minverse_from_factor(model, data);
  data.tmp = tau - data.nle;  // scratch: data.u is ABA's tau - S^T pA, not this
  data.ddq.noalias() = data.Minv * data.tmp;
  rnea_derivatives(model, data, q, v, data.ddq);  // reads data.ddq, writes neither it nor data.Minv
  // dense products with the full M^-1 beat nv sparse solves here (contiguous, vectorised)
  D.ddq_dq.noalias() = -data.Minv * D.dtau_dq;
  D.ddq_dv.noalias() = -data.Minv * D.dtau_dv;
  return true;
}

}  // namespace sinew
