// SPDX-License-Identifier: BSD-3-Clause
// Python bindings of the qp layer: Problem, Settings, Result, Solver (warm-starting workspace),
// solve_qp (one call), Hierarchy and nullspace_hierarchy. Arrays are numpy float64; sizes are
// checked (ValueError with the message of sinew::ArgumentError).
#include "bindings.hpp"
#include "sinew/error.hpp"
#include "sinew/qp/hierarchy.hpp"

namespace sinew::python {

namespace {
using qp::Matrix;
using qp::Vector;
using OptMatrix = std::optional<Matrix>;
using OptVector = std::optional<Vector>;

qp::Problem make_problem(const Matrix& H, const Vector& g, const OptMatrix& A, const OptVector& b, const OptMatrix& C,
                         const OptVector& l, const OptVector& u, const OptVector& x_min, const OptVector& x_max) {
  const int n = static_cast<int>(g.size());
  const int me = A ? static_cast<int>(A->rows()) : 0, mi = C ? static_cast<int>(C->rows()) : 0;
  qp::Problem p(n, me, mi);
  p.H = H, p.g = g;
  if (A) p.A = *A;
  if (b) p.b = *b;
  else if (A) throw ArgumentError("qp problem: A given without b");
  if (C) p.C = *C;
  if (l) p.l = *l;
  if (u) p.u = *u;
  if (!x_min && !x_max) p.x_min.resize(0), p.x_max.resize(0);
  if (x_min) p.x_min = *x_min;
  if (x_max) p.x_max = *x_max;
  p.check();
  return p;
}

void check_fits(const qp::Solver& s, const qp::Problem& p) {
  if (p.n() > s.max_n() || p.m_eq() > s.max_m_eq() || p.m_in() > s.max_m_in())
    throw ArgumentError("qp problem (n " + std::to_string(p.n()) + ", m_eq " + std::to_string(p.m_eq()) + ", m_in " +
                        std::to_string(p.m_in()) + ") does not fit this Solver (" + std::to_string(s.max_n()) + ", " +
                        std::to_string(s.max_m_eq()) + ", " + std::to_string(s.max_m_in()) + ")");
}
}  // namespace

void bind_qp(py::module_& m) {
  py::module_ q = m.def_submodule("qp", "dense QP (Goldfarb-Idnani dual active set) and hierarchical QP");
  py::enum_<qp::SolveStatus>(q, "SolveStatus")
      .value("SOLVED", qp::SolveStatus::Solved)
      .value("INFEASIBLE", qp::SolveStatus::Infeasible)
      .value("MAX_ITERATIONS", qp::SolveStatus::MaxIterations)
      .value("TIME_LIMIT", qp::SolveStatus::TimeLimit)
      .value("NOT_CONVEX", qp::SolveStatus::NotConvex)
      .value("INVALID_INPUT", qp::SolveStatus::InvalidInput)
      .value("UNBOUNDED", qp::SolveStatus::Unbounded);
  q.attr("Status") = q.attr("SolveStatus");  // alias

  py::class_<qp::Settings>(q, "Settings")
      .def(py::init<>())
      .def_readwrite("max_iterations", &qp::Settings::max_iterations)
      .def_readwrite("time_limit", &qp::Settings::time_limit, "seconds per solve")
      .def_readwrite("feasibility_tol", &qp::Settings::feasibility_tol)
      .def_readwrite("dependency_tol", &qp::Settings::dependency_tol)
      .def_readwrite("dual_tol", &qp::Settings::dual_tol)
      .def_readwrite("prox_rho", &qp::Settings::prox_rho)
      .def_readwrite("max_prox_iterations", &qp::Settings::max_prox_iterations)
      .def_readwrite("force_prox", &qp::Settings::force_prox)
      .def_readwrite("warm_start", &qp::Settings::warm_start)
      .def_readwrite("max_refinements", &qp::Settings::max_refinements)
      .def_readwrite("refine_tol", &qp::Settings::refine_tol)
      .def_readwrite("max_hot_changes", &qp::Settings::max_hot_changes);

  py::class_<qp::Problem>(q, "Problem", "minimise 1/2 x'Hx + g'x  s.t.  A x = b,  l <= C x <= u,  x_min <= x <= x_max")
      .def(py::init(&make_problem), py::arg("H"), py::arg("g"), py::arg("A") = py::none(), py::arg("b") = py::none(),
           py::arg("C") = py::none(), py::arg("l") = py::none(), py::arg("u") = py::none(),
           py::arg("x_min") = py::none(), py::arg("x_max") = py::none())
      .def_readwrite("H", &qp::Problem::H)
      .def_readwrite("g", &qp::Problem::g)
      .def_readwrite("A", &qp::Problem::A)
      .def_readwrite("b", &qp::Problem::b)
      .def_readwrite("C", &qp::Problem::C)
      .def_readwrite("l", &qp::Problem::l)
      .def_readwrite("u", &qp::Problem::u)
      .def_readwrite("x_min", &qp::Problem::x_min)
      .def_readwrite("x_max", &qp::Problem::x_max)
      .def_property_readonly("n", &qp::Problem::n)
      .def_property_readonly("m_eq", &qp::Problem::m_eq)
      .def_property_readonly("m_in", &qp::Problem::m_in);

  py::class_<qp::Result>(q, "Result", "multipliers: H x + g + A'y + C'z + w = 0 (z, w >= 0 on an upper side)")
      .def_readonly("x", &qp::Result::x)
      .def_readonly("y", &qp::Result::y)
      .def_readonly("z", &qp::Result::z)
      .def_readonly("w", &qp::Result::w)
      .def_readonly("active_in", &qp::Result::active_in)
      .def_readonly("active_bound", &qp::Result::active_bound)
      .def_readonly("iterations", &qp::Result::iterations)
      .def_readonly("prox_iterations", &qp::Result::prox_iterations)
      .def_readonly("refinements", &qp::Result::refinements, "hot start: steps with the previous factor; -1 if H was factored")
      .def_readonly("status", &qp::Result::status)
      .def_readonly("objective", &qp::Result::objective)
      .def_readonly("primal_residual", &qp::Result::primal_residual)
      .def_readonly("dual_residual", &qp::Result::dual_residual)
      .def_property_readonly(
          "input_error",
          [](const qp::Result& r) -> std::optional<std::string> {
            if (!r.input) return std::nullopt;
            return std::string(r.input.what) + (r.input.index >= 0 ? " (index " + std::to_string(r.input.index) + ")" : "");
          },
          "with INVALID_INPUT: what the solver refused; None otherwise");

  py::class_<qp::Solver>(q, "Solver", "workspace for problems up to (n, m_eq, m_in); warm-starts from the previous solve")
      .def(py::init<int, int, int>(), py::arg("n"), py::arg("m_eq") = 0, py::arg("m_in") = 0)
      .def_readwrite("settings", &qp::Solver::settings)
      .def("reset", &qp::Solver::reset)
      .def("solve", [](qp::Solver& s, const qp::Problem& p) {
        p.check();
        check_fits(s, p);
        qp::Result r(p.n(), p.m_eq(), p.m_in());
        s.solve(p, r);
        return r;
      });

  q.def(
      "solve_qp",
      [](const Matrix& H, const Vector& g, const OptMatrix& A, const OptVector& b, const OptMatrix& C, const OptVector& l,
         const OptVector& u, const OptVector& x_min, const OptVector& x_max) {
        const qp::Problem p = make_problem(H, g, A, b, C, l, u, x_min, x_max);
        qp::Solver s(p.n(), p.m_eq(), p.m_in());
        qp::Result r(p.n(), p.m_eq(), p.m_in());
        s.solve(p, r);
        return r;
      },
      py::arg("H"), py::arg("g"), py::arg("A") = py::none(), py::arg("b") = py::none(), py::arg("C") = py::none(),
      py::arg("l") = py::none(), py::arg("u") = py::none(), py::arg("x_min") = py::none(), py::arg("x_max") = py::none(),
      "one QP, cold; see Solver for warm starts");

  q.def(
      "nullspace_hierarchy",
      [](const std::vector<std::pair<Matrix, Vector>>& tasks) {
        if (tasks.empty()) throw ArgumentError("nullspace_hierarchy: no task");
        std::vector<qp::Level> levels;
        for (const auto& [A, b] : tasks) {
          if (A.rows() != b.size()) throw ArgumentError("nullspace_hierarchy: a task has A with " + std::to_string(A.rows()) + " rows and b with " + std::to_string(b.size()));
          levels.push_back({A, b, Matrix(0, A.cols()), Vector(0), Vector(0)});
        }
        return qp::nullspace_hierarchy(static_cast<int>(tasks[0].first.cols()), levels);
      },
      py::arg("tasks"), "equality tasks [(A, b), ...], highest priority first: the minimum-norm lexicographic x");

  q.def(
      "solve_hierarchy",
      [](const std::vector<std::tuple<Matrix, Vector, OptMatrix, OptVector, OptVector>>& tasks, const OptVector& x_min,
         const OptVector& x_max) {
        if (tasks.empty()) throw ArgumentError("solve_hierarchy: no task");
        const int n = static_cast<int>(std::get<0>(tasks[0]).cols());
        std::vector<qp::LevelSize> sizes;
        for (const auto& t : tasks) sizes.push_back({static_cast<int>(std::get<0>(t).rows()), std::get<2>(t) ? static_cast<int>(std::get<2>(t)->rows()) : 0});
        qp::Hierarchy h(n, 0, 0, sizes);
        for (std::size_t k = 0; k < tasks.size(); ++k) {
          const auto& [A, b, C, l, u] = tasks[k];
          qp::Level& L = h.levels[k];
          if (A.cols() != n || A.rows() != b.size() || (C && C->cols() != n))
            throw ArgumentError("solve_hierarchy: task " + std::to_string(k) + " has inconsistent sizes");
          L.A = A, L.b = b;
          if (C) L.C = *C;
          if (l) L.l = *l;
          if (u) L.u = *u;
          if (L.l.size() != L.C.rows() || L.u.size() != L.C.rows()) throw ArgumentError("solve_hierarchy: task " + std::to_string(k) + ": l and u need one entry per row of C");
        }
        if (x_min) h.hard.x_min = *x_min;
        if (x_max) h.hard.x_max = *x_max;
        if (h.hard.x_min.size() != n || h.hard.x_max.size() != n) throw ArgumentError("solve_hierarchy: x_min and x_max need n entries");
        const qp::SolveStatus s = h.solve();
        return py::make_tuple(h.x, s, h.level_objective);
      },
      py::arg("tasks"), py::arg("x_min") = py::none(), py::arg("x_max") = py::none(),
      "tasks [(A, b, C, l, u), ...] (C, l, u may be None), highest priority first; returns (x, status, level objectives)");
}

}  // namespace sinew::python
