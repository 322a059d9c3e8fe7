#pragma once
// Internal: the sinew side of the kinematics benchmark (compiled with -O3 -march=native).
#include <memory>

#include "kin_cases.hpp"
#include "sinew/model/model.hpp"

namespace sinew::bench {

/// The six sinew rows for frame `ee` of `model`.
LibraryCases make_sinew_cases(std::shared_ptr<const Model> model, int ee, std::shared_ptr<const Samples> samples);

}  // namespace sinew::bench
