// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Internal to the benchmarks: a bundled URDF loaded into MuJoCo as the kinematics and dynamics
// benchmarks need it (reference/mujoco_urdf.hpp with fused static bodies, contacts off, joints
// matched to sinew's by name, the samples' qpos in MuJoCo's layout). C API only.
#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

#include "kin_cases.hpp"

namespace sinew::bench {

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

struct MujocoBenchModel {
  std::unique_ptr<mjModel, MjModelDeleter> model;
  std::vector<std::vector<mjtNum>> qpos;  ///< samples in MuJoCo's qpos layout (w-first quaternions)
  std::vector<int> dof_of_sinew;          ///< MuJoCo dof of each sinew dof (-1: none)
  std::vector<bool> comparable;           ///< sinew dof whose column means the same in both
  std::vector<JointInfo> joint_of_mj;     ///< the sinew joint of each MuJoCo joint
};

/// Loads setup.urdf_path (setup.free_flyer) into `out`; false with `error` set when MuJoCo cannot.
bool load_mujoco_bench_model(const std::string& urdf_path, bool free_flyer, const std::vector<JointInfo>& joints,
                             const Samples& samples, MujocoBenchModel& out, std::string& error);

}  // namespace sinew::bench
