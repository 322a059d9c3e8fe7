// SPDX-License-Identifier: BSD-3-Clause
// Rigid-contact forward dynamics and impulse dynamics; equations in
// include/sinew/dynamics/contact_dynamics.hpp (Featherstone 2008, section 8.1).
#include "sinew/dynamics/contact_dynamics.hpp"

#include <Eigen/Cholesky>

#include "sinew/dynamics/cholesky.hpp"
#include "sinew/dynamics/crba.hpp"
#include "sinew/dynamics/rnea.hpp"
#include "sinew/kinematics/forward.hpp"
#include "sinew/kinematics/jacobian.hpp"

namespace sinew {

const char* to_string(ContactDynamicsStatus s) {
  switch (s) {
    case ContactDynamicsStatus::Ok: return "ok";
    case ContactDynamicsStatus::SingularContactSet: return "singular contact set";
    case ContactDynamicsStatus::SingularMassMatrix: return "singular mass matrix";
    case ContactDynamicsStatus::TooManyRows: return "too many contact rows";
  }
  return "?";
}

ContactWorkspace::ContactWorkspace(const Model& model, int max_rows_)
    : max_rows(max_rows_),
      Jc(MatrixX::Zero(max_rows_, model.nv)),
      gamma(VectorX::Zero(max_rows_)),
      MinvJt(MatrixX::Zero(model.nv, max_rows_)),
      S(MatrixX::Zero(max_rows_, max_rows_)),
      f(VectorX::Zero(max_rows_)),
      rhs(VectorX::Zero(max_rows_)),
      Jframe(MatrixX::Zero(6, model.nv)) {}

bool contact_jacobian(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v,
                      const std::vector<RigidContact>& contacts, ContactWorkspace& ws) noexcept {
  int rows = 0;
  for (const RigidContact& c : contacts) rows += c.rows();
  if (rows > ws.max_rows) return false;
  data.tmp.setZero();
  forward_kinematics(model, data, q, v, data.tmp);
  compute_joint_jacobians(model, data);
  int r = 0;
  for (const RigidContact& c : contacts) {
    update_frame_placement(model, data, c.frame);
    frame_jacobian(model, data, c.frame, ReferenceFrame::LocalWorldAligned, ws.Jframe);
    // drift: classical acceleration of the frame origin at zero qdd
    const Motion acc = frame_classical_acceleration(model, data, c.frame, ReferenceFrame::LocalWorldAligned);
    const int n = c.rows();
    ws.Jc.middleRows(r, n) = ws.Jframe.topRows(n);
    ws.gamma.segment<3>(r) = acc.linear;
    if (n == 6) ws.gamma.segment<3>(r + 3) = acc.angular;
    r += n;
  }
  ws.rows = rows;
  return true;
}

namespace {

// MinvJt = M^-1 Jc^T and S = Jc M^-1 Jc^T + rho I, factorised in place; M factor must be in data.
ContactDynamicsStatus delassus(const Model& model, Data& data, ContactWorkspace& ws, double damping) {
  const int m = ws.rows;
  auto Y = ws.MinvJt.leftCols(m);
  Y = ws.Jc.topRows(m).transpose();
  solve_mass_matrix_columns(model, data, Y);
  auto S = ws.S.topLeftCorner(m, m);
  S.noalias() = ws.Jc.topRows(m) * Y;
  S.diagonal().array() += damping;
  Eigen::LLT<Eigen::Ref<MatrixX>> llt(S);  // in place: no allocation
  return llt.info() == Eigen::Success ? ContactDynamicsStatus::Ok : ContactDynamicsStatus::SingularContactSet;
}

// x = S^-1 x with the in-place Cholesky factor (lower triangle of ws.S).
void delassus_solve(ContactWorkspace& ws, Eigen::Ref<VectorX> x) {
  const auto L = ws.S.topLeftCorner(ws.rows, ws.rows).triangularView<Eigen::Lower>();
  L.solveInPlace(x);
  L.transpose().solveInPlace(x);
}

}  // namespace

ContactDynamicsStatus contact_forward_dynamics(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v,
                                       ConstVectorRef tau, ContactWorkspace& ws, double damping) noexcept {
  if (ws.rows > ws.max_rows) return ContactDynamicsStatus::TooManyRows;
  nonlinear_effects(model, data, q, v);
  crba(model, data, q);
  if (!factorize_mass_matrix(model, data)) return ContactDynamicsStatus::SingularMassMatrix;
  data.ddq = tau - data.nle;
  solve_mass_matrix(model, data, data.ddq);  // unconstrained qdd0
  const ContactDynamicsStatus st = delassus(model, data, ws, damping);
  if (st != ContactDynamicsStatus::Ok) return st;
  const int m = ws.rows;
  auto f = ws.f.head(m);
  f.noalias() = -ws.Jc.topRows(m) * data.ddq;
  f -= ws.gamma.head(m);
  delassus_solve(ws, f);
  data.ddq.noalias() += ws.MinvJt.leftCols(m) * f;
  return ContactDynamicsStatus::Ok;
}

ContactDynamicsStatus impulse_dynamics(const Model& model, Data& data, ConstVectorRef q, ConstVectorRef v_minus,
                               double restitution, ContactWorkspace& ws, VectorRef v_plus, double damping) noexcept {
  if (ws.rows > ws.max_rows) return ContactDynamicsStatus::TooManyRows;
  crba(model, data, q);
  if (!factorize_mass_matrix(model, data)) return ContactDynamicsStatus::SingularMassMatrix;
  const ContactDynamicsStatus st = delassus(model, data, ws, damping);
  if (st != ContactDynamicsStatus::Ok) return st;
  const int m = ws.rows;
  auto L = ws.f.head(m);
  L.noalias() = -(1.0 + restitution) * (ws.Jc.topRows(m) * v_minus);
  delassus_solve(ws, L);
  v_plus = v_minus;
  v_plus.noalias() += ws.MinvJt.leftCols(m) * L;
  return ContactDynamicsStatus::Ok;
}

}  // namespace sinew
