// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Model builders for Denavit-Hartenberg tables.
//
// Standard DH (Denavit & Hartenberg 1955; Spong, Hutchinson, Vidyasagar 2006, section 3.2):
//   {i-1}T{i} = Rz(theta_i + q_i) Tz(d_i) Tx(a_i) Rx(alpha_i)          (revolute joint i)
// Modified DH (Craig 2005, section 3.4):
//   {i-1}T{i} = Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i + q_i) Tz(d_i)
// Prismatic joints add q_i to d_i instead. Joint i moves frame {i}; the model's "flange" frame
// is frame {n}, followed by an optional tool transform as frame "tool".
#include <string>
#include <vector>

#include "sinew/model/builder.hpp"

namespace sinew {

enum class DHConvention : std::uint8_t { Standard, Modified };

/// One row of a DH table. In the modified convention, a and alpha of row i are Craig's a_{i-1}
/// and alpha_{i-1} (the row's own columns, as Craig's table prints them).
struct DHRow {
  double a = 0, alpha = 0, d = 0, theta = 0;  ///< theta (revolute) or d (prismatic) is the offset added to q
  bool prismatic = false;
  JointLimits limits;
  Inertia inertia;  ///< body of link i, expressed in frame {i} (optional; zero by default)
  std::string name; ///< joint name; "joint<i>" when empty, link frame "link<i>"
};

Model build_dh(const std::vector<DHRow>& rows, DHConvention convention, const std::string& name = "dh_robot",
               const SE3& tool = SE3::Identity());

}  // namespace sinew
