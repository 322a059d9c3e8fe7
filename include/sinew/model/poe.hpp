// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Product of exponentials (Brockett 1984; Lynch & Park, "Modern Robotics", 2017, section 4.1):
//   T(q) = exp([S_1] q_1) ... exp([S_n] q_n) M      (space frame screws S_i = [v_i; w_i])
//   T(q) = M exp([B_1] q_1) ... exp([B_n] q_n)      (body frame, B_i = Ad_{M^-1} S_i)
// A revolute screw has |w| = 1 and v = -w x p for a point p on its axis; a prismatic one w = 0, |v| = 1.
#include <string>
#include <vector>

#include "sinew/model/builder.hpp"

namespace sinew {

struct PoEChain {
  std::vector<Vector6> screws;  ///< space-frame screw axes [v; w], one per joint
  SE3 home;                     ///< M: end-effector pose at q = 0
  std::vector<JointLimits> limits;  ///< optional, one per joint
};

/// Builds a serial Model whose frame "ee" follows T(q); joints are "joint1".."jointn".
Model build_poe(const PoEChain& chain, const std::string& name = "poe_robot");
/// Body-frame screws converted to space-frame ones: S_i = Ad_M B_i.
PoEChain poe_from_body_screws(const std::vector<Vector6>& body_screws, const SE3& home);
}  // namespace sinew
