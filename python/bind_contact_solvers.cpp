// SPDX-License-Identifier: BSD-3-Clause
// Python bindings of the contact solvers (sinew.contact): the softness mapping from physical
// units and MuJoCo's impedance and reference gains (contact/softness.hpp), Lemke's method on an
// LCP (contact/lcp.hpp), and the hard-contact LCP solvers (PGS, Lemke) on a Delassus problem
// given as numpy arrays (A, c_free and per-contact friction). The convex solver needs the
// model's M and J: use it through sinew.sim. Bad input raises ValueError.
#include "bindings.hpp"
#include "sinew/contact/lcp.hpp"
#include "sinew/contact/problem.hpp"
#include "sinew/contact/softness.hpp"
#include "sinew/error.hpp"
#include "sinew/model/builder.hpp"

namespace sinew::python {

namespace {
using namespace sinew::contact;

SolverType solver_from_name(const std::string& s) {
  for (const SolverType t : {SolverType::Convex, SolverType::PGS, SolverType::Lemke})
    if (s == solver_type_name(t)) return t;
  throw ArgumentError("unknown contact solver '" + s + "' (convex, pgs, lemke)");
}

// Impulses of the hard-contact LCP c = c_free + A lambda for nc contacts (rows normal, t1, t2).
py::dict solve_delassus(const MatrixX& A, VecIn c_free, VecIn mu, VecIn depth,
                        const std::string& solver, const SolverOptions& options, double dt) {
  const Eigen::Index nc = mu.size();
  if (A.rows() != 3 * nc || A.cols() != 3 * nc || c_free.size() != 3 * nc || depth.size() != nc)
    throw ArgumentError("solve_delassus: need A (3 nc x 3 nc), c_free (3 nc), mu (nc), depth (nc); got A " +
                        std::to_string(A.rows()) + "x" + std::to_string(A.cols()) + ", c_free " +
                        std::to_string(c_free.size()) + ", mu " + std::to_string(nc) + ", depth " +
                        std::to_string(depth.size()));
  SolverOptions o = options;
  o.type = solver_from_name(solver);
  if (o.type == SolverType::Convex) throw ArgumentError("solve_delassus: the convex solver needs M and J (use sinew.sim)");
  static const Model empty = ModelBuilder("delassus").build();  // nv = 0: no velocities to update
  static const Data empty_data(empty);
  SolverWorkspace ws(empty, static_cast<int>(nc));
  ws.nc = static_cast<int>(nc), ws.dt = dt;
  for (int k = 0; k < ws.nc; ++k) {
    ContactPoint& c = ws.contacts[static_cast<std::size_t>(k)];
    c.mu_static = c.mu_kinetic = mu[k];
    c.depth = depth[k];
  }
  ws.A.topLeftCorner(3 * nc, 3 * nc) = A;
  ws.delassus_ready = true;
  ws.c_free.head(3 * nc) = c_free;
  ws.c.head(3 * nc) = c_free;
  const SolveStatus st = solve(empty, empty_data, o, ws);
  py::dict d;
  d["status"] = std::string(to_string(st));
  d["lambda"] = VectorX(ws.lambda.head(3 * nc));
  d["velocity"] = VectorX(c_free + A * ws.lambda.head(3 * nc));
  d["iterations"] = ws.iterations;
  return d;
}
}  // namespace

void bind_contact_solvers(py::module_& m) {
  py::module_ c = py::hasattr(m, "contact") ? m.attr("contact").cast<py::module_>()
                                            : m.def_submodule("contact", "contact geometry and solvers");
  py::class_<Softness>(c, "Softness", "MuJoCo's solref (time_constant, damping_ratio) and solimp; negative solref "
                                      "means (-stiffness, -damping)")
      .def(py::init<>())
      .def_readwrite("time_constant", &Softness::time_constant)
      .def_readwrite("damping_ratio", &Softness::damping_ratio)
      .def_readwrite("imp_min", &Softness::imp_min)
      .def_readwrite("imp_max", &Softness::imp_max)
      .def_readwrite("width", &Softness::width)
      .def_readwrite("midpoint", &Softness::midpoint)
      .def_readwrite("power", &Softness::power)
      .def("__repr__", [](const Softness& s) {
        return "Softness(solref=(" + std::to_string(s.time_constant) + ", " + std::to_string(s.damping_ratio) +
               "), solimp=(" + std::to_string(s.imp_min) + ", " + std::to_string(s.imp_max) + ", " +
               std::to_string(s.width) + "))";
      });
  c.def("softness_from_spring", &softness_from_spring, py::arg("k"), py::arg("c"), py::arg("m"), py::arg("d") = 0.01,
        "softness of a contact acting as spring k (N/m) and damper c (N s/m) on the contact mass m (kg; a free body's mass)");
  c.def("softness_from_penetration", &softness_from_penetration, py::arg("load"), py::arg("penetration"),
        py::arg("damping_ratio"), py::arg("m"), py::arg("d") = 0.01,
        "softness that sinks `penetration` (m) under `load` (N), with the damping ratio, contact mass m (kg)");
  c.def("impedance", &impedance, py::arg("softness"), py::arg("r"), "MuJoCo's impedance d(|r|) of solimp");
  c.def("reference_gains", [](const Softness& s, double dt) {
    const ReferenceGains g = reference_gains(s, dt);
    return py::make_tuple(g.stiffness, g.damping);
  }, py::arg("softness"), py::arg("dt"), "(K, B) of a_ref = -B v - K d(r) r");
  py::class_<SolverOptions>(c, "SolverOptions", "contact solver settings (contact/problem.hpp)")
      .def(py::init<>())
      .def_property("solver", [](const SolverOptions& o) { return std::string(solver_type_name(o.type)); },
                    [](SolverOptions& o, const std::string& s) { o.type = solver_from_name(s); })
      .def_readwrite("max_iterations", &SolverOptions::max_iterations)
      .def_readwrite("tolerance", &SolverOptions::tolerance)
      .def_readwrite("impratio", &SolverOptions::impratio)
      .def_readwrite("rest_velocity", &SolverOptions::rest_velocity)
      .def_readwrite("rest_penetration", &SolverOptions::rest_penetration)
      .def_readwrite("rest_min_impedance", &SolverOptions::rest_min_impedance)
      .def_readwrite("exact_regularizer", &SolverOptions::exact_regularizer)
      .def_readwrite("joint_friction", &SolverOptions::joint_friction)
      .def_readwrite("erp", &SolverOptions::erp)
      .def_readwrite("slop", &SolverOptions::slop)
      .def_readwrite("max_correction_velocity", &SolverOptions::max_correction_velocity)
      .def_readwrite("restitution_threshold", &SolverOptions::restitution_threshold)
      .def_readwrite("sor", &SolverOptions::sor)
      .def_readwrite("max_sweeps", &SolverOptions::max_sweeps)
      .def_readwrite("pgs_tolerance", &SolverOptions::pgs_tolerance);
  c.def("lemke", [](const MatrixX& M, VecIn q) {
    if (M.rows() != q.size() || M.cols() != q.size())
      throw ArgumentError("lemke: M must be n x n with n = len(q) = " + std::to_string(q.size()));
    LemkeWorkspace ws(static_cast<int>(q.size()));
    VectorX z = VectorX::Zero(q.size());
    const SolveStatus st = lemke(M, q, z, ws, 50 * static_cast<int>(q.size()) + 10);
    return py::make_tuple(std::string(to_string(st)), z);
  }, py::arg("M"), py::arg("q"), "Lemke's method on LCP(M, q): (status, z) with w = M z + q >= 0, z >= 0, z.w = 0");
  c.def("solve_delassus", &solve_delassus, py::arg("A"), py::arg("c_free"), py::arg("mu"), py::arg("depth"),
        py::arg("solver") = "pgs", py::arg("options") = SolverOptions{}, py::arg("dt") = 1e-3,
        "hard-contact LCP on c = c_free + A lambda (3 rows per contact: normal, t1, t2): dict with status, "
        "lambda, velocity, iterations");
}

}  // namespace sinew::python
