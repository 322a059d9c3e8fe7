// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Kinematic analysis of a Jacobian J (m x n, m <= 6), from the singular values s_1 >= ... >= s_m:
//   manipulability w = sqrt(det(J J^T)) = prod s_i           (Yoshikawa 1985)
//   condition number k = s_max / s_min                        (+inf when rank deficient)
//   manipulability ellipsoid {J qd : |qd| <= 1}: axes = left singular vectors, lengths = s_i
// Singularity classes for arms (Siciliano et al. 2009, section 3.3):
//   aligned axes:  two revolute axes on one line (wrist or shoulder alignment);
//   boundary:      the lost end-effector direction points along the arm (stretched or folded);
//   internal:      any other rank loss inside the workspace.
// All functions work on fixed-capacity (6 x 6) storage and do not allocate.
#include <cstdint>
#include <vector>

#include "sinew/model/configuration.hpp"
#include "sinew/model/data.hpp"

namespace sinew {

struct Ellipsoid {
  Eigen::Matrix<double, 6, 6> axes = Eigen::Matrix<double, 6, 6>::Zero();  ///< columns: unit axes (first m used)
  Vector6 lengths = Vector6::Zero();  ///< semi-axis lengths, descending
  int dim = 0;
};

double manipulability(const Eigen::Ref<const MatrixX>& J) noexcept;
double condition_number(const Eigen::Ref<const MatrixX>& J) noexcept;
Ellipsoid manipulability_ellipsoid(const Eigen::Ref<const MatrixX>& J) noexcept;

enum class SingularityType : std::uint8_t { Regular, AlignedAxes, Boundary, Internal };
const char* singularity_type_name(SingularityType t);

struct SingularityReport {
  SingularityType type = SingularityType::Regular;
  double sigma_min = 0.0, sigma_max = 0.0;
  double manipulability = 0.0;
  int joint_a = -1, joint_b = -1;  ///< the aligned pair, for AlignedAxes (joint indices)
  Vector6 lost_direction = Vector6::Zero();  ///< task direction (LWA, [lin; ang]) with the least gain
};

/// Classifies the configuration of a serial arm for `frame` (data must hold forward kinematics and
/// joint Jacobians for q: call compute_joint_jacobians first). Near-singular means
/// sigma_min < tol * sigma_max.
SingularityReport classify_singularity(const Model& model, const Data& data, int frame, double tol = 1e-3) noexcept;

/// One point of a path report: its configuration's analysis for the frame.
struct PathPoint {
  double s = 0.0;                  ///< path parameter in [0, 1]
  SingularityReport report;
  double condition_number = 0.0;   ///< sigma_max / sigma_min (+inf when rank deficient)
};

/// Analysis along the straight joint-space path q(s) = interpolate(q0, q1, s) at `steps` + 1
/// evenly spaced s (steps >= 1); the least-manipulable point of the path is the minimum of
/// report.manipulability over the points. Allocates its result (not a control-path call).
std::vector<PathPoint> singularity_report_along(const Model& model, int frame, ConstVectorRef q0, ConstVectorRef q1,
                                                int steps, double tol = 1e-3);

}  // namespace sinew
