// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Product-of-exponentials data of a serial chain in any model (see sinew/model/poe.hpp).
#include "sinew/model/data.hpp"
#include "sinew/model/poe.hpp"

namespace sinew {

/// Space-frame screw axes and home pose of the chain from the world to `frame`, read at q = 0, for
/// models of revolute and prismatic joints; build_poe() of the result reproduces the frame's
/// kinematics. Throws ArgumentError for other joint types or a bad frame index.
PoEChain poe_from_model(const Model& model, int frame);

}  // namespace sinew
