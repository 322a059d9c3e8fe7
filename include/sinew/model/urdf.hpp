// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// URDF loading (urdfdom parses the XML; sinew validates every number and builds the Model).
#include <string>

#include "sinew/model/model.hpp"

namespace sinew {

struct UrdfOptions {
  bool free_flyer = false;  ///< add a floating root joint ("root_joint") above the root link
  /// Turn every warning into an error, such as an inertia whose principal moments violate the
  /// triangle inequality (no mass distribution has them). Off by default because real published
  /// models carry such inertias (the bundled TALOS has one gripper link 2.5 % off): sinew loads
  /// them, records the warning in Model::warnings and `sinew info` prints it.
  bool strict = false;
};

/// Loads a URDF file. Throws ModelError "<file>: <element>: <problem>" on any bad input.
Model load_urdf(const std::string& path, const UrdfOptions& options = {});
/// Same from a string; `source` names it in error messages.
Model load_urdf_string(const std::string& xml, const UrdfOptions& options = {},
                       const std::string& source = "<string>");

}  // namespace sinew
