#pragma once
// Data: the workspace of one Model, all sizes fixed at construction (one Data per thread).
// Algorithms write their results here; nothing on a control path allocates after this exists.
#include <vector>

#include "sinew/model/model.hpp"
#include "sinew/spatial/inertia.hpp"

namespace sinew {

struct Data {
  explicit Data(const Model& model);

  std::vector<SE3> liMi;     ///< joint i in its parent joint frame
  std::vector<SE3> oMi;      ///< joint i in the world
  std::vector<SE3> oMf;      ///< frame f in the world
  std::vector<Motion> v;     ///< spatial velocity of joint i, in its own frame
  std::vector<Motion> a;     ///< spatial acceleration of joint i, in its own frame
  std::vector<Motion> ov;    ///< spatial velocity of joint i, world frame (time-variation Jacobians)
  Matrix6X J;                ///< joint Jacobians, WORLD convention (6 x nv)
  Matrix6X dJ;               ///< their time derivative, WORLD convention (6 x nv)
  std::vector<double> mass;  ///< mass of the subtree of joint i (mass[0]: whole robot)
  std::vector<Vector3> com;  ///< centre of mass of the subtree of joint i, world frame
  Vector3 vcom = Vector3::Zero();  ///< velocity of the whole-robot centre of mass
  Matrix3X Jcom;                   ///< centre-of-mass Jacobian (3 x nv)

  // ---- dynamics (include/sinew/dynamics/) ----
  std::vector<OriginInertia> Ibody;  ///< body inertias of the Model in origin form (constant)
  std::vector<Force> f;              ///< RNEA: net spatial force transmitted by joint i, its frame
  VectorX tau;                       ///< RNEA result (nv)
  VectorX nle;                       ///< h(q, v) = C v + G (nv)
  VectorX g;                         ///< G(q) (nv)
  /// CRBA result, full symmetric (nv x nv). Entries of dofs on different branches are structurally
  /// zero: they are zeroed here once and never written, so do not write into M.
  MatrixX M;
  std::vector<OriginInertia> Ycrb;  ///< composite inertia of the subtree of joint i, its frame
  /// Sparse L^T D L factor of M (Featherstone 2008, section 6.5): upper triangle holds L^T
  /// (Ltdl(i, k) = L(k, i) for dof i an ancestor of dof k), the diagonal holds D; after
  /// minverse_from_factor the strictly lower part holds W = L^-T transposed (Ltdl(k, i) = W(i, k)).
  MatrixX Ltdl;
  std::vector<int> dof_parent;  ///< parent dof of each dof (-1 at a root), lambda(i) < i
  std::vector<int> dof_subtree_end;  ///< dofs supported by dof i are [i, dof_subtree_end[i])
  MatrixX Minv;                 ///< M^-1 (nv x nv), full symmetric
  VectorX ddq;                  ///< forward dynamics result (nv)
  // ABA workspace (Featherstone 2008, table 7.1)
  std::vector<Matrix6> Yaba;   ///< articulated-body inertia of joint i, its frame
  std::vector<Force> pA;       ///< articulated-body bias force
  std::vector<Motion> c;       ///< velocity-product acceleration v_i x (S qd_i)
  Matrix6X U;                  ///< IA S, per dof
  std::vector<Matrix6> Dinv;   ///< (S^T IA S + armature)^-1, top-left nv_i x nv_i block per joint
  VectorX u;                   ///< tau - S^T pA
  // Centroidal quantities, at the centre of mass with world axes (Orin, Goswami, Lee 2013)
  Matrix6X Ag;   ///< centroidal momentum matrix (6 x nv): h_G = Ag v
  Force hg;      ///< centroidal momentum [linear; angular]
  Force dAg_v;   ///< Agdot v
  Matrix6 Ig;    ///< composite (locked) inertia of the robot at its centre of mass
  std::vector<OriginInertia> oYcrb;  ///< composite inertia of subtree i, world frame
  // Coriolis workspace
  MatrixX C;                   ///< Coriolis matrix C(q, v), Mdot - 2 C skew-symmetric
  std::vector<Matrix6> oB;     ///< per body: 1/2 (v x* I - I v x + (I v) xbar), world, then composite
  std::vector<Matrix6> oYmat;  ///< per body world inertia as 6x6, then composite
  double kinetic_energy = 0.0, potential_energy = 0.0;
  VectorX tmp;  ///< scratch (nv)
  // Derivatives (rnea_derivatives.hpp, aba_derivatives.hpp), world frame, 6 x nv each
  Matrix6X dVdq, dAdq, dAdv, dFdq, dFdv, dFda;
  std::vector<Vector6> oa_gf;    ///< world spatial acceleration minus gravity, per joint
  std::vector<Vector6> of;       ///< world body force, then composite over the subtree
  MatrixX dtau_dq, dtau_dv;      ///< partial derivatives of RNEA (nv x nv; d tau / d a is M), zeros kept as for M
  MatrixX ddq_dq, ddq_dv;        ///< partial derivatives of forward dynamics; d qdd / d tau is Minv
};

}  // namespace sinew
