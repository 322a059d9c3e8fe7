// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Dynamics with rigid contacts, in operational-space (Schur complement) form of the KKT system
//   [ M   Jc^T ] [ qdd ]   [ tau - h ]
//   [ Jc   0   ] [ -f  ] = [ -gamma  ]         (Jc qdd + gamma = 0, gamma = Jcdot v + stabilisation)
// solved as  qdd0 = M^-1 (tau - h),  (Jc M^-1 Jc^T + rho I) f = -gamma - Jc qdd0,  qdd = qdd0 + M^-1 Jc^T f,
// with the sparse L^T D L factor of M (Featherstone 2008, section 8.1; Wieber's and Pinocchio's
// contact dynamics use the same system). f is the contact force (wrench) exerted on the robot,
// expressed as Jc's rows are. rho = 0 is the exact solution and needs Jc of full row rank; rho > 0
// (damping, e.g. 1e-9 to 1e-6) gives the least-squares/proximal solution for redundant or
// degenerate contact sets (four corners of two coplanar feet, a closed loop of contacts), at the
// price of a constraint violation of order rho |f|.
//
// Impact with restitution e in [0, 1] (Newton's law on the contact velocities):
//   (Jc M^-1 Jc^T + rho I) Lambda = -(1 + e) Jc v_minus,   v_plus = v_minus + M^-1 Jc^T Lambda
// so Jc v_plus = -e Jc v_minus; e = 1 keeps the kinetic energy, e = 0 is a plastic impact.
//
// Contacts are given by frames of the model: a Point contact constrains the frame origin's linear
// velocity (3 rows, world axes), a Frame contact its whole motion (6 rows, LOCAL_WORLD_ALIGNED).
// Stabilisation (Baumgarte): add Kp e_pos + Kd Jc v to gamma before the solve if drift matters.
#include <vector>

#include "sinew/model/configuration.hpp"
#include "sinew/model/data.hpp"

namespace sinew {

struct RigidContact {
  enum class Type : std::uint8_t { Point, Frame };
  int frame = 0;
  Type type = Type::Point;
  int rows() const { return type == Type::Point ? 3 : 6; }
};

enum class ContactDynamicsStatus : std::uint8_t {
  Ok,
  SingularContactSet,  ///< Jc M^-1 Jc^T + rho I is not positive definite: raise rho or remove contacts
  SingularMassMatrix,  ///< M is not positive definite (a model without mass on some dof)
  TooManyRows          ///< more constraint rows than the workspace was made for
};
const char* to_string(ContactDynamicsStatus s);

/// Buffers of the contact solvers, sized once for at most max_rows constraint rows.
struct ContactWorkspace {
  ContactWorkspace(const Model& model, int max_rows);
  int max_rows = 0, rows = 0;
  MatrixX Jc;      ///< max_rows x nv: contact Jacobian (top `rows` rows used)
  VectorX gamma;   ///< max_rows: Jcdot v
  MatrixX MinvJt;  ///< nv x max_rows
  MatrixX S;       ///< max_rows x max_rows: Jc M^-1 Jc^T + rho I, then its Cholesky factor
  VectorX f;       ///< max_rows: contact forces (or impulses)
  VectorX rhs;     ///< max_rows
  MatrixX Jframe;  ///< 6 x nv
};

/// Fills ws.Jc and ws.gamma for the contacts at (q, v): runs forward kinematics with v and zero
/// acceleration and the joint Jacobians. Returns false if the rows exceed ws.max_rows.
bool contact_jacobian(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v,
                      const std::vector<RigidContact>& contacts, ContactWorkspace& ws) noexcept;

/// qdd in data.ddq and the contact forces in ws.f (first ws.rows entries), from ws.Jc and ws.gamma.
ContactDynamicsStatus contact_forward_dynamics(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v,
                                       ConstVectorRef tau, ContactWorkspace& ws, double damping = 0.0) noexcept;

/// v_plus (nv) and the contact impulses in ws.f, from ws.Jc at q.
ContactDynamicsStatus impulse_dynamics(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v_minus,
                               double restitution, ContactWorkspace& ws, VectorRef v_plus, double damping = 0.0) noexcept;

}  // namespace sinew
