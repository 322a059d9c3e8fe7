// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Internal: the sinew side of the kinematics benchmark (compiled with -O3 -march=native).
#include <memory>

#include "kin_cases.hpp"
#include "sinew/model/model.hpp"

namespace sinew::bench {

/// The benchmark samples (also used by the dynamics benchmark): 1000 from one splitmix64 stream
/// (seed 12345), q by random_configuration, then v and a uniform in [-1, 1], sample after sample.
std::shared_ptr<Samples> draw_samples(const Model& model);

/// The six sinew rows for frame `ee` of `model`.
LibraryCases make_sinew_cases(std::shared_ptr<const Model> model, int ee, std::shared_ptr<const Samples> samples);

}  // namespace sinew::bench
