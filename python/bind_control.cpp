// SPDX-License-Identifier: BSD-3-Clause
// Python bindings of the control layer (sinew.control): PID, tuning, the geared joint, FOC and
// the PMSM, the drive cascade, trajectories, and the worked single-joint example. Bad parameters
// raise ValueError (sinew::ArgumentError); time series come back as numpy arrays.
#include "bindings.hpp"
#include "sinew/error.hpp"
#include "tools/cascade_run.hpp"
#include "tools/joint_example.hpp"
#include "sinew/control/joint_space.hpp"
#include "sinew/control/operational_space.hpp"
#include "sinew/control/tuning.hpp"

namespace sinew::python {

void bind_interaction(pybind11::module_& c);  // python/bind_interaction.cpp: task-space impedance, admittance, ...

namespace {
using namespace sinew::control;
py::array_t<double> array(const std::vector<double>& v) { return py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data()); }
}  // namespace

void bind_control(py::module_& m) {
  py::module_ c = m.def_submodule("control", "joint control: PID, tuning, joint and motor models, FOC, cascade, trajectories");
  py::enum_<AntiWindup>(c, "AntiWindup")
      .value("NONE", AntiWindup::None)
      .value("CONDITIONAL", AntiWindup::Conditional)
      .value("BACK_CALCULATION", AntiWindup::BackCalc)
      .value("CLAMPING", AntiWindup::Clamping);
  py::enum_<Saturation>(c, "Saturation")
      .value("NONE", Saturation::None)
      .value("UPPER", Saturation::Upper)
      .value("LOWER", Saturation::Lower)
      .value("RATE", Saturation::Rate);
  py::enum_<PidForm>(c, "PidForm").value("POSITIONAL", PidForm::Positional).value("INCREMENTAL", PidForm::Incremental);
  py::class_<PidGains>(c, "PidGains")
      .def(py::init<>())
      .def_readwrite("Kp", &PidGains::Kp)
      .def_readwrite("Ki", &PidGains::Ki)
      .def_readwrite("Kd", &PidGains::Kd)
      .def_readwrite("Tf", &PidGains::Tf, "derivative filter time constant [s]")
      .def_readwrite("b", &PidGains::b)
      .def_readwrite("c", &PidGains::c)
      .def_readwrite("u_min", &PidGains::u_min)
      .def_readwrite("u_max", &PidGains::u_max)
      .def_readwrite("rate_max", &PidGains::rate_max)
      .def_readwrite("anti_windup", &PidGains::anti_windup)
      .def_readwrite("Tt", &PidGains::Tt, "back-calculation tracking time [s] (0: default)");
  py::class_<Pid>(c, "Pid")
      .def(py::init<const PidGains&, double, PidForm>(), py::arg("gains"), py::arg("Ts"), py::arg("form") = PidForm::Positional)
      .def("tick", py::overload_cast<double, double, double>(&Pid::tick), py::arg("r"), py::arg("y"), py::arg("u_ff") = 0.0)
      .def("tick", py::overload_cast<double, double, double, double, double>(&Pid::tick), py::arg("r"), py::arg("y"),
           py::arg("rd"), py::arg("yd"), py::arg("u_ff") = 0.0)
      .def("reset", &Pid::reset, py::arg("u0") = 0.0)
      .def_property_readonly("output", &Pid::output)
      .def_property_readonly("unsaturated", &Pid::unsaturated)
      .def_property_readonly("integral", &Pid::integral)
      .def_property_readonly("saturation", &Pid::saturation)
      .def_property_readonly("saturated", &Pid::saturated);

  py::enum_<ZnRule>(c, "ZnRule").value("P", ZnRule::P).value("PI", ZnRule::PI).value("PID", ZnRule::PID);
  c.def("ziegler_nichols", &ziegler_nichols, py::arg("Ku"), py::arg("Tu"), py::arg("rule"));
  c.def("relay_ultimate_gain", &relay_ultimate_gain, py::arg("d"), py::arg("a"), "K_u = 4 d / (pi a)");
  c.def("pd_pole_placement", [](double J, double b, double wn, double zeta) {
        const PdGains g = pd_pole_placement(J, b, wn, zeta);
        return py::make_tuple(g.Kp, g.Kd);
      }, py::arg("J"), py::arg("b"), py::arg("wn"), py::arg("zeta"), "(Kp, Kd) = (J wn^2, 2 zeta wn J - b)");
  py::class_<RelayTuner> relay(c, "RelayTuner");
  py::enum_<RelayTuner::Status>(relay, "Status")
      .value("RUNNING", RelayTuner::Status::Running)
      .value("DONE", RelayTuner::Status::Done)
      .value("FAILED", RelayTuner::Status::Failed);
  relay.def(py::init<double, double, double, int, int>(), py::arg("d"), py::arg("eps"), py::arg("Ts"), py::arg("periods") = 4,
            py::arg("skip") = 2)
      .def("tick", &RelayTuner::tick, py::arg("r"), py::arg("y"))
      .def("reset", &RelayTuner::reset)
      .def_property_readonly("status", &RelayTuner::status)
      .def_property_readonly("amplitude", &RelayTuner::amplitude)
      .def_property_readonly("Tu", &RelayTuner::Tu)
      .def_property_readonly("Ku", &RelayTuner::Ku);

  py::class_<JointParams>(c, "JointParams")
      .def(py::init<>())
      .def_readwrite("J_L", &JointParams::J_L)
      .def_readwrite("J_m", &JointParams::J_m)
      .def_readwrite("N", &JointParams::N)
      .def_readwrite("b", &JointParams::b)
      .def_readwrite("tau_c", &JointParams::tau_c)
      .def_readwrite("K_t", &JointParams::K_t)
      .def_readwrite("I_max", &JointParams::I_max)
      .def_property_readonly("J_total", &JointParams::J_total)
      .def("current_for", &JointParams::current_for, py::arg("tau"))
      .def("torque_for", &JointParams::torque_for, py::arg("i"));
  py::class_<JointPlant>(c, "JointPlant")
      .def(py::init<const JointParams&>(), py::arg("params"))
      .def("step", &JointPlant::step, py::arg("tau"), py::arg("dt"))
      .def("step_current", &JointPlant::step_current, py::arg("i"), py::arg("dt"))
      .def("reset", &JointPlant::reset, py::arg("q") = 0.0, py::arg("v") = 0.0)
      .def_property_readonly("q", &JointPlant::q)
      .def_property_readonly("v", &JointPlant::v)
      .def_property_readonly("a", &JointPlant::a);

  py::class_<TrajectoryPoint>(c, "TrajectoryPoint")
      .def_readonly("q", &TrajectoryPoint::q)
      .def_readonly("v", &TrajectoryPoint::v)
      .def_readonly("a", &TrajectoryPoint::a)
      .def_readonly("j", &TrajectoryPoint::j);
  py::class_<Profile>(c, "Profile")
      .def_static("trapezoid", &Profile::trapezoid, py::arg("q0"), py::arg("q1"), py::arg("v_max"), py::arg("a_max"))
      .def_static("scurve", &Profile::scurve, py::arg("q0"), py::arg("q1"), py::arg("v_max"), py::arg("a_max"), py::arg("j_max"))
      .def("stretched", &Profile::stretched, py::arg("duration"))
      .def("sample", &Profile::sample, py::arg("t"))
      .def_property_readonly("duration", &Profile::duration)
      .def_property_readonly("peak_velocity", &Profile::peak_velocity)
      .def_property_readonly("peak_acceleration", &Profile::peak_acceleration);
  py::class_<Polynomial>(c, "Polynomial")
      .def_static("cubic", &Polynomial::cubic, py::arg("q0"), py::arg("v0"), py::arg("q1"), py::arg("v1"), py::arg("T"))
      .def_static("quintic", &Polynomial::quintic, py::arg("q0"), py::arg("v0"), py::arg("a0"), py::arg("q1"), py::arg("v1"),
                  py::arg("a1"), py::arg("T"))
      .def("sample", &Polynomial::sample, py::arg("t"))
      .def_property_readonly("duration", &Polynomial::duration);
  c.def("min_duration_cubic", &min_duration_cubic, py::arg("d"), py::arg("v_max"), py::arg("a_max"));
  c.def("min_duration_quintic", &min_duration_quintic, py::arg("d"), py::arg("v_max"), py::arg("a_max"), py::arg("j_max"));
  c.def("synchronize", &synchronize, py::arg("q0"), py::arg("q1"), py::arg("v_max"), py::arg("a_max"),
        py::arg("j_max") = std::vector<double>{});

  c.def("clarke", [](double a, double b, double cc) { const AlphaBeta x = clarke({a, b, cc}); return py::make_tuple(x.alpha, x.beta); },
        py::arg("a"), py::arg("b"), py::arg("c"), "(alpha, beta), amplitude invariant");
  c.def("inverse_clarke", [](double al, double be) { const Abc x = inverse_clarke({al, be}); return py::make_tuple(x.a, x.b, x.c); },
        py::arg("alpha"), py::arg("beta"));
  c.def("park", [](double al, double be, double th) { const Dq x = park({al, be}, th); return py::make_tuple(x.d, x.q); },
        py::arg("alpha"), py::arg("beta"), py::arg("theta"));
  c.def("inverse_park", [](double d, double q, double th) { const AlphaBeta x = inverse_park({d, q}, th); return py::make_tuple(x.alpha, x.beta); },
        py::arg("d"), py::arg("q"), py::arg("theta"));
  c.def("svpwm", [](double al, double be, double v_dc) {
        const Svpwm s = svpwm({al, be}, v_dc);
        return py::make_tuple(py::make_tuple(s.duty.a, s.duty.b, s.duty.c), s.limited);
      }, py::arg("alpha"), py::arg("beta"), py::arg("v_dc"), "((duty_a, duty_b, duty_c), limited)");
  py::class_<PmsmParams>(c, "PmsmParams")
      .def(py::init<>())
      .def_readwrite("R", &PmsmParams::R)
      .def_readwrite("Ld", &PmsmParams::Ld)
      .def_readwrite("Lq", &PmsmParams::Lq)
      .def_readwrite("lambda_m", &PmsmParams::lambda_m)
      .def_readwrite("pole_pairs", &PmsmParams::pole_pairs)
      .def_property_readonly("K_t", &PmsmParams::K_t);
  py::class_<LoopSeparation>(c, "LoopSeparation")
      .def_readonly("current_to_velocity", &LoopSeparation::current_to_velocity)
      .def_readonly("velocity_to_position", &LoopSeparation::velocity_to_position)
      .def_readonly("separated", &LoopSeparation::separated)
      .def_readonly("in_band", &LoopSeparation::in_band);
  c.def("loop_separation", &loop_separation, py::arg("current_bw"), py::arg("velocity_bw"), py::arg("position_bw"));
  py::class_<CascadeConfig>(c, "CascadeConfig")
      .def(py::init<>())
      .def_readwrite("joint", &CascadeConfig::joint)
      .def_readwrite("motor", &CascadeConfig::motor)
      .def_readwrite("v_dc", &CascadeConfig::v_dc)
      .def_readwrite("current_rate", &CascadeConfig::current_rate)
      .def_readwrite("velocity_rate", &CascadeConfig::velocity_rate)
      .def_readwrite("position_rate", &CascadeConfig::position_rate)
      .def_readwrite("current_bw", &CascadeConfig::current_bw)
      .def_readwrite("velocity_bw", &CascadeConfig::velocity_bw)
      .def_readwrite("position_bw", &CascadeConfig::position_bw)
      .def_readwrite("feedforward", &CascadeConfig::feedforward)
      .def_readwrite("encoder_cpr", &CascadeConfig::encoder_cpr)
      .def_readwrite("current_lsb", &CascadeConfig::current_lsb);
  c.def("run_cascade", [](const CascadeConfig& cfg, const Profile& ref, double duration) {
        const CascadeRun r = run_cascade(cfg, ref, duration);
        const CascadeMetrics& m = r.metrics;
        py::dict d;
        d["peak_current"] = m.peak_current, d["max_tracking_error"] = m.max_tracking_error, d["final_error"] = m.final_error;
        d["max_abs_id"] = m.max_abs_id, d["time_current_limited"] = m.time_current_limited;
        d["time_voltage_limited"] = m.time_voltage_limited;
        d["t"] = array(r.t), d["q_ref"] = array(r.q_ref), d["q"] = array(r.q), d["v"] = array(r.v);
        d["iq_ref"] = array(r.iq_ref), d["iq"] = array(r.iq), d["id"] = array(r.id);
        return d;
      }, py::arg("config"), py::arg("ref"), py::arg("duration"), "metrics and time series (position-loop rate) as a dict");

  py::enum_<TrajectoryProfile>(c, "TrajectoryProfile").value("STEP", TrajectoryProfile::Step).value("TRAPEZOID", TrajectoryProfile::Trapezoid).value("SCURVE", TrajectoryProfile::SCurve);
  c.attr("Shape") = c.attr("TrajectoryProfile");  // alias
  py::class_<JointExampleConfig>(c, "JointExampleConfig")
      .def(py::init<>())
      .def_readwrite("joint", &JointExampleConfig::joint)
      .def_readwrite("wn", &JointExampleConfig::wn)
      .def_readwrite("zeta", &JointExampleConfig::zeta)
      .def_readwrite("target", &JointExampleConfig::target)
      .def_readwrite("profile", &JointExampleConfig::profile)
      .def_readwrite("shape", &JointExampleConfig::profile, "alias of profile")
      .def_readwrite("v_max", &JointExampleConfig::v_max)
      .def_readwrite("a_max", &JointExampleConfig::a_max)
      .def_readwrite("j_max", &JointExampleConfig::j_max)
      .def_readwrite("feedforward", &JointExampleConfig::feedforward)
      .def_readwrite("Ts", &JointExampleConfig::Ts)
      .def_readwrite("dt", &JointExampleConfig::dt)
      .def_readwrite("duration", &JointExampleConfig::duration);
  c.def("joint_summary", [](const JointExampleConfig& cfg) {
        const JointSummary s = joint_summary(cfg);
        py::dict d;
        d["J_total"] = s.J_total, d["Kp"] = s.Kp, d["Kd"] = s.Kd, d["step_torque"] = s.step_torque;
        d["step_motor_torque"] = s.step_motor_torque, d["step_current"] = s.step_current;
        return d;
      }, py::arg("config"));
  c.def("run_joint", [](const JointExampleConfig& cfg) {
        const JointRun r = run_joint(cfg);
        const JointMetrics& m = r.metrics;
        py::dict d;
        d["peak_current"] = m.peak_current, d["peak_command"] = m.peak_command, d["rise_time"] = m.rise_time;
        d["overshoot"] = m.overshoot, d["settling_time"] = m.settling_time, d["time_saturated"] = m.time_saturated;
        d["final_error"] = m.final_error;
        d["t"] = array(r.t), d["q_ref"] = array(r.q_ref), d["q"] = array(r.q), d["v"] = array(r.v);
        d["i_cmd"] = array(r.i_cmd), d["i"] = array(r.i);
        return d;
      }, py::arg("config"), "metrics and time series (one row per PD tick) as a dict");
  using control::JointSpaceController;
  py::class_<JointSpaceController> js(c, "JointSpaceController",
                                      "gravity compensation, computed torque or joint impedance of an arm (joint_space.hpp)");
  py::enum_<JointSpaceController::Law>(js, "Law")
      .value("GRAVITY_COMPENSATION", JointSpaceController::Law::GravityCompensation)
      .value("COMPUTED_TORQUE", JointSpaceController::Law::ComputedTorque)
      .value("IMPEDANCE", JointSpaceController::Law::Impedance);
  js.def(py::init<const Model&, JointSpaceController::Law, VecIn, VecIn>(), py::arg("model"), py::arg("law"),
         py::arg("kp"), py::arg("kd"), py::keep_alive<1, 2>())
      .def("tick", [](JointSpaceController& ctl, const Model& mm, VecIn q, VecIn qd, VecIn q_d,
                      VecIn qd_d, VecIn qdd_d) {
        mm.check_q(q.size());
        mm.check_q(q_d.size(), "q_d");
        for (const VecIn* x : {&qd, &qd_d, &qdd_d}) mm.check_v(x->size(), "a velocity-sized argument");
        VectorX tau(mm.nv);
        ctl.tick(q, qd, q_d, qd_d, qdd_d, tau);
        return tau;
      }, py::arg("model"), py::arg("q"), py::arg("qd"), py::arg("q_d"), py::arg("qd_d"), py::arg("qdd_d"))
      .def_static("critical_damping", &JointSpaceController::critical_damping, py::arg("model"), py::arg("q"), py::arg("K"));
  using control::OperationalSpaceController;
  py::class_<OperationalSpaceController>(c, "OperationalSpaceController",
                                         "operational-space control of one frame with a null-space torque (operational_space.hpp)")
      .def(py::init([](const Model& mm, const FrameArg& frame, const Vector6& K, const Vector6& D, double lambda) {
             return std::make_unique<OperationalSpaceController>(mm, frame_index(mm, frame), K, D, lambda);
           }),
           py::arg("model"), py::arg("frame"), py::arg("K"), py::arg("D"), py::arg("damping") = 0.0, py::keep_alive<1, 2>())
      .def("tick", [](OperationalSpaceController& ctl, const Model& mm, VecIn q, VecIn qd, const SE3& goal,
                      const Vector6& xd_d, const Vector6& xdd_d, std::optional<VectorX> tau0) {
        mm.check_q(q.size());
        mm.check_v(qd.size(), "qd");
        const VectorX t0 = tau0 ? *tau0 : VectorX::Zero(mm.nv);
        mm.check_v(t0.size(), "tau0");
        VectorX tau(mm.nv);
        if (!ctl.tick(q, qd, goal, xd_d, xdd_d, t0, tau))
          throw Error("operational-space controller: the task is singular here (give it damping)");
        return tau;
      }, py::arg("model"), py::arg("q"), py::arg("qd"), py::arg("goal"), py::arg("xd_d"), py::arg("xdd_d"),
         py::arg("tau0") = py::none())
      .def_property_readonly("commanded_acceleration", [](const OperationalSpaceController& ctl) {
        return Vector6(ctl.commanded_acceleration());
      })
      .def("set_torque_limits", &OperationalSpaceController::set_torque_limits, py::arg("on"))
      .def_property_readonly("saturated", &OperationalSpaceController::saturated)
      .def("reset", &OperationalSpaceController::reset);
  js.def("set_torque_limits", &JointSpaceController::set_torque_limits, py::arg("on"))
      .def_property_readonly("saturated", &JointSpaceController::saturated)
      .def("reset", &JointSpaceController::reset);
  bind_interaction(c);
}

}  // namespace sinew::python
