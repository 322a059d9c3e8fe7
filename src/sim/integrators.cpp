// SPDX-License-Identifier: BSD-3-Clause
// Workspace of the contact-free integrators (integrators.hpp).
#include "sinew/sim/integrators.hpp"

namespace sinew::sim {

ContactFreeIntegrator::ContactFreeIntegrator(const Model& model)
    : qs_(VectorX::Zero(model.nq)), vs_(VectorX::Zero(model.nv)), kq_(VectorX::Zero(model.nv)),
      kv_(VectorX::Zero(model.nv)), sum_q_(VectorX::Zero(model.nv)), sum_v_(VectorX::Zero(model.nv)),
      dq_(VectorX::Zero(model.nv)) {}

}  // namespace sinew::sim
