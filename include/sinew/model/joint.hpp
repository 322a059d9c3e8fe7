// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Joint types and the per-joint part of a Model.
//
// Each joint i carries a frame; its placement in the frame of its parent joint is
//   liMi(q) = placement * X_J(q_i),
// and its velocity is v_J = S v_i with a constant motion subspace S expressed in the joint frame
// (so the bias c_J = Sdot v_i is zero for every type below). Featherstone 2008, section 4.4.
//
//   type        nq  nv  q                                  v (joint frame)
//   revolute     1   1  angle (continuous: unbounded)      angular rate about axis
//   prismatic    1   1  displacement                       rate along axis
//   spherical    4   3  quaternion (x, y, z, w)            angular velocity
//   planar       3   3  x, y, yaw in the joint's xy plane  vx, vy, wz in the moving frame
//   free_flyer   7   6  position, quaternion (x, y, z, w)  [linear; angular] in the moving frame
//
// Continuous joints are revolute joints flagged unbounded: q stays the angle (as in URDF, KDL and
// MuJoCo, so a q vector means the same thing in all of them); `difference` wraps it to (-pi, pi]
// and `random_configuration` samples it in [-pi, pi]; its limits are +-infinity and never read.
#include <cstdint>
#include <string>

#include "sinew/spatial/se3.hpp"

namespace sinew {

enum class JointType : std::uint8_t {
  RevoluteX, RevoluteY, RevoluteZ, Revolute,      // Revolute: about any unit axis
  PrismaticX, PrismaticY, PrismaticZ, Prismatic,  // Prismatic: along any unit axis
  Spherical, Planar, FreeFlyer,
  Universe  // joint 0 only: the fixed world
};

/// Name used in files and in `sinew info` ("revolute", "continuous", "free_flyer", ...).
const char* joint_type_name(JointType t, bool unbounded = false);
int joint_nq(JointType t);
int joint_nv(JointType t);
inline bool is_revolute(JointType t) { return t <= JointType::Revolute; }
inline bool is_prismatic(JointType t) { return t >= JointType::PrismaticX && t <= JointType::Prismatic; }

struct JointModel {
  std::string name;
  JointType type = JointType::Universe;
  bool unbounded = false;  ///< continuous revolute joint
  int parent = 0;          ///< parent joint index (0 is the world)
  int idx_q = 0, idx_v = 0, nq = 0, nv = 0;
  SE3 placement;                       ///< joint frame in the parent joint frame at q = neutral
  Vector3 axis = Vector3::UnitZ();     ///< unit axis of revolute and prismatic joints (joint frame)
};

/// Reference frame in which a Jacobian or a velocity is expressed:
///  - World: spatial velocity of the body expressed in the world frame, at the world origin.
///  - Local: velocity of the frame origin, expressed in the frame's own axes.
///  - LocalWorldAligned: velocity of the frame origin, expressed in the world axes.
enum class ReferenceFrame : std::uint8_t { World, Local, LocalWorldAligned };

}  // namespace sinew
