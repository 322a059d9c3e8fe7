// SPDX-License-Identifier: BSD-3-Clause
// sinew.locomotion, its convex MPC (include/sinew/locomotion/convex_mpc.hpp; Di Carlo et al., IROS
// 2018): ConvexMpc, ConvexMpcOptions, SrbState, MpcFormulation, MpcStatus. The setters raise
// ArgumentError (ValueError) for an index out of range where the C++ ones return false.
#include <string>

#include "bindings.hpp"
#include "sinew/error.hpp"
#include "sinew/locomotion/convex_mpc.hpp"

namespace sinew::python {

namespace {
void check_step(const locomotion::ConvexMpc& m, int k, int foot) {
  if (k < 0 || k >= m.options().horizon)
    throw ArgumentError("k must be in [0, " + std::to_string(m.options().horizon) + "), not " + std::to_string(k));
  if (foot < 0 || foot >= m.feet()) throw ArgumentError("foot must be in [0, " + std::to_string(m.feet()) + "), not " + std::to_string(foot));
}
}  // namespace

void bind_mpc(py::module_& l) {
  using namespace locomotion;
  py::enum_<MpcFormulation>(l, "MpcFormulation", "The convex MPC's QP: states eliminated (Condensed) or kept with the dynamics as equalities (Sparse).")
      .value("Condensed", MpcFormulation::Condensed)
      .value("Sparse", MpcFormulation::Sparse);
  py::enum_<MpcStatus>(l, "MpcStatus", "Optimal: the QP solved; Fallback: it failed, the fallback forces; InvalidInput: non-finite input, zero forces.")
      .value("Optimal", MpcStatus::Optimal)
      .value("Fallback", MpcStatus::Fallback)
      .value("InvalidInput", MpcStatus::InvalidInput);
  py::class_<ConvexMpcOptions>(l, "ConvexMpcOptions", "Options of ConvexMpc (horizon N x dt, friction, force bounds, weights, deadline).")
      .def(py::init<>())
      .def_readwrite("horizon", &ConvexMpcOptions::horizon, "N steps (1..64)")
      .def_readwrite("dt", &ConvexMpcOptions::dt, "step of the horizon (s)")
      .def_readwrite("mu", &ConvexMpcOptions::mu, "friction pyramid |fx|, |fy| <= mu fz")
      .def_readwrite("f_min", &ConvexMpcOptions::f_min, "lower bound of fz per foot in contact (N)")
      .def_readwrite("f_max", &ConvexMpcOptions::f_max, "upper bound of fz per foot in contact (N)")
      .def_readwrite("weights", &ConvexMpcOptions::weights, "Q diagonal (12): roll, pitch, yaw, x, y, z, omega (3), v (3)")
      .def_readwrite("alpha", &ConvexMpcOptions::alpha, "force regularisation R = alpha I")
      .def_readwrite("gravity", &ConvexMpcOptions::gravity, "m/s^2 along -z")
      .def_readwrite("formulation", &ConvexMpcOptions::formulation)
      .def_readwrite("budget_us", &ConvexMpcOptions::budget_us, "a solve slower than this shortens the next horizon (inf: none)")
      .def_readwrite("min_horizon", &ConvexMpcOptions::min_horizon, "the deadline monitor never goes below")
      .def_readwrite("qp", &ConvexMpcOptions::qp, "sinew.qp.Settings of the QP (warm_start on by default)");
  py::class_<SrbState>(l, "SrbState", "The single rigid body's state: Z-Y-X Euler angles rpy, CoM position, angular and linear velocity (world).")
      .def(py::init([](const Vector3& rpy, const Vector3& p, const Vector3& w, const Vector3& v) { return SrbState{rpy, p, w, v}; }),
           py::arg("rpy") = Vector3::Zero(), py::arg("position") = Vector3::Zero(), py::arg("angular_velocity") = Vector3::Zero(),
           py::arg("linear_velocity") = Vector3::Zero())
      .def_readwrite("rpy", &SrbState::rpy)
      .def_readwrite("position", &SrbState::position)
      .def_readwrite("angular_velocity", &SrbState::angular_velocity)
      .def_readwrite("linear_velocity", &SrbState::linear_velocity)
      .def("vector", &SrbState::vector, "[rpy, position, angular_velocity, linear_velocity] (12)")
      .def_static("from_vector", &SrbState::from_vector, py::arg("x"), "The state of a 12-vector [rpy, p, omega, v].");
  py::class_<ConvexMpc>(l, "ConvexMpc",
                        "Convex MPC of the ground reaction forces on the single-rigid-body model (Di Carlo et al. 2018): set the "
                        "references, contacts and feet of every step, then solve(x0); force(foot) is the force on the robot at step 0.")
      .def(py::init<double, const Matrix3&, int, ConvexMpcOptions>(), py::arg("mass"), py::arg("inertia"), py::arg("nfeet"),
           py::arg("options") = ConvexMpcOptions{}, "mass (kg), inertia about the CoM in the base frame (3x3), number of feet")
      .def(
          "set_reference",
          [](ConvexMpc& m, int k, const Vector12& x) {
            check_step(m, k, 0);
            m.set_reference(k, x);
          },
          py::arg("k"), py::arg("x_ref"), "The desired state (12: rpy, p, omega, v) at step k+1.")
      .def(
          "set_contact",
          [](ConvexMpc& m, int k, int foot, bool c) {
            check_step(m, k, foot);
            m.set_contact(k, foot, c);
          },
          py::arg("k"), py::arg("foot"), py::arg("in_contact"), "Whether the foot is on the ground during step k.")
      .def(
          "set_foot",
          [](ConvexMpc& m, int k, int foot, const Vector3& r) {
            check_step(m, k, foot);
            m.set_foot(k, foot, r);
          },
          py::arg("k"), py::arg("foot"), py::arg("r"), "The foot's world position minus the CoM during step k.")
      .def("solve", &ConvexMpc::solve, py::arg("x0"), "Solves from the state x0; returns the MpcStatus.")
      .def("force", py::overload_cast<int, int>(&ConvexMpc::force, py::const_), py::arg("k"), py::arg("foot"),
           "The force on the robot (world) of the foot during step k (zero beyond the horizon used).")
      .def("predicted", &ConvexMpc::predicted, py::arg("k"), "The predicted state at step k+1 (12).")
      .def("set_budget_us", &ConvexMpc::set_budget_us, py::arg("budget_us"), "The deadline monitor's budget from the next solve on.")
      .def("reset", &ConvexMpc::reset, "Forget the warm start and the previous plan.")
      .def_property_readonly("horizon", &ConvexMpc::horizon, "The horizon the next solve uses.")
      .def_property_readonly("feet", &ConvexMpc::feet)
      .def_property_readonly("options", &ConvexMpc::options)
      .def_property_readonly(
          "diagnostics",
          [](const ConvexMpc& m) {
            const ConvexMpc::Diagnostics& d = m.diagnostics();
            py::dict r;
            r["status"] = d.status, r["qp_status"] = std::string(qp::to_string(d.qp_status));
            r["solve_us"] = d.solve_us, r["build_us"] = d.build_us, r["qp_us"] = d.qp_us, r["iterations"] = d.iterations;
            r["horizon"] = d.horizon, r["variables"] = d.variables, r["equalities"] = d.equalities, r["rows"] = d.rows;
            r["horizon_shortened"] = d.horizon_shortened, r["overruns"] = d.overruns, r["fallbacks"] = d.fallbacks;
            r["invalid_inputs"] = d.invalid_inputs;
            return r;
          },
          "status, QP status, times (us), QP size, the horizon used, counters of shortenings, overruns, fallbacks, invalid inputs");
}

}  // namespace sinew::python
