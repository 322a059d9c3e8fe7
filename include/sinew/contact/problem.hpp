// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The velocity-level contact problem of one time step, and the solvers' common entry point.
// (Contract between the solvers and the simulator; see contact/types.hpp for the signs.)
//
// Time stepping (Stewart and Trinkle 1996; Anitescu and Potra 1997):
//   M (v+ - v) = dt (tau - h(q, v)) + J^T lambda        =>  v+ = v_free + M^-1 J^T lambda
//   c = J v+ = c_free + A lambda,  A = J M^-1 J^T (Delassus operator),  c_free = J v_free
// with lambda (3 per contact: normal, t1, t2) an impulse over the step. Each solver adds its
// own complementarity or convex model on (lambda, c):
//   Convex  (contact/solver_convex.cpp)  MuJoCo's soft contact (Todorov 2014), primal Newton
//   PGS     (contact/solver_pgs.cpp)     LCP by projected Gauss-Seidel on 3x3 contact blocks
//   Lemke   (contact/solver_lemke.cpp)   Stewart-Trinkle pyramidal LCP by Lemke's method
//
// Calling sequence of the simulator, per step, after SolverWorkspace ws(model, max_contacts):
//   forward_kinematics(q), compute_joint_jacobians, crba + factorize_mass_matrix   (into data)
//   v_free = v + dt M^-1 (tau - h)
//   assemble(model, data, contacts, v, v_free, dt, ws)    J, c, c_free, warm start
//   status = solve(model, data, options, ws)              ws.lambda, ws.dv = M^-1 J^T lambda
// The Delassus operator A (and M^-1 J^T) is formed only by the solvers that need it, PGS and
// Lemke (compute_delassus); the convex solver works on M and J alone, as MuJoCo's Newton does.
//   v+ = v_free + ws.dv
// The pre-step velocity v is needed by the convex solver: its reference acceleration
// a_ref = -b c - k r damps the contact velocity c = J v at the start of the step (as MuJoCo).
// The overload without v takes v = v_free; that is exact for the LCP solvers (they only use v
// for the approach speed of restitution, one step of gravity off) but not for Convex.
// Nothing here allocates once ws exists; more contacts than max_contacts give TooManyContacts.
#include <memory>
#include <span>
#include <vector>

#include "sinew/contact/lcp.hpp"
#include "sinew/contact/types.hpp"
#include "sinew/detail/deep_copy_ptr.hpp"
#include "sinew/model/configuration.hpp"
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
  ConeType cone = ConeType::Elliptic;  ///< Lemke always uses a pyramid (Pyramid4 if Elliptic);
                                       ///< Convex: elliptic (default) or soft pyramid edges (use
                                       ///< Pyramid4, MuJoCo's; solver_convex.cpp); PGS: elliptic
  int max_iterations = 100;            ///< Newton iterations (Convex); Lemke: 10 n pivots at most
  double tolerance = 1e-10;            ///< Convex: Newton's scaled gradient; Lemke: the check (PGS: pgs_tolerance)
  // ---- Convex ----
  /// Ratio of the normal to the friction regulariser, R_t = R_n / impratio (MuJoCo's impratio,
  /// default 1 there). Soft friction creeps at v = R_t f_t / b when it should stick (scenario 2
  /// of docs/testing.md); here the rest stabilisation below removes the creep of a resting contact at any
  /// impratio (25 degrees: drift 1.6e-8 m in 5 s). 10 keeps a sliding box's deceleration at
  /// MuJoCo elliptic's (4.883 against mu g = 4.905; 4.836 at 1). Larger values make friction
  /// harder in transients but thin the scaled cone (mu~ = mu / sqrt(impratio)), and Newton then
  /// needs more iterations in impacts (docs/contact.md, "Solver settings").
  double impratio = 10.0;
  /// Scale w of the regulariser R_n = (1 - d) / d * w. false (default, MuJoCo's choice): w is
  /// the sum of the two bodies' translational inverse weights at the reference configuration
  /// (MuJoCo's body_invweight0, SolverWorkspace::body_weight), a constant per body pair: the
  /// softness of a contact does not change with the configuration, and no Delassus operator
  /// is formed. true: w = A_nn, the exact normal inverse inertia at the contact this step.
  bool exact_regularizer = false;
  /// Joint dry friction (Model::friction, MJCF frictionloss) as MuJoCo's friction-loss
  /// constraints in the same convex problem: a row v_d per such dof with |impulse| <= f dt,
  /// R = (1 - d) / d (M^-1)_dd at the reference configuration (MuJoCo's dof_invweight0), MuJoCo's
  /// default softness, and the rest stabilisation of the contacts. A joint loaded below its
  /// friction then holds still, where a smooth tanh(v / v_s) law creeps at v_s atanh(tau / f).
  /// The simulator leaves Model::friction to the solver when this is set and the solver is
  /// Convex (the LCP solvers keep the simulator's smoothed law).
  bool joint_friction = true;
  /// Rest stabilisation. MuJoCo's soft contact leaks a fraction (1 - d) of the unconstrained
  /// acceleration, so a resting body sinks until the reference spring carries the leak, and the
  /// loads of a stack add up (MuJoCo elliptic: 3.7 mm at the top of five boxes, scenario 4 of docs/testing.md).
  /// While a contact's velocity |c| at the start of the step is below rest_velocity, its
  /// regulariser is centred on the last step's impulse, R (lambda - lambda_prev) (a proximal
  /// point step), for the normal row only with a time-constant softness (solref > 0).
  /// Transients (impacts, the bounce table) stay MuJoCo's; the equilibrium is that of the hard
  /// constraint a = a_ref: no sinking, no creep. Stiffness / damping softness (solref < 0, e.g.
  /// from physical units, softness.hpp) keeps its static deflection. 0 turns it off (MuJoCo's
  /// model exactly).
  double rest_velocity = 1e-2;  ///< m/s
  /// Rest stabilisation acts only on contacts whose impedance d is at least this (MuJoCo's
  /// default solimp 0.9 0.95 always is). It moves a resting contact's equilibrium from the soft
  /// model's sink to the hard contact's; on a soft contact the two are far apart (the menagerie
  /// Go2's feet, solimp 0.015 1 0.031, d ~ 0.6 at rest: a 17 mm sink), and a contact whose speed
  /// crosses rest_velocity switches between them: the Go2 then limit-cycles at 5 Hz (|v| 0.1-0.5
  /// m/s; MuJoCo 2e-3). Such a contact sinks because its model asks for it: it keeps MuJoCo's
  /// formulation.
  double rest_min_impedance = 0.9;
  /// The penetration a rest-stabilised contact settles at (its spring acts on depth minus
  /// this): kept above zero so that a resting contact does not flicker out of detection.
  double rest_penetration = 1e-5;  ///< m
  // ---- PGS and Lemke (hard contact) ----
  /// Penetration correction (Baumgarte on velocity): the normal velocity target is
  /// c_n >= min(erp * (depth - slop) / dt, max_correction_velocity), so a fraction erp of the
  /// penetration beyond `slop` is removed per step, at a speed that cannot launch a body (an
  /// impact at 4.4 m/s penetrates 4.4 mm in one step: uncapped, e = 0 would rebound 38 mm; capped
  /// at 0.05 m/s, 0.13 mm); restitution target c_n >= -e c_n^- when the approach speed exceeds
  /// restitution_threshold.
  double erp = 0.2, slop = 1e-5;
  double max_correction_velocity = 0.05;  ///< m/s
  double restitution_threshold = 0.05;  ///< m/s
  double sor = 1.0;                     ///< PGS over-relaxation factor in (0, 2)
  int max_sweeps = 2000;                ///< PGS: Gauss-Seidel sweeps at most
  /// PGS stops when a sweep changes no contact velocity by more than this (m/s). Gauss-Seidel
  /// converges linearly, so a tighter tolerance costs many sweeps in an impact into a pile;
  /// 1e-8 m/s leaves the sliding and incline scenarios exact to the time discretisation
  /// (sweep counts in docs/contact.md, "Solver settings").
  double pgs_tolerance = 1e-8;
};

namespace detail {
struct SolverScratch;  // each solver's scratch, private to the contact layer (src/contact/scratch.hpp)
}  // namespace detail

/// The assembled contact problem of one step, its solution, and the solvers' scratch. Sized for
/// a Model and a maximum number of contacts; the Model and Data it was assembled with are passed
/// again to every call that needs them (it keeps no pointer to either).
struct SolverWorkspace {
  SolverWorkspace(const Model& model, int max_contacts);
  ~SolverWorkspace();
  SolverWorkspace(const SolverWorkspace& other);
  SolverWorkspace& operator=(const SolverWorkspace& other);
  SolverWorkspace(SolverWorkspace&&) noexcept;
  SolverWorkspace& operator=(SolverWorkspace&&) noexcept;
  int nv = 0, max_contacts = 0;
  int nc = 0;              ///< contacts of the current step
  double dt = 0.0;
  MatrixX J;               ///< 3 max_contacts x nv; the first 3 nc rows are used
  MatrixX A;               ///< 3 max_contacts square: Delassus operator J M^-1 J^T
  VectorX c;               ///< J v, the contact velocity at the start of the step
  VectorX c_free;          ///< J v_free
  VectorX lambda;          ///< solution impulses (3 nc used), warm start of the next step
  VectorX dv;              ///< nv: M^-1 J^T lambda
  std::vector<ContactPoint> contacts;  ///< copy of the step's contacts (capacity max_contacts)
  int iterations = 0;      ///< of the last solve
  double residual = 0.0;   ///< of the last solve, solver-specific measure
  /// Per sinew joint (body): MuJoCo's body_invweight0[translation], the mean of the diagonal of
  /// J_c M^-1 J_c^T for the body's centre of mass at the reference configuration (0 for the
  /// world). Computed at the neutral configuration by the constructor;
  /// set_reference_configuration changes it (the simulator uses the scene's q_ref).
  std::vector<double> body_weight;
  /// Joint friction rows (SolverOptions::joint_friction): the dofs with Model::friction > 0,
  /// their friction torque, inverse weight (M^-1)_dd at the reference configuration, and last
  /// step's impulse (warm start and rest stabilisation).
  std::vector<int> friction_dofs;
  VectorX friction_torque, friction_weight, friction_lambda;
  VectorX friction_v;  ///< the friction dofs' velocity at the start of the step (assemble)
  // ---- filled by assemble ----
  /// The contact rows' structure below (dofs, Jc, trees) comes from assemble; false when the
  /// caller filled A and c_free itself (then every pair of contacts may couple, and dv stays 0).
  bool assembled = false;
  bool delassus_ready = false;  ///< A holds this step's J M^-1 J^T (compute_delassus)
  std::vector<int> dofs;   ///< per contact k: its supporting dofs (of both bodies) at [2 nv k, ...)
  std::vector<int> ndofs;  ///< per contact: how many
  std::vector<double> Jc;  ///< per contact k: J_k on those dofs, 3 x ndofs column-major at [6 nv k, ...)
  std::vector<double> Y;   ///< per contact k: U^-T J_k^T (compute_delassus), 3 x nv column-major at [3 nv k, ...)
  std::vector<int> order;  ///< 2 nv: scratch
  std::vector<int> tree_a, tree_b;        ///< root joint of each body's tree (0: the world)
  std::vector<int> block_a, block_b;      ///< index of that tree among the model's trees (-1: world)
  VectorX v_free;                         ///< nv
  // ---- warm start: last step's contacts by geom pair ----
  int nc_prev = 0;
  std::vector<ContactPoint> contacts_prev;
  VectorX lambda_prev;
  sinew::detail::DeepCopyPtr<detail::SolverScratch> scratch;  ///< the solvers' own (private); a copy gets its own
};

/// Fills J, c and c_free for the contacts (data must hold the joint Jacobians at q, data.M
/// and its factor at q, unchanged until the solve) and the warm start lambda (the last step's impulse of the
/// nearest contact of the same geom pair, zero for new contacts). Returns TooManyContacts (and
/// leaves nc = 0) when they do not fit.
SolveStatus assemble(const Model& model, const Data& data, std::span<const ContactPoint> contacts,
                     ConstVectorRef v, ConstVectorRef v_free, double dt, SolverWorkspace& ws) noexcept;
/// Same with v = v_free (see the top of this file: not for the convex solver).
SolveStatus assemble(const Model& model, const Data& data, std::span<const ContactPoint> contacts,
                     ConstVectorRef v_free, double dt, SolverWorkspace& ws) noexcept;

/// Forms A = J M^-1 J^T of the assembled contacts (block sparse: A_kl is
/// zero unless contacts k and l touch the same tree) and sets delassus_ready. The LCP solvers
/// call it when delassus_ready is false; a caller that fills A itself sets delassus_ready.
void compute_delassus(const Model& model, const Data& data, SolverWorkspace& ws) noexcept;

/// Recomputes ws.body_weight at the configuration q (MuJoCo computes it at qpos0).
void set_reference_configuration(const Model& model, ConstVectorRef q, SolverWorkspace& ws);

/// Solves the problem assembled with (model, data) by the chosen solver; fills ws.lambda and ws.dv.
SolveStatus solve(const Model& model, const Data& data, const SolverOptions& options, SolverWorkspace& ws) noexcept;

/// The solvers one by one (what solve() dispatches to).
SolveStatus solve_convex(const Model& model, const Data& data, const SolverOptions& options, SolverWorkspace& ws) noexcept;
SolveStatus solve_pgs(const Model& model, const Data& data, const SolverOptions& options, SolverWorkspace& ws) noexcept;
SolveStatus solve_lemke(const Model& model, const Data& data, const SolverOptions& options, SolverWorkspace& ws) noexcept;

/// What the convex solver's last solve used, per row (3 nc: normal, t1, t2) or per contact (nc):
/// the regulariser R (MuJoCo's efc_R), the reference velocity, and the friction coefficient.
const VectorX& convex_regularizer(const SolverWorkspace& ws) noexcept;
const VectorX& convex_reference_velocity(const SolverWorkspace& ws) noexcept;
const VectorX& convex_friction(const SolverWorkspace& ws) noexcept;

}  // namespace sinew::contact
