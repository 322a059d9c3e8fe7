// SPDX-License-Identifier: BSD-3-Clause
// Assembly of the velocity-level contact problem and the solver dispatch; equations in
// include/sinew/contact/problem.hpp (Stewart and Trinkle 1996; Anitescu and Potra 1997).
//
// Contact k between bodies a and b at the world point p, frame F = (n, t1, t2):
//   J_k = F^T (J_b(p) - J_a(p)),  J_x(p) = J_lin - p x J_ang   (columns of x's supporting dofs)
// from the WORLD joint Jacobians of data.J (the velocity of p is v_o + w x p). A is block sparse:
// A_kl = J_k M^-1 J_l^T is zero unless contacts k and l touch the same kinematic tree, and J_k
// is nonzero only on k's supporting dofs, so each block costs 9 |dofs(k)| products.
#include "sinew/contact/problem.hpp"

#include <algorithm>
#include <functional>

#include "rows.hpp"
#include "scratch.hpp"
#include "sinew/dynamics/cholesky.hpp"
#include "sinew/dynamics/crba.hpp"
#include "sinew/kinematics/jacobian.hpp"

namespace sinew::contact {

const char* to_string(SolveStatus s) {
  switch (s) {
    case SolveStatus::Converged: return "converged";
    case SolveStatus::MaxIterations: return "max iterations";
    case SolveStatus::Infeasible: return "infeasible";
    case SolveStatus::NumericalFailure: return "numerical failure";
    case SolveStatus::TooManyContacts: return "too many contacts";
  }
  return "unknown";
}

const char* solver_type_name(SolverType t) {
  switch (t) {
    case SolverType::Convex: return "convex";
    case SolverType::PGS: return "pgs";
    case SolverType::Lemke: return "lemke";
  }
  return "unknown";
}

namespace {

constexpr int kLemkeMaxContacts = 48;  // Lemke's dense tableau is sized for this many contacts
constexpr int kLemkeVarsPerContact = 6;  // with Pyramid4: normal, 4 facet directions, slack

int tree_of(const Model& model, int body) {
  return body == 0 || model.supports[body].empty() ? 0 : model.supports[body].front();
}

int block_of(const SolverWorkspace& ws, const Model& model, int tree) {
  if (tree == 0) return -1;
  const std::vector<int>& b = ws.scratch->convex.block_begin;
  for (std::size_t t = 0; t + 1 < b.size(); ++t)
    if (b[t] == model.joints[tree].idx_v) return static_cast<int>(t);
  return -1;
}

// Adds sign * F^T J_x(p) to the 3 rows of J at `row`, and appends x's dofs to the list.
void add_body_rows(const Model& model, const Data& data, int body, const Vector3& p, const Matrix3& F,
                   double sign, int row, SolverWorkspace& ws, int& n) {
  if (body == 0) return;
  int* dofs = ws.dofs.data() + 2 * ws.nv * (row / 3);
  for (int j : model.supports[body]) {
    const JointModel& jm = model.joints[j];
    for (int d = jm.idx_v; d < jm.idx_v + jm.nv; ++d) {
      const auto col = data.J.col(d);
      const Vector3 lin = col.head<3>() - p.cross(col.tail<3>());
      ws.J.block<3, 1>(row, d) += sign * (F.transpose() * lin);
      bool seen = false;  // a dof shared by both bodies (same tree) is listed once
      for (int i = 0; i < n && !seen; ++i) seen = dofs[i] == d;
      if (!seen) dofs[n++] = d;
    }
  }
}

// The last step's impulse of the nearest contact with the same geom pair (zero if none).
Vector3 warm_start(const SolverWorkspace& ws, const ContactPoint& c) {
  Vector3 best = Vector3::Zero();
  double best_d2 = 1e300;
  for (int k = 0; k < ws.nc_prev; ++k) {
    const ContactPoint& o = ws.contacts_prev[k];
    if (o.geom_a != c.geom_a || o.geom_b != c.geom_b) continue;
    const double d2 = (o.position - c.position).squaredNorm();
    if (d2 < best_d2) best_d2 = d2, best = ws.lambda_prev.segment<3>(3 * k);
  }
  return best;
}

}  // namespace

SolverWorkspace::SolverWorkspace(const Model& model, int max_contacts_)
    : nv(model.nv),
      max_contacts(max_contacts_),
      J(MatrixX::Zero(3 * max_contacts_, model.nv)),
      A(MatrixX::Zero(3 * max_contacts_, 3 * max_contacts_)),
      c(VectorX::Zero(3 * max_contacts_)),
      c_free(VectorX::Zero(3 * max_contacts_)),
      lambda(VectorX::Zero(3 * max_contacts_)),
      dv(VectorX::Zero(model.nv)),
      contacts(max_contacts_),
      dofs(2 * model.nv * max_contacts_, 0),
      ndofs(max_contacts_, 0),
      Jc(6 * static_cast<std::size_t>(model.nv) * max_contacts_, 0.0),
      Y(3 * static_cast<std::size_t>(model.nv) * max_contacts_, 0.0),
      order(2 * static_cast<std::size_t>(model.nv), 0),
      tree_a(max_contacts_, 0),
      tree_b(max_contacts_, 0),
      block_a(max_contacts_, -1),
      block_b(max_contacts_, -1),
      v_free(VectorX::Zero(model.nv)),
      contacts_prev(max_contacts_),
      lambda_prev(VectorX::Zero(3 * max_contacts_)),
      scratch(std::make_unique<detail::SolverScratch>()) {
  const int m = 3 * max_contacts_, n = model.nv;
  ConvexScratch& convex = scratch->convex;
  PgsScratch& pgs = scratch->pgs;
  LemkeScratch& lemke = scratch->lemke;
  convex.H = MatrixX::Zero(n, n);
  convex.HJ = Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, 2 * n);
  convex.v = convex.g = convex.dir = convex.Mdir = convex.tmp = VectorX::Zero(n);
  convex.y = convex.dy = convex.lambda = convex.R = convex.c_ref = convex.S = VectorX::Zero(m);
  convex.mu = VectorX::Zero(max_contacts_);
  for (int d = 0; d < model.nv; ++d)
    if (model.friction.size() == model.nv && model.friction[d] > 0.0) friction_dofs.push_back(d);
  const auto nf = static_cast<Eigen::Index>(friction_dofs.size());
  friction_torque = friction_weight = friction_lambda = friction_v = VectorX::Zero(nf);
  for (Eigen::Index i = 0; i < nf; ++i) friction_torque[i] = model.friction[friction_dofs[static_cast<std::size_t>(i)]];
  convex.fR = convex.fF = convex.fref = convex.fy = convex.fdy = convex.flambda = convex.fH = VectorX::Zero(nf);
  convex.Hy.assign(max_contacts_, Matrix3::Zero());
  convex.line.assign(max_contacts_, ConvexScratch::Line{});
  for (int j = 1; j < model.njoints(); ++j)  // the trees: joints hanging from the world
    if (model.joints[j].parent == 0) convex.block_begin.push_back(model.joints[j].idx_v);
  convex.block_begin.push_back(model.nv);
  const std::size_t nb = convex.block_begin.size() - 1;
  convex.pattern.assign(nb * nb, 0);
  pgs.target = pgs.c = VectorX::Zero(m);
  pgs.mu_s = pgs.mu_k = VectorX::Zero(max_contacts_);
  pgs.nbr.assign(static_cast<std::size_t>(max_contacts_) * max_contacts_, 0);
  pgs.nbr_begin.assign(static_cast<std::size_t>(max_contacts_) + 1, 0);
  const int nl = std::min(max_contacts_, kLemkeMaxContacts) * kLemkeVarsPerContact;
  lemke.max_vars = nl;
  lemke.M = MatrixX::Zero(nl, nl);
  lemke.q = lemke.z = lemke.shift = VectorX::Zero(nl);
  lemke.lcp = LemkeWorkspace(nl);
  lemke.tree_root.assign(static_cast<std::size_t>(model.njoints()), 0);
  lemke.key.assign(max_contacts_, 0), lemke.placed.assign(max_contacts_, 0), lemke.perm.assign(max_contacts_, 0);
  lemke.island_begin.assign(static_cast<std::size_t>(max_contacts_) + 1, 0);
  set_reference_configuration(model, neutral(model), *this);
}

SolverWorkspace::~SolverWorkspace() = default;
SolverWorkspace::SolverWorkspace(const SolverWorkspace&) = default;
SolverWorkspace& SolverWorkspace::operator=(const SolverWorkspace&) = default;
SolverWorkspace::SolverWorkspace(SolverWorkspace&&) noexcept = default;
SolverWorkspace& SolverWorkspace::operator=(SolverWorkspace&&) noexcept = default;

// MuJoCo's body_invweight0 (engine_setconst.c): A = J_c M^-1 J_c^T for the body's centre of
// mass c (world-aligned, translation rows; J_c = J_lin - c x J_ang from the world joint
// Jacobians), w = trace(A) / 3; a body with no dofs has 0.
void set_reference_configuration(const Model& model, ConstVectorRef q, SolverWorkspace& ws) {
  model.check_q(q.size());
  Data data(model);
  compute_joint_jacobians(model, data, q);
  crba(model, data, q);
  ws.body_weight.assign(static_cast<std::size_t>(model.njoints()), 0.0);
  if (model.nv == 0 || !factorize_mass_matrix(model, data)) return;
  MatrixX Minv = MatrixX::Identity(model.nv, model.nv), Jc(model.nv, 3);
  solve_mass_matrix_columns(model, data, Minv);
  for (int b = 1; b < model.njoints(); ++b) {
    const Vector3 c = data.oMi[b].act(model.inertias[b].lever);
    Jc.setZero();
    for (int j : model.supports[b])
      for (int d = model.joints[j].idx_v; d < model.joints[j].idx_v + model.joints[j].nv; ++d) {
        const auto col = data.J.col(d);
        Jc.row(d) = (col.head<3>() - c.cross(col.tail<3>())).transpose();
      }
    ws.body_weight[b] = (Jc.transpose() * Minv * Jc).trace() / 3.0;
  }
  // dof_invweight0: (M^-1)_dd, averaged over the translations and over the rotations of a
  // free-flyer (and over a spherical joint's three), as MuJoCo
  VectorX w = Minv.diagonal();
  for (int j = 1; j < model.njoints(); ++j) {
    const JointModel& jm = model.joints[j];
    for (int b = 0; b + 2 < jm.nv; b += 3) w.segment<3>(jm.idx_v + b).setConstant(w.segment<3>(jm.idx_v + b).mean());
  }
  for (std::size_t i = 0; i < ws.friction_dofs.size(); ++i) ws.friction_weight[static_cast<Eigen::Index>(i)] = w[ws.friction_dofs[i]];
}

SolveStatus assemble(const Model& model, const Data& data, std::span<const ContactPoint> contacts,
                     ConstVectorRef v, ConstVectorRef v_free, double dt, SolverWorkspace& ws) noexcept {
  // clear the last step's entries of J (only its contacts' supporting dofs were written)
  for (int k = 0; k < ws.nc; ++k) {
    const int* dk = ws.dofs.data() + 2 * ws.nv * k;
    for (int i = 0; i < ws.ndofs[k]; ++i) ws.J.block<3, 1>(3 * k, dk[i]).setZero();
  }
  // keep the last step's impulses for the warm start
  for (int k = 0; k < ws.nc; ++k) ws.contacts_prev[k] = ws.contacts[k];
  ws.lambda_prev.head(3 * ws.nc) = ws.lambda.head(3 * ws.nc);
  ws.nc_prev = ws.nc;
  ws.nc = 0;
  ws.dt = dt;
  ws.assembled = true;
  ws.delassus_ready = false;
  ws.v_free = v_free;
  if (static_cast<int>(contacts.size()) > ws.max_contacts) return SolveStatus::TooManyContacts;
  const int nc = static_cast<int>(contacts.size());
  for (int k = 0; k < nc; ++k) {
    const ContactPoint& cp = contacts[k];
    ws.contacts[k] = cp;
    int n = 0;
    add_body_rows(model, data, cp.body_b, cp.position, cp.frame, 1.0, 3 * k, ws, n);
    add_body_rows(model, data, cp.body_a, cp.position, cp.frame, -1.0, 3 * k, ws, n);
    ws.ndofs[k] = n;
    const int* dk = ws.dofs.data() + 2 * ws.nv * k;
    double* jc = ws.Jc.data() + 6 * ws.nv * k;
    for (int i = 0; i < n; ++i) Eigen::Map<Vector3>(jc + 3 * i) = ws.J.block<3, 1>(3 * k, dk[i]);
    ws.tree_a[k] = tree_of(model, cp.body_a);
    ws.tree_b[k] = tree_of(model, cp.body_b);
    ws.block_a[k] = block_of(ws, model, ws.tree_a[k]);
    ws.block_b[k] = block_of(ws, model, ws.tree_b[k]);
    ws.lambda.segment<3>(3 * k) = warm_start(ws, cp);
  }
  ws.nc = nc;
  ws.dv = v;  // scratch: the pre-step velocity as a VectorX
  for (std::size_t i = 0; i < ws.friction_dofs.size(); ++i) ws.friction_v[static_cast<Eigen::Index>(i)] = ws.dv[ws.friction_dofs[i]];
  for (int k = 0; k < nc; ++k) {
    ws.c_free.segment<3>(3 * k) = detail::rows_times(ws, k, ws.v_free);
    ws.c.segment<3>(3 * k) = detail::rows_times(ws, k, ws.dv);
  }
  ws.dv.setZero();
  return SolveStatus::Converged;
}

// A = J M^-1 J^T with M = U^T D U (data.Ltdl: U unit upper triangular over the tree, D its
// diagonal): A = Y^T D^-1 Y, Y = U^-T J^T. The solve with U^T runs from the leaves to the root,
// so a column supported on the contact bodies' root paths P stays on P (Featherstone 2008,
// section 6.5; MuJoCo's backsubM2): per contact, O(|P| depth), and A_kl sums over P_k only.
void compute_delassus(const Model& model, const Data& data, SolverWorkspace& ws) noexcept {
  if (ws.delassus_ready) return;
  ws.delassus_ready = true;
  const int nc = ws.nc, m = 3 * nc, nv = ws.nv;
  if (nc == 0 || !ws.assembled) return;
  const MatrixX& U = data.Ltdl;
  std::fill(ws.Y.begin(), ws.Y.begin() + static_cast<std::ptrdiff_t>(3) * nv * nc, 0.0);
  for (int k = 0; k < nc; ++k) {
    const int n = ws.ndofs[k];
    const int* dk = ws.dofs.data() + 2 * nv * k;
    int* order = ws.order.data();
    for (int i = 0; i < n; ++i) order[i] = dk[i];
    std::sort(order, order + n, std::greater<int>());  // leaves first
    double* y = ws.Y.data() + 3 * nv * k;
    const double* jc = ws.Jc.data() + 6 * nv * k;
    for (int i = 0; i < n; ++i) Eigen::Map<Vector3>(y + 3 * dk[i]) = Eigen::Map<const Vector3>(jc + 3 * i);
    for (int i = 0; i < n; ++i) {
      const int d = order[i];
      const Vector3 yd = Eigen::Map<const Vector3>(y + 3 * d);
      for (int a = model.dof_parent[d]; a >= 0; a = model.dof_parent[a]) Eigen::Map<Vector3>(y + 3 * a) -= U(a, d) * yd;
    }
  }
  ws.A.topLeftCorner(m, m).setZero();
  for (int k = 0; k < nc; ++k) {
    const int* dk = ws.dofs.data() + 2 * nv * k;
    const double* yk = ws.Y.data() + 3 * nv * k;
    for (int l = k; l < nc; ++l) {
      if (!detail::share_tree(ws, k, l)) continue;
      const double* yl = ws.Y.data() + 3 * nv * l;
      Matrix3 Akl = Matrix3::Zero();
      for (int i = 0; i < ws.ndofs[k]; ++i) {
        const int d = dk[i];
        Akl.noalias() += Eigen::Map<const Vector3>(yk + 3 * d) * (Eigen::Map<const Vector3>(yl + 3 * d).transpose() / U(d, d));
      }
      ws.A.block<3, 3>(3 * k, 3 * l) = Akl;
      if (l != k) ws.A.block<3, 3>(3 * l, 3 * k) = Akl.transpose();
    }
  }
}

SolveStatus assemble(const Model& model, const Data& data, std::span<const ContactPoint> contacts,
                     ConstVectorRef v_free, double dt, SolverWorkspace& ws) noexcept {
  return assemble(model, data, contacts, v_free, v_free, dt, ws);
}

SolveStatus solve(const Model& model, const Data& data, const SolverOptions& options, SolverWorkspace& ws) noexcept {
  if (ws.nc == 0 && !(options.type == SolverType::Convex && options.joint_friction && !ws.friction_dofs.empty())) {
    ws.dv.setZero();
    ws.iterations = 0;
    ws.residual = 0.0;
    return SolveStatus::Converged;
  }
  switch (options.type) {
    case SolverType::Convex: return solve_convex(model, data, options, ws);
    case SolverType::PGS: return solve_pgs(model, data, options, ws);
    case SolverType::Lemke: return solve_lemke(model, data, options, ws);
  }
  return SolveStatus::NumericalFailure;
}

}  // namespace sinew::contact
