// SPDX-License-Identifier: BSD-3-Clause
// sinew.locomotion, the quadruped's locomotion (include/sinew/locomotion/gait.hpp, foothold.hpp,
// quadruped_controller.hpp): Gait, gait_by_name, gait_names, GaitScheduler, FootholdOptions,
// raibert_foothold, QuadrupedOptions (its `mpc` the ConvexMpcOptions of bind_locomotion_mpc.cpp),
// LegState, QuadrupedDiagnostics, QuadrupedController, quadruped_stance, check_quadruped_torques;
// and sinew.locomotion.trot (python/bind_trot.cpp). The per-leg accessors, noexcept in C++, raise
// ArgumentError (ValueError) for a leg outside 0..3 here.
#include <string>
#include <variant>

#include "bindings.hpp"
#include "sinew/error.hpp"
#include "sinew/locomotion/foothold.hpp"
#include "sinew/locomotion/gait.hpp"
#include "sinew/locomotion/quadruped_controller.hpp"

namespace sinew::python {

void bind_trot(py::module_& l);  // python/bind_trot.cpp

namespace {

using namespace locomotion;
using Feet = std::array<std::string, kLegs>;
using GaitArg = std::variant<Gait, std::string>;
using Legs3 = Eigen::Matrix<double, kLegs, 3, Eigen::RowMajor>;

int leg_index(int leg) {
  if (leg < 0 || leg >= kLegs) throw ArgumentError("leg must be in [0, 4) (FL FR RL RR), not " + std::to_string(leg));
  return leg;
}

Gait gait_of(const GaitArg& g) {
  if (const auto* s = std::get_if<std::string>(&g)) return gait_by_name(*s);
  const Gait& x = std::get<Gait>(g);
  check(x);
  return x;
}

void check_state(int nq, int nv, ConstVectorRef q, ConstVectorRef v) {
  if (q.size() != nq) throw ArgumentError("q must have nq = " + std::to_string(nq) + " entries, not " + std::to_string(q.size()));
  if (v.size() != nv) throw ArgumentError("v must have nv = " + std::to_string(nv) + " entries, not " + std::to_string(v.size()));
}

// Per-leg vectors of the controller as a (4, 3) array, rows FL FR RL RR.
template <class F>
Legs3 per_leg(F f) {
  Legs3 a;
  for (int i = 0; i < kLegs; ++i) a.row(i) = f(i).transpose();
  return a;
}

// The controller keeps a reference to its model: the Python object keeps the Model alive.
struct PyQuadruped {
  py::object model_ref;
  std::unique_ptr<QuadrupedController> c;
  int nq = 0, nv = 0;
};

void bind_gait(py::module_& l) {
  py::class_<Gait>(l, "Gait",
                   "A periodic gait: period T (s) and, per leg (FL FR RL RR), the phase offset at which its stance "
                   "begins and its duty factor (fractions of T). offset and duty are read and assigned as whole "
                   "4-lists (g.duty = [...]; an item assignment on the returned list changes nothing).")
      .def(py::init([](const std::string& name, double period, const std::array<double, kLegs>& offset,
                       const std::array<double, kLegs>& duty) {
             Gait g;
             g.name = name, g.period = period, g.offset = offset, g.duty = duty;
             check(g);
             return g;
           }),
           py::kw_only(), py::arg("name") = "custom", py::arg("period") = 0.3, py::arg("offset") = std::array<double, kLegs>{},
           py::arg("duty") = std::array<double, kLegs>{1.0, 1.0, 1.0, 1.0},
           "A gait from its period (s, in (0, 10]), offsets (each in [0, 1)) and duty factors (each in (0, 1]); raises "
           "sinew.ArgumentError naming the bad field.")
      .def_readwrite("name", &Gait::name)
      .def_readwrite("period", &Gait::period, "s")
      .def_readwrite("offset", &Gait::offset, "fraction of the period at which each leg's stance begins (FL FR RL RR)")
      .def_readwrite("duty", &Gait::duty, "fraction of the period each leg is in stance (1: always)")
      .def("standing", &Gait::standing, "every duty factor is 1")
      .def("check", [](const Gait& g) { check(g); },
           "Raises sinew.ArgumentError naming the field when the period is not in (0, 10] s, an offset not in [0, 1) or a "
           "duty factor not in (0, 1].")
      .def("__repr__", [](const Gait& g) {
        return "Gait(name='" + g.name + "', period=" + std::to_string(g.period) + ")";
      });
  l.def("gait_by_name", &gait_by_name, py::arg("name"),
        "One of the gaits of MIT Cheetah's controllers: stand, trot, pace, bound, pronk, walk (gait_names()). Raises "
        "sinew.ArgumentError naming the unknown gait and the known ones.");
  l.def("gait_names", [] { return std::string(gait_names()); }, "'stand, trot, pace, bound, pronk, walk'");

  py::class_<GaitScheduler>(l, "GaitScheduler",
                            "The gait phase phi in [0, 1) and each leg's stance or swing: leg i's phase (phi - offset_i) "
                            "mod 1 is a stance while below duty_i. A requested gait starts at the next wrap of phi.")
      .def(py::init([](const GaitArg& g) { return GaitScheduler(gait_of(g)); }), py::arg("gait"),
           "From a Gait or a gait's name.")
      .def(
          "advance",
          [](GaitScheduler& s, double dt) {
            if (!(dt >= 0.0) || !std::isfinite(dt)) throw ArgumentError("dt must be a finite number >= 0 s, not " + std::to_string(dt));
            s.advance(dt);
          },
          py::arg("dt"), "Advances the gait phase by dt seconds (dt >= 0).")
      .def("request", [](GaitScheduler& s, const GaitArg& g) { s.request(gait_of(g)); }, py::arg("gait"),
           "Switch to this Gait (or gait name) at the next wrap of the phase (at once from stand).")
      .def_property_readonly("switch_pending", &GaitScheduler::switch_pending, "a requested gait waits for the wrap")
      .def_property_readonly("gait", &GaitScheduler::gait, "the current Gait (a copy)")
      .def_property_readonly("phase", &GaitScheduler::phase, "the gait phase in [0, 1)")
      .def("stance", [](const GaitScheduler& s, int leg) { return s.stance(leg_index(leg)); }, py::arg("leg"),
           "Leg (0..3, FL FR RL RR) in stance now.")
      .def("progress", [](const GaitScheduler& s, int leg) { return s.progress(leg_index(leg)); }, py::arg("leg"),
           "Stance (or swing) progress of the leg in [0, 1).")
      .def("stance_at", [](const GaitScheduler& s, int leg, double t) { return s.stance_at(leg_index(leg), t); }, py::arg("leg"),
           py::arg("t"), "Whether the leg is scheduled in stance t seconds from now (after the next wrap: the requested gait).")
      .def("stance_time", [](const GaitScheduler& s, int leg) { return s.stance_time(leg_index(leg)); }, py::arg("leg"),
           "Duration of a stance of the leg in the current gait (s).")
      .def("swing_time", [](const GaitScheduler& s, int leg) { return s.swing_time(leg_index(leg)); }, py::arg("leg"),
           "Duration of a swing of the leg in the current gait (s).")
      .def("time_left", [](const GaitScheduler& s, int leg) { return s.time_left(leg_index(leg)); }, py::arg("leg"),
           "Time until the leg's current stance or swing ends (s); inf while standing.");
}

void bind_foothold(py::module_& l) {
  py::class_<FootholdOptions>(l, "FootholdOptions", "Options of raibert_foothold: CoM height, gravity, capture-point gain, clip radius.")
      .def(py::init([](double height, double gravity, double gain, double max_offset) {
             return FootholdOptions{height, gravity, gain, max_offset};
           }),
           py::kw_only(), py::arg("height") = 0.3, py::arg("gravity") = 9.81, py::arg("gain") = -1.0, py::arg("max_offset") = 0.2)
      .def_readwrite("height", &FootholdOptions::height, "h: the CoM's height above the ground (m)")
      .def_readwrite("gravity", &FootholdOptions::gravity, "g (m/s^2)")
      .def_readwrite("gain", &FootholdOptions::gain, "k of the capture-point term; < 0: sqrt(h / g)")
      .def_readwrite("max_offset", &FootholdOptions::max_offset, "largest horizontal distance of the foothold from the hip (m)");
  l.def(
      "raibert_foothold",
      [](const Vector3& hip, const Vector3& v, const Vector3& v_cmd, double yaw_rate_cmd, double stance_time,
         const FootholdOptions& o) { return Eigen::Vector2d(raibert_foothold(hip, v, v_cmd, yaw_rate_cmd, stance_time, o)); },
      py::arg("hip"), py::arg("v"), py::arg("v_cmd"), py::arg("yaw_rate_cmd") = 0.0, py::arg("stance_time") = 0.15,
      py::arg("options") = FootholdOptions{},
      "The foothold (x, y) of Raibert's heuristic with a capture-point term: p_h + v T/2 + k (v - v_cmd) + (h / g) "
      "(v x omega_cmd), the offset from the hip clipped to options.max_offset. hip, v, v_cmd: 3-vectors (world; x and y "
      "read, omega_cmd = (0, 0, yaw_rate_cmd)).");
}

void bind_options(py::module_& l) {
  using O = QuadrupedOptions;
  py::class_<O>(l, "QuadrupedOptions",
                "Options of QuadrupedController: feet, control period, MPC (mpc: a ConvexMpcOptions), contacts, swing, "
                "the WBC's gains and weights, and the modes (use_mpc, use_wbc). feet is assigned as a whole 4-list.")
      .def(py::init<>())
      .def_readwrite("feet", &O::feet, "foot frames FL FR RL RR (the centres of spherical feet)")
      .def_readwrite("foot_radius", &O::foot_radius, "m; the contact point is this far below the foot frame")
      .def_readwrite("dt", &O::dt, "control period (s)")
      .def_readwrite("mpc_every", &O::mpc_every, "ticks between MPC solves")
      .def_readwrite("mpc", &O::mpc, "the convex MPC's ConvexMpcOptions (horizon, its step, weights, force bounds)")
      .def_readwrite("mu", &O::mu, "friction of the WBC's pyramids and of the MPC")
      .def_readwrite("swing_height", &O::swing_height, "apex of a swing above the ground (m)")
      .def_readwrite("touch_velocity", &O::touch_velocity, "m/s downwards at the end of a swing (and while late)")
      .def_readwrite("touch_force", &O::touch_force, "fraction of the weight on a foot that counts as contact")
      .def_readwrite("early_contact", &O::early_contact, "fraction of a swing after which a contact ends it")
      .def_readwrite("touch_depth", &O::touch_depth, "m below the ground a swing ends")
      .def_readwrite("max_lift_delay", &O::max_lift_delay, "fraction of a swing a lift-off waits for a late leg")
      .def_readwrite("joint_acceleration_limit", &O::joint_acceleration_limit, "largest joint acceleration of the WBC (rad/s^2)")
      .def_readwrite("max_foothold_offset", &O::max_foothold_offset, "m from the hip; < 0: 0.6 of the leg's horizontal reach")
      .def_readwrite("com_kp", &O::com_kp)
      .def_readwrite("com_kd", &O::com_kd)
      .def_readwrite("com_weight", &O::com_weight)
      .def_readwrite("base_kp", &O::base_kp)
      .def_readwrite("base_kd", &O::base_kd)
      .def_readwrite("base_weight", &O::base_weight)
      .def_readwrite("swing_kp", &O::swing_kp)
      .def_readwrite("swing_kd", &O::swing_kd)
      .def_readwrite("swing_weight", &O::swing_weight)
      .def_readwrite("force_weight", &O::force_weight, "weight of the MPC's forces as force tasks (per N^2)")
      .def_readwrite("posture_kp", &O::posture_kp)
      .def_readwrite("posture_kd", &O::posture_kd)
      .def_readwrite("posture_weight", &O::posture_weight)
      .def_readwrite("use_mpc", &O::use_mpc, "False: the WBC shares the load itself (no force reference)")
      .def_readwrite("use_wbc", &O::use_wbc, "False: each leg controlled alone (tau = -J^T f in stance, a PD in swing)")
      .def_readwrite("leg_kp", &O::leg_kp, "swing PD of the legs' own control, per kg of the robot (N/m/kg)")
      .def_readwrite("leg_kd", &O::leg_kd, "per kg of the robot (N s/m/kg)");
}

void bind_controller(py::module_& l) {
  py::enum_<LegState>(l, "LegState", "What a leg is doing: Stance, Swing, Late (its swing ended without a contact; descending).")
      .value("Stance", LegState::Stance)
      .value("Swing", LegState::Swing)
      .value("Late", LegState::Late);
  using D = QuadrupedDiagnostics;
  py::class_<D>(l, "QuadrupedDiagnostics", "This tick's statuses and times, and the counters since construction.")
      .def_readonly("wbc_status", &D::wbc_status, "sinew.wbc.Status")
      .def_readonly("mpc_status", &D::mpc_status, "MpcStatus of the last solve")
      .def_readonly("mpc_solved", &D::mpc_solved, "an MPC solve ran this tick")
      .def_readonly("mpc_us", &D::mpc_us, "this tick's MPC time (us; 0 when none ran)")
      .def_readonly("wbc_us", &D::wbc_us, "this tick's WBC time (us)")
      .def_readonly("mpc_solves", &D::mpc_solves)
      .def_readonly("mpc_fallbacks", &D::mpc_fallbacks)
      .def_readonly("horizon_shortened", &D::horizon_shortened)
      .def_readonly("wbc_fallbacks", &D::wbc_fallbacks)
      .def_readonly("early_contacts", &D::early_contacts)
      .def_readonly("late_contacts", &D::late_contacts)
      .def_readonly("touchdowns", &D::touchdowns);

  py::class_<PyQuadruped>(l, "QuadrupedController",
                          "A quadruped's locomotion controller at 1 kHz (Di Carlo 2018; Kim 2019): gait scheduler -> "
                          "footholds -> convex MPC (every mpc_every ticks) -> whole-body control -> joint torques. "
                          "compute(q, v, foot_force) once per tick; tau holds the nv - 6 joint torques.")
      .def(py::init([](py::object model, VecIn q_stance, double ground_z, const GaitArg& gait, const QuadrupedOptions& options) {
             const Model& m = model.cast<const Model&>();
             PyQuadruped p;
             p.model_ref = model;
             p.c = std::make_unique<QuadrupedController>(m, VectorX(q_stance), ground_z, gait_of(gait), options);
             p.nq = m.nq, p.nv = m.nv;
             return p;
           }),
           py::arg("model"), py::arg("q_stance"), py::arg("ground_z") = 0.0, py::arg("gait") = "stand",
           py::arg("options") = QuadrupedOptions{},
           "model: a sinew.Model with a free-flyer root (kept alive by the controller); q_stance: the standing "
           "configuration (quadruped_stance) its posture task holds; ground_z: the ground's height; gait: the starting "
           "Gait or gait name; options: QuadrupedOptions (options.feet must name the four foot frames). Raises "
           "sinew.ArgumentError naming the bad option.")
      .def("set_command", [](PyQuadruped& p, const Vector3& c) { p.c->set_command(c); }, py::arg("command"),
           "(v_x, v_y) in m/s in the base's yaw frame and omega_z in rad/s, from the next tick.")
      .def_property_readonly("command", [](const PyQuadruped& p) { return p.c->command(); })
      .def("request_gait", [](PyQuadruped& p, const GaitArg& g) { p.c->request_gait(gait_of(g)); }, py::arg("gait"),
           "Switch to this Gait (or gait name) at the next wrap of the gait phase.")
      .def(
          "compute",
          [](PyQuadruped& p, VecIn q, VecIn v, const std::array<double, kLegs>& foot_force) {
            check_state(p.nq, p.nv, q, v);
            return p.c->compute(q, v, foot_force);
          },
          py::arg("q"), py::arg("v"), py::arg("foot_force"),
          "One tick from the state (q, v) and each foot's sensed normal force (4 values, N; FL FR RL RR). Returns the "
          "WBC's sinew.wbc.Status; the torques are tau.")
      .def_property_readonly("tau", [](const PyQuadruped& p) { return VectorX(p.c->tau()); },
                             "this tick's joint torques (nv - 6, v order): the WBC's or the legs' own control's")
      .def_property_readonly("leg_control_active", [](const PyQuadruped& p) { return p.c->leg_control_active(); },
                             "this tick's torques are the legs' own control's (use_wbc False, or the WBC's QP failed)")
      .def("leg_state", [](const PyQuadruped& p, int leg) { return p.c->leg_state(leg_index(leg)); }, py::arg("leg"))
      .def_property_readonly("leg_states",
                             [](const PyQuadruped& p) {
                               std::vector<LegState> s;
                               for (int i = 0; i < kLegs; ++i) s.push_back(p.c->leg_state(i));
                               return s;
                             },
                             "the four LegStates, FL FR RL RR")
      .def("foothold", [](const PyQuadruped& p, int leg) { return p.c->foothold(leg_index(leg)); }, py::arg("leg"),
           "the foothold a swinging leg heads for (world; z the ground), a stance leg's contact point")
      .def_property_readonly("footholds", [](const PyQuadruped& p) { return per_leg([&](int i) { return p.c->foothold(i); }); },
                             "(4, 3): foothold(0..3)")
      .def("mpc_force", [](const PyQuadruped& p, int leg) { return p.c->mpc_force(leg_index(leg)); }, py::arg("leg"),
           "the last MPC solve's force on the leg (world, the ground on the robot; 0 in the air)")
      .def_property_readonly("mpc_forces", [](const PyQuadruped& p) { return per_leg([&](int i) { return p.c->mpc_force(i); }); },
                             "(4, 3): mpc_force(0..3)")
      .def("wbc_force", [](const PyQuadruped& p, int leg) { return p.c->wbc_force(leg_index(leg)); }, py::arg("leg"),
           "the WBC's contact force on the leg this tick (world)")
      .def_property_readonly("wbc_forces", [](const PyQuadruped& p) { return per_leg([&](int i) { return p.c->wbc_force(i); }); },
                             "(4, 3): wbc_force(0..3)")
      .def_property_readonly("com_reference", [](const PyQuadruped& p) { return p.c->com_reference(); }, "the MPC's CoM reference now")
      .def_property_readonly("yaw_reference", [](const PyQuadruped& p) { return p.c->yaw_reference(); })
      .def_property_readonly("gait", [](const PyQuadruped& p) { return p.c->gait(); }, "the GaitScheduler (a copy)")
      .def_property_readonly("diagnostics", [](const PyQuadruped& p) { return p.c->diagnostics(); },
                             "QuadrupedDiagnostics (a copy)")
      .def_property_readonly("mass", [](const PyQuadruped& p) { return p.c->mass(); }, "kg")
      .def_property_readonly("body_inertia", [](const PyQuadruped& p) { return Matrix3(p.c->body_inertia()); },
                             "composite inertia about the CoM at the stance, base axes (the MPC's)")
      .def_property_readonly("reach", [](const PyQuadruped& p) { return p.c->reach(); },
                             "the leg's horizontal reach at the standing height (m)")
      .def("max_speed", [](const PyQuadruped& p, const GaitArg& g) { return p.c->max_speed(gait_of(g)); }, py::arg("gait"),
           "the largest forward speed the gait's stance allows (m/s)");

  l.def("quadruped_stance", &quadruped_stance, py::arg("model"), py::arg("feet"), py::arg("height"), py::arg("foot_radius") = 0.02,
        "The standing configuration (nq) of a quadruped from its model alone: the base level at `height` over the "
        "ground at x = y = 0, each foot frame foot_radius above it, the CoM over the feet's centre, knees bent "
        "backwards. Raises sinew.ArgumentError naming the foot that cannot reach the ground (the height).");
  l.def("check_quadruped_torques", &check_quadruped_torques, py::arg("model"), py::arg("q_stance"), py::arg("feet"),
        "Raises sinew.ArgumentError naming the joint, its torque and its limit when the stance's static torques (the "
        "weight on four feet) exceed Model.effort_limit.");
}

}  // namespace

void bind_quadruped(py::module_& m) {
  py::module_ l = m.attr("locomotion").cast<py::module_>();
  bind_gait(l);
  bind_foothold(l);
  bind_options(l);
  bind_controller(l);
  bind_trot(l);
}

}  // namespace sinew::python
