// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Test and benchmark support (not part of the sinew library): an Orocos KDL chain behind a pimpl.
//
// Debian's KDL is built with Eigen's default alignment, sinew with its own (docs/building.md,
// "Eigen and -march=native"). So kdl_reference.cpp is the only translation unit that sees KDL, it
// is compiled as KDL is, into a shared library that exports only this class (its Eigen code stays
// hidden inside it), and only plain doubles and strings cross this header.
#include <memory>
#include <string>
#include <vector>

#define SINEW_REFERENCE_API __attribute__((visibility("default")))

namespace sinew::reference {

/// A KDL chain from `base` to `tip` of a URDF, built with kdl_parser::treeFromFile and
/// KDL::Tree::getChain. Segment k (0-based) of the chain ends at the frame of link
/// segment_names()[k]; its joint is segment_joint_names()[k] (type None for fixed joints).
class SINEW_REFERENCE_API KdlChain {
 public:
  /// Throws std::runtime_error when the file cannot be parsed or base/tip are not in the tree.
  KdlChain(const std::string& urdf_path, const std::string& base, const std::string& tip);
  ~KdlChain();
  KdlChain(KdlChain&&) noexcept;
  KdlChain& operator=(KdlChain&&) noexcept;

  int num_joints() const;    ///< moving joints of the chain (size of q)
  int num_segments() const;  ///< segments of the chain (fixed joints included)
  /// Names of the moving joints, in KDL's q order.
  std::vector<std::string> joint_names() const;
  /// Per segment: the child link name and the joint name.
  std::vector<std::string> segment_names() const;
  std::vector<std::string> segment_joint_names() const;

  /// Pose of the end of the first `segments` segments (-1: the whole chain, i.e. the tip) in the
  /// base frame, as 12 doubles: rotation row-major (9) then translation (3).
  /// q has num_joints() entries in joint_names() order. Throws on a KDL solver error.
  std::vector<double> fk(const std::vector<double>& q, int segments = -1) const;
  /// KDL Jacobian (ChainJntToJacSolver) of the same frame: 6 x num_joints(), row-major, rows
  /// [linear; angular], reference point at that frame's origin, axes of the base frame.
  std::vector<double> jacobian(const std::vector<double>& q, int segments = -1) const;

  // ---- inverse kinematics (the TRAC-IK paper's baselines) -----------------------------------
  /// ChainIkSolverPos_NR_JL with ChainIkSolverVel_pinv, maxiter 1, called again from its last
  /// result until it converges (eps per twist component) or timeout_s passes, as TRAC-IK's
  /// ik_tests.cpp does. pose12 as fk() returns it (tip in the base frame). Returns whether it
  /// converged; q_out holds the last iterate.
  bool ik_nr_jl(const std::vector<double>& lower, const std::vector<double>& upper, const std::vector<double>& pose12,
                const std::vector<double>& seed, double eps, double timeout_s, std::vector<double>& q_out) const;
  /// ChainIkSolverPos_LMA (weights L = 1, eps, 500 iterations, no joint limits), one call.
  bool ik_lma(const std::vector<double>& pose12, const std::vector<double>& seed, double eps, std::vector<double>& q_out) const;

  // ---- dynamics (ChainIdSolver_RNE, ChainDynParam, ChainFdSolver_RNE) ----------------------
  /// Gravity (base frame) of the dynamics solvers below; default (0, 0, -9.81). Recreates them.
  void set_gravity(double gx, double gy, double gz);
  /// ChainIdSolver_RNE::CartToJnt: torques for q, qd, qdd (num_joints() each). f_ext: empty (no
  /// external wrenches) or 6 doubles per segment [force; torque], KDL's convention (the wrench
  /// acting on the segment, expressed in the segment's tip frame, reference point at its origin).
  std::vector<double> inverse_dynamics(const std::vector<double>& q, const std::vector<double>& qd,
                                       const std::vector<double>& qdd, const std::vector<double>& f_ext = {}) const;
  /// ChainDynParam::JntToMass: num_joints() x num_joints(), row-major.
  std::vector<double> mass_matrix(const std::vector<double>& q) const;
  /// ChainDynParam::JntToGravity.
  std::vector<double> gravity_torque(const std::vector<double>& q) const;
  /// ChainDynParam::JntToCoriolis: C(q, qd) qd.
  std::vector<double> coriolis_torque(const std::vector<double>& q, const std::vector<double>& qd) const;
  /// ChainFdSolver_RNE::CartToJnt (no external wrenches): qdd for q, qd, tau.
  std::vector<double> forward_dynamics(const std::vector<double>& q, const std::vector<double>& qd,
                                       const std::vector<double>& tau) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sinew::reference
