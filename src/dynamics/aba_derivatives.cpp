// Analytic derivatives of forward dynamics; equations in include/sinew/dynamics/aba_derivatives.hpp.
#include "sinew/dynamics/aba_derivatives.hpp"

#include <limits>

#include "sinew/dynamics/aba.hpp"
#include "sinew/dynamics/cholesky.hpp"
#include "sinew/dynamics/crba.hpp"
#include "sinew/dynamics/rnea_derivatives.hpp"

namespace sinew {

bool aba_derivatives(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v, ConstVectorRef tau) noexcept {
  aba(model, data, q, v, tau);
  data.tmp = data.ddq;
  rnea_derivatives(model, data, q, v, data.tmp);
  crba(model, data, q);
  if (!factorize_mass_matrix(model, data)) {
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    data.ddq_dq.setConstant(nan);
    data.ddq_dv.setConstant(nan);
    data.Minv.setConstant(nan);
    return false;
  }
  minverse_from_factor(data);
  data.ddq_dq = -data.dtau_dq;
  data.ddq_dv = -data.dtau_dv;
  solve_mass_matrix_columns(data, data.ddq_dq);
  solve_mass_matrix_columns(data, data.ddq_dv);
  data.ddq = data.tmp;
  return true;
}

}  // namespace sinew
