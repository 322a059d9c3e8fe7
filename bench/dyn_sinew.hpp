// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Internal: the sinew side of the dynamics benchmark (compiled with -O3 -march=native).
#include <memory>

#include "dyn_cases.hpp"
#include "sinew/model/model.hpp"

namespace sinew::bench {

DynLibraryCases make_sinew_dyn_cases(std::shared_ptr<const Model> model, std::shared_ptr<const Samples> samples);

}  // namespace sinew::bench
