// Analytic derivatives of forward dynamics; equations in include/sinew/dynamics/aba_derivatives.hpp.
#include "sinew/dynamics/aba_derivatives.hpp"

#include <limits>

#include "sinew/dynamics/rnea.hpp"
#include "sinew/dynamics/cholesky.hpp"
#include "sinew/dynamics/crba.hpp"
#include "sinew/dynamics/rnea_derivatives.hpp"

#include "checks.hpp"

namespace sinew {

bool aba_derivatives(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v, ConstVectorRef tau) noexcept {
  SINEW_CHECK_STATE(model, data, q, v, tau);
  // qdd = M^-1 (tau - h) with the M^-1 needed anyway: cheaper than a separate ABA pass
  nonlinear_effects(model, data, q, v);
  crba(model, data, q);
  if (!factorize_mass_matrix(model, data)) {
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    data.ddq_dq.setConstant(nan);
    data.ddq_dv.setConstant(nan);
    data.Minv.setConstant(nan);
    return false;
  }
  minverse_from_factor(data);
  data.u = tau - data.nle;
  data.ddq.noalias() = data.Minv * data.u;
  rnea_derivatives(model, data, q, v, data.ddq);  // reads data.ddq, writes neither it nor data.Minv
  // dense products with the full M^-1 beat nv sparse solves here (contiguous, vectorised)
  data.ddq_dq.noalias() = -data.Minv * data.dtau_dq;
  data.ddq_dv.noalias() = -data.Minv * data.dtau_dv;
  return true;
}

}  // namespace sinew
