// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Data: the workspace of one Model, all sizes fixed at construction (one Data per thread).
// Algorithms write their results here, grouped below by the algorithm that fills them; each field
// holds one quantity. Nothing on a control path allocates once a Data exists; the buffers of the
// analytic derivatives are made on request (reserve_derivatives), or by the first derivative call.
#include <optional>
#include <vector>

#include "sinew/model/model.hpp"
#include "sinew/spatial/inertia.hpp"

namespace sinew {

/// Buffers of the analytic derivatives (rnea_derivatives, forward_dynamics_derivatives), world
/// frame: per dof the derivatives of the joints' spatial velocity, acceleration and force.
struct DerivativeData {
  explicit DerivativeData(const Model& model);
  Matrix6X dVdq, dAdq, dAdv, dFdq, dFdv, dFda;  ///< 6 x nv each
  std::vector<Vector6> oa_gf;  ///< world spatial acceleration minus gravity, per joint
  std::vector<Vector6> of;     ///< world body force, then composite over the subtree
  /// Partial derivatives of RNEA (nv x nv; d tau / d a is M). Entries of dofs on different
  /// branches are structurally zero: zeroed once, never written.
  MatrixX dtau_dq, dtau_dv;
  MatrixX ddq_dq, ddq_dv;  ///< partial derivatives of forward dynamics; d qdd / d tau is Minv
};

struct Data {
  explicit Data(const Model& model);

  // ---- forward_kinematics, update_frame_placement(s), compute_joint_jacobians ----
  std::vector<SE3> liMi;     ///< joint i in its parent joint frame
  std::vector<SE3> oMi;      ///< joint i in the world
  std::vector<SE3> oMf;      ///< frame f in the world
  std::vector<Motion> v;     ///< spatial velocity of joint i, in its own frame
  std::vector<Motion> a;     ///< spatial acceleration of joint i, in its own frame
  std::vector<Motion> ov;    ///< spatial velocity of joint i, world frame (time-variation Jacobians)
  Matrix6X J;                ///< joint Jacobians, WORLD convention (6 x nv)
  Matrix6X dJ;               ///< their time derivative, WORLD convention (6 x nv)

  // ---- center_of_mass, com_jacobian ----
  std::vector<double> mass;  ///< mass of the subtree of joint i (mass[0]: whole robot)
  std::vector<Vector3> com;  ///< centre of mass of the subtree of joint i, world frame
  Vector3 vcom = Vector3::Zero();  ///< velocity of the whole-robot centre of mass
  Matrix3X Jcom;                   ///< centre-of-mass Jacobian (3 x nv)

  // ---- rnea, nonlinear_effects, generalized_gravity ----
  std::vector<Force> f;  ///< net spatial force transmitted by joint i, its frame
  VectorX tau;           ///< RNEA result (nv)
  VectorX nle;           ///< h(q, v) = C v + G (nv)
  VectorX g;             ///< G(q) (nv)

  // ---- crba, factorize_mass_matrix, compute_minverse ----
  /// CRBA result, full symmetric (nv x nv). Entries of dofs on different branches are structurally
  /// zero: they are zeroed here once and never written, so do not write into M.
  MatrixX M;
  std::vector<OriginInertia> Ycrb;  ///< composite inertia of the subtree of joint i, its frame
  /// Sparse L^T D L factor of M (Featherstone 2008, section 6.5): the upper triangle holds L^T
  /// (Ltdl(i, k) = L(k, i) for dof i an ancestor of dof k), the diagonal holds D.
  MatrixX Ltdl;
  MatrixX Minv;  ///< M^-1 (nv x nv), full symmetric
  /// W = L^-T of minverse_from_factor, transposed (Wt(k, i) = W(i, k), strictly lower part):
  /// row i of W, nonzero on the subtree of i only, is the contiguous column i.
  MatrixX Wt;

  // ---- aba (Featherstone 2008, table 7.1) ----
  VectorX ddq;                 ///< forward dynamics result (nv)
  std::vector<Matrix6> Yaba;   ///< articulated-body inertia of joint i, its frame
  std::vector<Force> pA;       ///< articulated-body bias force
  std::vector<Motion> c;       ///< velocity-product acceleration v_i x (S qd_i)
  Matrix6X U;                  ///< IA S, per dof
  std::vector<Matrix6> Dinv;   ///< (S^T IA S + armature)^-1, top-left nv_i x nv_i block per joint
  VectorX u;                   ///< tau - S^T pA

  // ---- centroidal, at the centre of mass with world axes (Orin, Goswami, Lee 2013) ----
  Matrix6X Ag;   ///< centroidal momentum matrix (6 x nv): h_G = Ag v
  Force hg;      ///< centroidal momentum [linear; angular]
  Force dAg_v;   ///< Agdot v
  Matrix6 Ig;    ///< composite (locked) inertia of the robot at its centre of mass
  std::vector<OriginInertia> oYcrb;  ///< composite inertia of subtree i, world frame

  // ---- coriolis_matrix (and the RNEA derivatives, which share its per-body terms) ----
  MatrixX C;                   ///< Coriolis matrix C(q, v), Mdot - 2 C skew-symmetric
  std::vector<Matrix6> oB;     ///< per body: 1/2 (v x* I - I v x + (I v) xbar), world, then composite
  std::vector<Matrix6> oYmat;  ///< per body world inertia as 6x6, then composite

  // ---- kinetic_energy, potential_energy ----
  double kinetic_energy = 0.0, potential_energy = 0.0;

  VectorX tmp;  ///< scratch of one call (nv): no result is left here

  // ---- rnea_derivatives, forward_dynamics_derivatives ----
  /// Empty until reserve_derivatives() or the first derivative call (which then allocates once).
  std::optional<DerivativeData> derivatives;
  /// Makes the derivative buffers for `model` now, so that no later call allocates.
  DerivativeData& reserve_derivatives(const Model& model);
};

/// The layout of sinew's types as compiled: a program built with other flags than the library
/// (say -march=native against a baseline build) compares its own layout_here() with the library's
/// layout_of_library(); they differ only if the exported Eigen alignment was overridden.
struct Layout {
  std::size_t data_size, data_align, matrix6_size, matrix6_align;
  bool operator==(const Layout&) const = default;
};
Layout layout_of_library() noexcept;
inline Layout layout_here() noexcept { return {sizeof(Data), alignof(Data), sizeof(Matrix6), alignof(Matrix6)}; }

}  // namespace sinew
