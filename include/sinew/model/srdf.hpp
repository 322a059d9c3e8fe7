// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Named configurations of an SRDF (the <group_state> elements, e.g. TALOS's "half_sitting"),
// as configurations of a Model: each <joint name value> sets that joint's coordinates (a free
// flyer takes "x y z qx qy qz qw"); joints the state does not name keep their neutral value.
// Joints the Model does not have (locked in a reduced model) are skipped and listed.
#include <string>
#include <vector>

#include "sinew/model/model.hpp"

namespace sinew {

struct NamedConfiguration {
  std::string name;
  VectorX q;                          ///< nq
  std::vector<std::string> skipped;   ///< joint names of the state that are not in the Model
};

/// Every group_state of the SRDF file. Throws ModelError for an unreadable file, a value with
/// the wrong number of coordinates or a non-number (naming the state and the joint).
std::vector<NamedConfiguration> load_srdf_configurations(const Model& model, const std::string& path);

/// The group_state `name`; throws ArgumentError listing the states of the file when absent.
VectorX srdf_configuration(const Model& model, const std::string& path, const std::string& name);

}  // namespace sinew
