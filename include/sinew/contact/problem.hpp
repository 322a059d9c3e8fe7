#pragma once
// The velocity-level contact problem of one time step, and the solvers' common entry point.
// (Contract between the solvers and the simulator; see contact/types.hpp for the signs.)
//
// Time stepping (Stewart and Trinkle 1996; Anitescu and Potra 1997):
//   M (v+ - v) = dt (tau - h(q, v)) + J^T lambda        =>  v+ = v_free + M^-1 J^T lambda
//   c = J v+ = c_free + A lambda,  A = J M^-1 J^T (Delassus operator),  c_free = J v_free
// with lambda (3 per contact: normal, t1, t2) an impulse over the step. Each solver adds its
// own complementarity or convex model on (lambda, c).
//
// Calling sequence of the simulator, per step, after ContactWorkspace ws(model, max_contacts):
//   forward_kinematics(q), compute_joint_jacobians, crba + factorize_mass_matrix   (into data)
//   v_free = v + dt M^-1 (tau - h)
//   assemble(model, data, contacts, v_free, dt, ws)       J, A, c_free, per-contact parameters
//   status = solve(options, ws)                           ws.lambda, ws.dv = M^-1 J^T lambda
//   v+ = v_free + ws.dv
// Nothing here allocates once ws exists; more contacts than max_contacts give TooManyContacts.
#include <span>

#include "sinew/contact/types.hpp"
#include "sinew/model/data.hpp"

namespace sinew::contact {

enum class SolverType : std::uint8_t {
  Convex,   ///< regularised strictly convex soft contact, MuJoCo's formulation (the default)
  PGS,      ///< velocity-level LCP by projected Gauss-Seidel
  Lemke,    ///< velocity-level LCP (pyramidal cone) by Lemke's complementary pivoting
};
const char* solver_type_name(SolverType t);

struct SolverOptions {
  SolverType type = SolverType::Convex;
  ConeType cone = ConeType::Elliptic;
  int max_iterations = 100;
  double tolerance = 1e-10;
};

struct ContactWorkspace {
  ContactWorkspace(const Model& model, int max_contacts);
  int nv = 0, max_contacts = 0;
  int nc = 0;              ///< contacts of the current step
  double dt = 0.0;
  MatrixX J;               ///< 3 max_contacts x nv; the first 3 nc rows are used
  MatrixX MinvJt;          ///< nv x 3 max_contacts: M^-1 J^T
  MatrixX A;               ///< 3 max_contacts square: Delassus operator J M^-1 J^T
  VectorX c_free;          ///< J v_free
  VectorX lambda;          ///< solution impulses (3 nc used), warm start of the next step
  VectorX dv;              ///< nv: M^-1 J^T lambda
  std::vector<ContactPoint> contacts;  ///< copy of the step's contacts (capacity max_contacts)
  int iterations = 0;      ///< of the last solve
  double residual = 0.0;   ///< of the last solve, solver-specific measure
  // solver-private scratch space lives in the solvers' own structs, sized here too
};

/// Fills J, MinvJt, A and c_free for the contacts (data must hold the joint Jacobians at q and
/// the factor of M at q). Returns TooManyContacts (and leaves nc = 0) when they do not fit.
SolveStatus assemble(const Model& model, const Data& data, std::span<const ContactPoint> contacts,
                     ConstVectorRef v_free, double dt, ContactWorkspace& ws) noexcept;

/// Solves the assembled problem with the chosen solver; fills ws.lambda and ws.dv.
SolveStatus solve(const SolverOptions& options, ContactWorkspace& ws) noexcept;

}  // namespace sinew::contact
