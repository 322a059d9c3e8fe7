// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Test and benchmark support (not part of the sinew library): prepares a URDF so that MuJoCo 2.2
// loads the same robot that sinew loads, with no Eigen types crossing (MuJoCo and KDL are Debian's
// baseline-x86-64 builds; see docs/building.md, "Eigen and -march=native").
#include <string>

namespace sinew::reference {

struct MujocoUrdfOptions {
  bool free_flyer = false;      ///< put a floating joint ("root_joint") above the root link
  bool fuse_static = false;     ///< let MuJoCo fuse fixed-joint bodies (the benchmark setting)
  bool balance_inertia = true;  ///< MuJoCo refuses inertias violating A + B >= C (TALOS has one)
};

/// URDF text for mj_loadXML: visual, collision, gazebo and transmission elements removed (meshes
/// are not bundled), a <mujoco><compiler .../></mujoco> block added, and optionally a world link
/// with a floating joint to the root link. Throws std::runtime_error when the file is unreadable.
std::string mujoco_urdf_text(const std::string& urdf_path, const MujocoUrdfOptions& options = {});

/// Writes that text to a temporary file (MuJoCo 2.2 loads only from files) and returns its path.
std::string write_mujoco_urdf(const std::string& urdf_path, const MujocoUrdfOptions& options = {});

}  // namespace sinew::reference
