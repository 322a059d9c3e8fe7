// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Kinematics benchmark: sinew against Orocos KDL and MuJoCo in the same run, with the protocol of
// the protocol of bench/README.md (1000 samples, warm-up, ~1 ms calibrated repeats,
// median over repeats, noinline wrappers followed by a compiler memory clobber).
//
// Rows (one call = everything listed):
//   fk_placements         forward_kinematics(q) + update_frame_placement(ee) | KDL JntToCart | mj_kinematics
//   fk_vel_acc            forward_kinematics(q, v, a)                        | -            | -
//   joint_jacobians       compute_joint_jacobians(q)                         | -            | mj_kinematics + mj_comPos
//   frame_jacobian        compute_joint_jacobians(q) + frame_jacobian(ee, LWA) | KDL JntToJac | + mj_jac (EE point)
//   frame_jacobian_chain  compute_frame_jacobian(q, ee, LWA)                 | KDL JntToJac | -
//   com_jacobian          jacobian_center_of_mass(q)                         | -            | + mj_jacSubtreeCom(0)
// MuJoCo rows copy qpos into mjData on every call. KDL is timed for fixed-base models only.
#include <optional>
#include <string>
#include <vector>

namespace sinew::bench {

struct KinBenchRow {
  std::string algorithm;
  double sinew_ns;
  std::optional<double> kdl_ns, mujoco_ns;
};

struct KinBenchOptions {
  std::string urdf_path;
  bool free_flyer = false;
  /// Empty: the model's standard end effector (ur5 ee_link, panda panda_hand, solo12 FL_FOOT,
  /// talos left_sole_link) when present, otherwise the last frame of the longest chain.
  std::string frame;
  double seconds_per_case = 0.2;
};

/// Times every row; throws sinew::Error on bad input (unreadable URDF, unknown frame, bad time).
std::vector<KinBenchRow> run_kin_bench(const KinBenchOptions& options);

}  // namespace sinew::bench
