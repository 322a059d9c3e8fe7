// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Internal to the benchmarks, for the KDL translation units only (compiled WITHOUT -march=native,
// see docs/building.md): the URDF tree and the chain root -> tip with its joints matched
// to sinew's by name, shared by the kinematics and dynamics benchmarks.
#include <kdl/chain.hpp>
#include <kdl/tree.hpp>

#include <string>
#include <vector>

#include "kin_cases.hpp"

namespace sinew::bench {

/// kdl_parser::treeFromFile; false with `error` set when it fails.
bool parse_kdl_tree(const std::string& urdf_path, KDL::Tree& tree, std::string& error);

/// The chain setup.root_link ("" = the tree root) -> setup.tip_link; q_index and dof are the sinew
/// q index and dof of each chain joint. False with `error` set when there is no such chain or a
/// chain joint has no one-dof sinew joint of the same name.
bool make_kdl_chain(const KdlSetup& setup, const KDL::Tree& tree, KDL::Chain& chain, std::vector<int>& q_index,
                    std::vector<int>& dof, std::string& error);

}  // namespace sinew::bench
