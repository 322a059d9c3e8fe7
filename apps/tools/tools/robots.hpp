// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Where the robots the command and the Python module name are: a path, or a bundled model
// (searched in $SINEW_MODELS, then the installed models directory: name, name.urdf,
// name_robot.urdf), and for the biped scenarios also an MJCF scene or `mujoco-humanoid`.
#include <string>

namespace sinew::tools {

/// The URDF path `arg` names; throws Error listing the bundled models.
std::string find_robot(const std::string& arg);

struct BipedRobot {
  std::string path;  ///< a URDF, or an MJCF scene (mjcf)
  std::string srdf;  ///< URDF: the SRDF beside it when there is one (the start posture)
  bool mjcf = false;
};
/// `mujoco-humanoid` (Debian's libmujoco-samples), an MJCF path (.xml), or a URDF as find_robot
/// takes it; throws ArgumentError naming `option` when it is none of them.
BipedRobot find_biped(const std::string& arg, const std::string& option);

}  // namespace sinew::tools
