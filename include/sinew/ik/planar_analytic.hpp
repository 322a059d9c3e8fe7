// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Closed-form IK of planar 2R and 3R arms, detected from the Model's geometry: the chain from the
// root to the tip frame has exactly 2 or 3 moving joints, all revolute with parallel axes, and the
// joint origins and the tip lie in one plane perpendicular to them. In that plane, with link i
// from joint i to joint i + 1 (the last to the tip), of length l_i and absolute angle b_i:
//   2R (position x, y of the tip):  c2 = (x^2 + y^2 - l1^2 - l2^2) / (2 l1 l2),  b2 - b1 = +-acos(c2),
//                                    b1 = atan2(y, x) - atan2(l2 sin(b2 - b1), l1 + l2 cos(b2 - b1))
//   3R (x, y and the tip heading phi): the wrist (x, y) - l3 (cos phi, sin phi) by 2R, b3 = phi
// Joint angles follow from the b_i and the link angles at q = 0. Every solution is returned (up to
// 2), filtered by the joint limits and sorted by distance to a seed. Reference: Craig 2005, 4.4.
#include <array>
#include <optional>

#include "sinew/model/configuration.hpp"

namespace sinew {

struct PlanarArm {
  int dof = 0;                        ///< 2 or 3
  std::array<int, 3> joints{};        ///< joint indices, root to tip
  std::array<double, 3> length{};     ///< link lengths
  std::array<double, 3> zero_angle{}; ///< absolute link angles at q = 0 (in the plane)
  std::array<double, 3> sign{};       ///< +1 when a joint turns counter-clockwise about the plane normal
  SE3 plane;                          ///< plane frame in the world: origin at joint 1, z along the axes
  int tip_frame = 0;
  double tip_zero_heading = 0.0;      ///< angle of the tip's x axis in the plane at q = 0
};

/// The planar arm of `tip_frame`, or nothing when the chain is not a planar 2R / 3R arm.
std::optional<PlanarArm> detect_planar_arm(const Model& model, int tip_frame);

struct PlanarSolutions {
  int count = 0;
  std::array<VectorX, 2> q;  ///< full configurations (the seed's values for the other joints)
};

/// All solutions reaching `target` (3R: position and heading in the plane; 2R: position), within
/// limits, closest to `seed` first. A target off the plane (beyond 1e-9 m) has no solution.
/// A few hundred flops; the returned configurations are copies of the seed (they allocate).
PlanarSolutions planar_ik(const Model& model, const PlanarArm& arm, const SE3& target, ConstVectorRef seed);

}  // namespace sinew
