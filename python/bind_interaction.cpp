// SPDX-License-Identifier: BSD-3-Clause
// sinew.control: interaction control of arms (task-space impedance in three forms, admittance,
// variable impedance, hand guiding), the matrix critical damping, and the contact-free ABA arm
// simulator to try them on. The C++ API is in include/sinew/control/.
#include "bindings.hpp"
#include "sinew/control/admittance.hpp"
#include "sinew/sim/arm_simulator.hpp"
#include "sinew/control/critical_damping.hpp"
#include "sinew/control/task_impedance.hpp"
#include "sinew/control/variable_impedance.hpp"
#include "sinew/error.hpp"

namespace sinew::python {

using namespace sinew::control;

void bind_interaction(py::module_& c) {
  py::class_<Impedance>(c, "Impedance", "task-space stiffness K and damping D ([linear; angular]); critical: D = 2 zeta sqrt(Md K)")
      .def(py::init([](const Vector6& K, std::optional<Vector6> D, bool critical, double zeta) {
             Impedance g;
             g.K = K;
             g.D = D ? *D : Vector6::Zero();
             g.critical = critical;
             g.zeta = zeta;
             return g;
           }),
           py::arg("K"), py::arg("D") = py::none(), py::arg("critical") = false, py::arg("zeta") = 1.0)
      .def_readwrite("K", &Impedance::K)
      .def_readwrite("D", &Impedance::D)
      .def_readwrite("critical", &Impedance::critical)
      .def_readwrite("zeta", &Impedance::zeta);

  py::class_<TaskReference>(c, "TaskReference", "pose, twist, acceleration (world axes) and feed-forward wrench")
      .def(py::init([](const SE3& pose, std::optional<Vector6> v, std::optional<Vector6> a, std::optional<Vector6> w) {
             TaskReference r;
             r.pose = pose;
             if (v) r.velocity = *v;
             if (a) r.acceleration = *a;
             if (w) r.wrench = *w;
             return r;
           }),
           py::arg("pose"), py::arg("velocity") = py::none(), py::arg("acceleration") = py::none(), py::arg("wrench") = py::none())
      .def_readwrite("pose", &TaskReference::pose)
      .def_readwrite("velocity", &TaskReference::velocity)
      .def_readwrite("acceleration", &TaskReference::acceleration)
      .def_readwrite("wrench", &TaskReference::wrench);

  using Form = TaskImpedanceController::Form;
  py::class_<TaskImpedanceController> tic(c, "TaskImpedanceController", "task-space impedance of one frame (task_impedance.hpp)");
  py::enum_<Form>(tic, "Form")
      .value("JACOBIAN_TRANSPOSE", Form::JacobianTranspose)
      .value("JACOBIAN_INVERSE", Form::JacobianInverse)
      .value("OPERATIONAL_SPACE", Form::OperationalSpace);
  tic.def(py::init([](const Model& m, const FrameArg& frame, Form form, const Impedance& g, double lambda) {
            return std::make_unique<TaskImpedanceController>(m, frame_index(m, frame), form, g, lambda);
          }),
          py::arg("model"), py::arg("frame"), py::arg("form"), py::arg("gains"), py::arg("damping") = 0.0, py::keep_alive<1, 2>())
      .def("tick", [](TaskImpedanceController& ctl, const Model& m, VecIn q, VecIn qd, const TaskReference& ref,
                      std::optional<Vector6> F_ext, std::optional<VectorX> tau0) {
        m.check_q(q.size());
        m.check_v(qd.size(), "qd");
        const VectorX t0 = tau0 ? *tau0 : VectorX::Zero(m.nv);
        m.check_v(t0.size(), "tau0");
        VectorX tau(m.nv);
        if (!ctl.tick(q, qd, ref, F_ext ? *F_ext : Vector6::Zero(), t0, tau))
          throw Error("task impedance: M or the task inertia is not positive definite here (give it damping)");
        return tau;
      }, py::arg("model"), py::arg("q"), py::arg("qd"), py::arg("reference"), py::arg("F_ext") = py::none(), py::arg("tau0") = py::none())
      .def("set_gains", [](TaskImpedanceController& ctl, const Impedance& g) {
        if (!ctl.set_gains(g)) throw ArgumentError("task impedance: gains must be finite and >= 0");
      }, py::arg("gains"))
      .def("set_desired_inertia", &TaskImpedanceController::set_desired_inertia, py::arg("Md"))
      .def("clear_desired_inertia", &TaskImpedanceController::clear_desired_inertia)
      .def("set_torque_limits", &TaskImpedanceController::set_torque_limits, py::arg("on"))
      .def("reset", &TaskImpedanceController::reset)
      .def_property_readonly("saturated", &TaskImpedanceController::saturated)
      .def_property_readonly("error", [](const TaskImpedanceController& ctl) { return Vector6(ctl.error()); })
      .def_property_readonly("damping", [](const TaskImpedanceController& ctl) { return Matrix6(ctl.damping()); })
      .def_property_readonly("task_inertia", [](const TaskImpedanceController& ctl) { return Matrix6(ctl.task_inertia()); })
      .def_property_readonly("pose", [](const TaskImpedanceController& ctl) { return ctl.pose(); });

  c.def("critical_damping", py::overload_cast<const MatrixX&, const MatrixX&, double>(&control::critical_damping),
        py::arg("M"), py::arg("K"), py::arg("zeta") = 1.0, "D giving every mode of M x'' + D x' + K x = 0 the damping ratio zeta");

  py::class_<AdmittanceParams>(c, "AdmittanceParams", "virtual mass M, damping D, stiffness K per axis")
      .def(py::init([](const Vector6& M, const Vector6& D, const Vector6& K) {
             AdmittanceParams p;
             p.M = M, p.D = D, p.K = K;
             return p;
           }),
           py::arg("M"), py::arg("D"), py::arg("K"))
      .def_readwrite("M", &AdmittanceParams::M)
      .def_readwrite("D", &AdmittanceParams::D)
      .def_readwrite("K", &AdmittanceParams::K)
      .def_readwrite("max_offset", &AdmittanceParams::max_offset);
  py::class_<Admittance>(c, "Admittance", "measured wrench -> virtual mass-damper-spring -> reference offset (admittance.hpp)")
      .def(py::init<const AdmittanceParams&, double>(), py::arg("params"), py::arg("Ts"))
      .def("tick", &Admittance::tick, py::arg("F_ext"))
      .def("reset", &Admittance::reset)
      .def("reference", &Admittance::reference, py::arg("nominal"))
      .def_property_readonly("saturated", &Admittance::saturated)
      .def_property_readonly("offset", [](const Admittance& a) { return Vector6(a.offset()); })
      .def_property_readonly("velocity", [](const Admittance& a) { return Vector6(a.velocity()); })
      .def_property_readonly("acceleration", [](const Admittance& a) { return Vector6(a.acceleration()); });

  py::enum_<TaskPhase>(c, "TaskPhase")
      .value("FREE_APPROACH", TaskPhase::FreeApproach)
      .value("NEAR_SURFACE", TaskPhase::NearSurface)
      .value("MAKING_CONTACT", TaskPhase::MakingContact)
      .value("STEADY_CONTACT", TaskPhase::SteadyContact)
      .value("LEAVING", TaskPhase::Leaving);
  py::class_<ImpedanceSchedule>(c, "ImpedanceSchedule", "gains per task phase with linear blends (variable_impedance.hpp)")
      .def(py::init<const std::array<Impedance, 5>&, double>(), py::arg("gains"), py::arg("blend_time"))
      .def_static("peg_in_hole", &ImpedanceSchedule::peg_in_hole, py::arg("blend_time") = 0.2)
      .def("set_phase", &ImpedanceSchedule::set_phase, py::arg("phase"))
      .def("tick", [](ImpedanceSchedule& s, double dt) { return s.tick(dt); }, py::arg("dt"))
      .def("reset", &ImpedanceSchedule::reset, py::arg("phase") = TaskPhase::FreeApproach)
      .def_property_readonly("phase", &ImpedanceSchedule::phase)
      .def_property_readonly("current", [](const ImpedanceSchedule& s) { return s.current(); })
      .def("gains", [](const ImpedanceSchedule& s, TaskPhase p) { return s.gains(p); }, py::arg("phase"));
  py::class_<PhaseDetector>(c, "PhaseDetector", "task phase from distance, force and speed")
      .def(py::init([](double near, double force, double speed, double time) {
             return PhaseDetector(PhaseDetectorParams{near, force, speed, time});
           }),
           py::arg("near_distance") = 0.02, py::arg("contact_force") = 2.0, py::arg("steady_speed") = 0.005,
           py::arg("steady_time") = 0.2)
      .def("tick", &PhaseDetector::tick, py::arg("distance"), py::arg("force"), py::arg("speed"), py::arg("dt"))
      .def("leave", &PhaseDetector::leave)
      .def("reset", &PhaseDetector::reset)
      .def_property_readonly("phase", &PhaseDetector::phase);
  py::class_<HandGuiding> hg(c, "HandGuiding", "hand-guiding state machine: push > 3 N frees the arm, < 1 N for 0.5 s holds it again");
  py::enum_<HandGuiding::State>(hg, "State")
      .value("HOLDING", HandGuiding::State::Holding)
      .value("GUIDING", HandGuiding::State::Guiding)
      .value("RETURNING", HandGuiding::State::Returning);
  hg.def(py::init([](double enter, double exit, double exit_time, double K, double K_rot, double D, double D_rot, double ramp) {
           return HandGuiding(HandGuidingParams{enter, exit, exit_time, K, K_rot, D, D_rot, ramp});
         }),
         py::arg("enter_force") = 3.0, py::arg("exit_force") = 1.0, py::arg("exit_time") = 0.5, py::arg("stiffness") = 800.0,
         py::arg("rot_stiffness") = 40.0, py::arg("damping") = 80.0, py::arg("rot_damping") = 4.0, py::arg("ramp_time") = 1.0)
      .def("tick", [](HandGuiding& h, double force, double dt) { return h.tick(force, dt); }, py::arg("force_norm"), py::arg("dt"))
      .def("reset", &HandGuiding::reset)
      .def_property_readonly("reanchor", &HandGuiding::reanchor)
      .def_property_readonly("state", &HandGuiding::state)
      .def_property_readonly("gains", [](const HandGuiding& h) { return h.gains(); });

  using sim::ArmSimulator;
  using Integrator = sim::Integrator;
  py::class_<ArmSimulator> sim(c, "ArmSimulator",
                               "contact-free simulation: ABA + semi-implicit Euler or RK4 (sinew/sim/arm_simulator.hpp)");
  py::enum_<Integrator>(sim, "Integrator")
      .value("SEMI_IMPLICIT_EULER", Integrator::Euler)
      .value("RK4", Integrator::RK4);
  sim.def(py::init<const Model&, double, Integrator>(), py::arg("model"), py::arg("dt"),
          py::arg("integrator") = Integrator::Euler, py::keep_alive<1, 2>())
      .def("reset", [](ArmSimulator& s, VecIn q, VecIn v) { s.reset(q, v); }, py::arg("q"), py::arg("v"))
      .def("set_external_wrench", [](ArmSimulator& s, const Model& m, const FrameArg& f, const Vector6& w) {
        s.set_external_wrench(frame_index(m, f), w);
      }, py::arg("model"), py::arg("frame"), py::arg("wrench"))
      .def("clear_external_wrench", &ArmSimulator::clear_external_wrench)
      .def("step", [](ArmSimulator& s, VecIn tau) {
        if (tau.size() != s.v().size()) throw ArgumentError("arm simulator: tau must have nv entries");
        if (!s.step(tau)) throw Error("arm simulator: the state is no longer finite");
      }, py::arg("tau"))
      .def_property_readonly("q", [](const ArmSimulator& s) { return VectorX(s.q()); })
      .def_property_readonly("v", [](const ArmSimulator& s) { return VectorX(s.v()); })
      .def_property_readonly("t", &ArmSimulator::t);
}

}  // namespace sinew::python
