// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Closed-form IK of 6R arms, every solution (up to 8), detected from the Model's geometry.
//
// The chain from the root to the tip frame is written as a product of exponentials with the
// axes at q = 0 (read from the Model, so zero-pose offsets and any base / tool placement are
// included): T(q) = G1(q1) ... G6(q6) M, G_k the rotation by q_k about the line (w_k, p_k),
// R_k = Rot(w_k, q_k) its rotation part. Two families are accepted:
//
//  SphericalWrist (Pieper 1968): axes 4, 5, 6 meet in one point W (the wrist centre, at q = 0
//   W0), and axes 2 and 3 are parallel (direction u = w2) while axis 1 is not parallel to them
//   (any angle: PUMA 560, KUKA KR, ABB IRB, Fanuc and Staubli geometries, with shoulder and
//   elbow offsets of any length). Other first-three-joint geometries (three intersecting axes,
//   axis 1 parallel to 2, skew 2 and 3) are refused: detection returns nullopt.
//   Position. The target W_t = T_goal M^-1 W0. Rotations about axes parallel to u keep the
//   u-component of a point, so  u . Rot(w1, -q1)(W_t - p1) = u . (W0 - p1)  fixes q1 (2 roots);
//   the rotated-back W_t then lies in W0's plane normal to u, where joints 2 and 3 are a planar
//   2R arm (links l2 = p3 - p2, l3 = W0 - p3, projected):  |d|^2 = l2^2 + l3^2 + 2 l2 l3 cos(..)
//   gives q3 (2 roots, elbow up / down) and then q2.
//   Orientation. R4 R5 R6 = Rw = (R1 R2 R3)^T R_goal R_M^T; w4 . Rw w6 = w4 . Rot(w5, q5) w6
//   gives q5 (2 roots, wrist flip), then q4 by Paden-Kahan subproblem 1 (Rot(w4, q4) Rot(w5,
//   q5) w6 = Rw w6) and q6 by subproblem 1 on a vector normal to w6.
//
//  UniversalRobots (Hawkins 2013, "Analytic inverse kinematics for the Universal Robots UR-5 /
//   UR-10 arms"; here in product-of-exponentials form): axes 2, 3, 4 parallel (u), axis 1 not
//   parallel to them, axes 5 and 6 meet in a point Q (at q = 0 Q0), axis 5 not parallel to u.
//   The wrist is not spherical (d5, d6 != 0). Q_t = T_goal M^-1 Q0 gives q1 by the same
//   u-component equation (2 roots: shoulder left / right); then N = R1^T R_goal R_M^T =
//   Rot(u, q2 + q3 + q4) R5 R6 and u . N w6 = u . Rot(w5, q5) w6 gives q5 (2 roots); q6 by
//   subproblem 1 from Rot(w6, q6) N^T u = R5^T u; the sum q234 from Rot(u, q234) = N R6^T R5^T;
//   the point p4 on axis 4 must be at  p1 + R1^T (Q_t - p1) - Rot(u, q234)(Q0 - p4), a planar
//   2R problem for q2, q3 (2 roots), and q4 = q234 - q2 - q3 (signs of the axes included).
//
// Singular cases (the wrist centre on axis 1, aligned wrist axes 4 and 6, aligned axes 1 and 6
// of a UR) leave one angle free: it takes the seed's value and the status says Singular. Every
// angle is then mapped to the 2 pi-equivalent nearest the seed within the joint limits (one
// representative per branch: a joint with +-2 pi limits does not double the count); solutions
// beyond the limits are dropped, duplicates merged, and the rest sorted by distance to the seed.
// Angles carry their cosine and sine (from the subproblems, algebraically): one atan2 per output
// angle and no cos / sin. analytic_6r_ik() is noexcept and does not allocate.
#include <array>
#include <cstdint>
#include <optional>

#include "sinew/model/configuration.hpp"

namespace sinew {

enum class Analytic6RKind : std::uint8_t { SphericalWrist, UniversalRobots };
const char* analytic_6r_kind_name(Analytic6RKind k);

/// The geometry of a 6R arm, read from the Model at q = 0 (world frame).
struct Analytic6RArm {
  Analytic6RKind kind = Analytic6RKind::SphericalWrist;
  int tip_frame = 0;
  int nq = 0;                           ///< of the model (size of the seed and of full configurations)
  std::array<int, 6> idx_q{};           ///< q index of each chain joint, root to tip
  std::array<Vector3, 6> axis, point;   ///< w_k and a point p_k of each joint axis at q = 0
  std::array<double, 6> lower{}, upper{};
  SE3 tip_zero;                         ///< M: the tip at q = 0
  Vector3 centre = Vector3::Zero();     ///< W0 (wrist centre) or Q0 (axes 5 and 6), at q = 0
  Vector3 centre_tip = Vector3::Zero(); ///< the same point in the tip frame
  double s3 = 1, s4 = 1;                ///< w3 = s3 u, w4 = s4 u (UR) with u = w2
  Vector3 plane_a = Vector3::Zero(), plane_b = Vector3::Zero();  ///< basis of the plane normal to u (a x b = u)
  Vector3 normal6 = Vector3::Zero();    ///< a unit vector normal to w6
  Eigen::Vector2d link2 = Eigen::Vector2d::Zero(), link3 = Eigen::Vector2d::Zero();  ///< planar 2R links (plane_a, plane_b)
  double elbow_beta = 0, elbow_cos = 1, elbow_sin = 0;  ///< angle from link2 to link3 at q = 0
};

/// Arms with a spherical wrist (Pieper), or nothing.
std::optional<Analytic6RArm> detect_spherical_wrist_arm(const Model& model, int tip_frame);
/// UR-family arms (axes 2, 3, 4 parallel, axes 5 and 6 meeting), or nothing.
std::optional<Analytic6RArm> detect_ur_arm(const Model& model, int tip_frame);
/// Either family (the spherical wrist first), or nothing.
std::optional<Analytic6RArm> detect_analytic_6r(const Model& model, int tip_frame);

enum class Analytic6RStatus : std::uint8_t {
  Solved,         ///< count >= 1 solutions within the limits
  Singular,       ///< count >= 1, but an angle was free (set to the seed's value)
  OutOfLimits,    ///< the pose is reachable, but by no configuration within the limits
  Unreachable,    ///< no configuration reaches the pose
  InvalidTarget,  ///< non-finite pose, or a seed that is not nq long or not finite
};
const char* to_string(Analytic6RStatus s);

struct Analytic6RSolutions {
  Analytic6RStatus status = Analytic6RStatus::Unreachable;
  int count = 0;
  std::array<Vector6, 8> q;          ///< chain joint values (root to tip), closest to the seed first
  std::array<double, 8> distance{};  ///< |q_chain - seed_chain|
};

/// Every solution placing the tip frame at `target` (world), within limits, sorted by distance
/// to `seed` (a full configuration, nq). No allocation, no exception.
void analytic_6r_ik(const Analytic6RArm& arm, const SE3& target, ConstVectorRef seed, Analytic6RSolutions& out) noexcept;

/// `q` (nq) with the chain joints set to `chain` (the other entries untouched).
void set_chain_configuration(const Analytic6RArm& arm, const Vector6& chain, VectorRef q) noexcept;

}  // namespace sinew
