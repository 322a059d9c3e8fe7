// SPDX-License-Identifier: BSD-3-Clause
// sinew.locomotion, its DCM half: the LIP and its DCM (include/sinew/locomotion/dcm.hpp;
// Englsberger et al., IEEE T-RO 2015), footsteps (footsteps.hpp), the walking pattern
// (walking_pattern.hpp), step adjustment (step_adjustment.hpp) and the DCM push scenarios
// (apps/tools/tools/dcm_push.hpp).
#include <variant>

#include "bindings.hpp"
#include "sinew/error.hpp"
#include "sinew/locomotion/dcm.hpp"
#include "sinew/locomotion/footsteps.hpp"
#include "sinew/locomotion/step_adjustment.hpp"
#include "sinew/locomotion/walking_pattern.hpp"
#include "sinew/locomotion/zmp.hpp"
#include "tools/dcm_push.hpp"

namespace sinew::python {

void bind_dcm(py::module_& l) {
  using namespace locomotion;
  l.def("lip_omega", &lip_omega, py::arg("height"), py::arg("gravity") = 9.81,
        "omega = sqrt(g / z) of a linear inverted pendulum of height z (m).");
  py::class_<LipState>(l, "LipState", "The state of a linear inverted pendulum: CoM position x and velocity v (plane).")
      .def(py::init([](const Vector2& x, const Vector2& v) { return LipState{x, v}; }), py::arg("x") = Vector2::Zero(),
           py::arg("v") = Vector2::Zero())
      .def_readwrite("x", &LipState::x)
      .def_readwrite("v", &LipState::v)
      .def("dcm", &LipState::dcm, py::arg("omega"), "The DCM xi = x + v / omega.");
  l.def("lip_step", &lip_step, py::arg("state"), py::arg("zmp"), py::arg("omega"), py::arg("dt"),
        py::arg("accel") = Vector2::Zero(),
        "The pendulum x'' = omega^2 (x - zmp) + accel over dt, the ZMP and the push acceleration held (exact).");
  py::class_<DcmPlanner::Sample>(l, "DcmSample", "ZMP, DCM and DCM velocity of the reference at one instant.")
      .def_readonly("zmp", &DcmPlanner::Sample::zmp)
      .def_readonly("dcm", &DcmPlanner::Sample::dcm)
      .def_readonly("dcm_velocity", &DcmPlanner::Sample::dcm_velocity);
  py::class_<DcmPlanner>(l, "DcmPlanner",
                         "The DCM reference of a piecewise-linear ZMP plan (reverse recursion from rest at the end).")
      .def(py::init<double, int>(), py::arg("omega") = 3.5, py::arg("capacity") = 512)
      .def_property_readonly("omega", &DcmPlanner::omega)
      .def("reset", &DcmPlanner::reset, py::arg("t0"), py::arg("p0"), "Starts the plan at time t0 with the ZMP at p0.")
      .def(
          "append",
          [](DcmPlanner& p, double duration, const Vector2& p_end) {
            if (!p.append(duration, p_end))
              throw ArgumentError("duration must be a finite number >= 0 s and the capacity not full (duration " +
                                  std::to_string(duration) + ")");
          },
          py::arg("duration"), py::arg("p_end"), "Appends a segment of this duration, the ZMP moving linearly to p_end.")
      .def("plan", &DcmPlanner::plan, "The reverse recursion (after the last append).")
      .def("sample", &DcmPlanner::sample, py::arg("t"), "The reference at time t.")
      .def_property_readonly("start_time", &DcmPlanner::start_time)
      .def_property_readonly("end_time", &DcmPlanner::end_time)
      .def_property_readonly("segments", &DcmPlanner::segments);
  py::class_<DcmGains>(l, "DcmGains", "Gains of the DCM tracking law (Caron's lipm_walking_controller defaults).")
      .def(py::init([](double kp, double ki, double kd, double tau) { return DcmGains{kp, ki, kd, tau}; }), py::arg("kp") = 5.0,
           py::arg("ki") = 10.0, py::arg("kd") = 0.0, py::arg("integrator_time_constant") = 10.0)
      .def_readwrite("kp", &DcmGains::kp)
      .def_readwrite("ki", &DcmGains::ki)
      .def_readwrite("kd", &DcmGains::kd)
      .def_readwrite("integrator_time_constant", &DcmGains::integrator_time_constant);
  py::class_<DcmTracker>(l, "DcmTracker",
                         "p = p_ref + (1 + kp/w) e + (ki/w) I + (kd/w) e', e = xi - xi_ref, projected on the ZMP limits.")
      .def(py::init<double, const DcmGains&>(), py::arg("omega"), py::arg("gains") = DcmGains{})
      .def(
          "compute",
          [](DcmTracker& t, const Vector2& dcm, const Vector2& dcm_ref, const Vector2& zmp_ref, const SupportPolygon* limits,
             double dt) { return t.compute(dcm, dcm_ref, zmp_ref, limits ? *limits : SupportPolygon{}, dt); },
          py::arg("dcm"), py::arg("dcm_ref"), py::arg("zmp_ref"), py::arg("limits") = nullptr, py::arg("dt") = 1e-3,
          "The ZMP command (projected on `limits` when given); integrates the error over dt.")
      .def("reset", &DcmTracker::reset)
      .def_property_readonly("integral", &DcmTracker::integral)
      .def_property_readonly("saturated", &DcmTracker::saturated, "The last command was projected on the limits.")
      .def_property_readonly("unconstrained", &DcmTracker::unconstrained, "The last command before the projection.");
  py::enum_<Side>(l, "Side", "A foot.").value("Left", Side::Left).value("Right", Side::Right);
  py::class_<Footstep>(l, "Footstep", "A sole placement on the ground: side and pose (x, y, yaw).")
      .def(py::init([](Side s, const Vector3& pose) { return Footstep{s, pose}; }), py::arg("side"), py::arg("pose"))
      .def_readwrite("side", &Footstep::side)
      .def_readwrite("pose", &Footstep::pose);
  l.def(
      "plan_footsteps",
      [](const Vector3& left, const Vector3& right, const Vector3& command, int steps, double width, double step_period) {
        FootstepPlannerOptions o;
        o.width = width, o.step_period = step_period;
        return plan_footsteps(left, right, command, steps, o);
      },
      py::arg("left"), py::arg("right"), py::arg("command"), py::arg("steps"), py::arg("width") = 0.2,
      py::arg("step_period") = 0.7,
      "Footsteps for the velocity command (v_x, v_y, omega_z) from the feet at left, right (x, y, yaw); the last step "
      "closes the stance. Raises for a command the legs cannot reach.");
  py::class_<WalkSample>(l, "WalkSample", "What the walking pattern asks for at one instant.")
      .def_readonly("t", &WalkSample::t)
      .def_readonly("step", &WalkSample::step)
      .def_property_readonly("contact", [](const WalkSample& s) { return py::make_tuple(s.contact[0], s.contact[1]); })
      .def_readonly("swinging", &WalkSample::swinging)
      .def_readonly("swing_side", &WalkSample::swing_side)
      .def_readonly("swing_pose", &WalkSample::swing_pose)
      .def_property_readonly("foot", [](const WalkSample& s) { return py::make_tuple(s.foot[0], s.foot[1]); })
      .def_readonly("ref", &WalkSample::ref, "ZMP, DCM and DCM velocity references");
  py::class_<WalkingPattern>(l, "WalkingPattern", "Gait schedule, swing and DCM reference of a footstep plan.")
      .def(py::init([](const SE3& left, const SE3& right, const Vector2& p_start, std::vector<Footstep> steps,
                       double single_support, double double_support, double omega) {
             WalkTiming t;
             t.single_support = single_support, t.double_support = double_support;
             return WalkingPattern(left, right, p_start, std::move(steps), t, omega);
           }),
           py::arg("left"), py::arg("right"), py::arg("p_start"), py::arg("steps"), py::arg("single_support") = 0.6,
           py::arg("double_support") = 0.1, py::arg("omega") = 3.5)
      .def("sample", &WalkingPattern::sample, py::arg("t"))
      .def("adjust_step", &WalkingPattern::adjust_step, py::arg("k"), py::arg("pose"), py::arg("now"),
           "Moves footstep k (not landed) to pose; False when landed or out of reach.")
      .def("shift_steps", &WalkingPattern::shift_steps, py::arg("k"), py::arg("shift"), py::arg("now"),
           "Moves footstep k and all later ones by shift (x, y); False when landed or out of reach.")
      .def("retime_step", &WalkingPattern::retime_step, py::arg("k"), py::arg("touch"), py::arg("now"),
           "Step k, swinging at now, lands at touch instead (>= now + 0.02 s and its lift-off + 0.1 s); every later "
           "phase moves by the same time. False otherwise.")
      .def_property_readonly("end_time", &WalkingPattern::end_time)
      .def("lift_time", &WalkingPattern::lift_time, py::arg("k"))
      .def("touch_time", &WalkingPattern::touch_time, py::arg("k"))
      .def_property_readonly("steps", [](const WalkingPattern& p) {
        std::vector<Footstep> v;
        for (int k = 0; k < p.steps(); ++k) v.push_back(p.step(k));
        return v;
      });
  l.def(
      "adjust_footstep",
      [](WalkingPattern& p, double t, const Vector2& dcm, const std::variant<SupportPolygon, Vector2>& zmp, double threshold,
         double freeze, bool move_later_steps) {
        const StepAdjustmentOptions o{threshold, freeze, move_later_steps};
        const StepAdjustment a = std::holds_alternative<SupportPolygon>(zmp) ? adjust_footstep(p, t, dcm, std::get<SupportPolygon>(zmp), o)
                                                                             : adjust_footstep(p, t, dcm, std::get<Vector2>(zmp), o);
        return py::dict(py::arg("moved") = a.moved, py::arg("step") = a.step, py::arg("predicted_error") = a.predicted_error,
                        py::arg("shift") = a.shift, py::arg("retimed") = a.retimed, py::arg("touch_time") = a.touch_time);
      },
      py::arg("pattern"), py::arg("t"), py::arg("dcm"), py::arg("zmp"), py::arg("threshold") = 0.01, py::arg("freeze") = 0.1,
      py::arg("move_later_steps") = true,
      "Moves the swinging footstep when the DCM cannot reach its reference at touch-down with the ZMP inside zmp "
      "(the stance's ZMP limits, a SupportPolygon, or one point the ZMP is held at); returns a dict "
      "(moved, step, predicted_error, shift).");
  l.def(
      "dcm_push",
      [](bool walking, std::optional<double> force, std::optional<double> duration, std::optional<Vector2> direction,
         std::optional<double> time, bool step_adjustment, int push_step, double phase, double height, double mass,
         const DcmGains& gains, double sole_half_x, double sole_half_y, double zmp_margin, double speed, int steps) {
        tools::DcmPushConfig c;
        c.walking = walking, c.force = force, c.duration = duration, c.direction = direction, c.time = time;
        c.step_adjustment = step_adjustment, c.push_step = push_step, c.phase = phase, c.height = height, c.mass = mass;
        c.gains = gains, c.sole_half_x = sole_half_x, c.sole_half_y = sole_half_y, c.zmp_margin = zmp_margin;
        c.speed = speed, c.steps = steps;
        const tools::DcmPushResult r = tools::run_dcm_push(c);
        return py::dict(py::arg("success") = r.success, py::arg("fell") = r.fell, py::arg("message") = r.message,
                        py::arg("force") = r.force, py::arg("duration") = r.duration, py::arg("time") = r.time,
                        py::arg("direction") = r.direction, py::arg("dcm_error_final") = r.dcm_error_final,
                        py::arg("max_dcm_error") = r.max_dcm_error, py::arg("overshoots") = r.overshoots,
                        py::arg("settle_time") = r.settle_time, py::arg("max_zmp_fraction") = r.max_zmp_fraction,
                        py::arg("steps_adjusted") = r.steps_adjusted, py::arg("fall_time") = r.fall_time,
                        py::arg("ticks") = r.ticks);
      },
      py::kw_only(), py::arg("walking") = false, py::arg("force") = py::none(), py::arg("duration") = py::none(),
      py::arg("direction") = py::none(), py::arg("time") = py::none(), py::arg("step_adjustment") = true,
      py::arg("push_step") = 4, py::arg("phase") = 0.3, py::arg("height") = 0.78, py::arg("mass") = 33.0,
      py::arg("gains") = DcmGains{}, py::arg("sole_half_x") = 0.112, py::arg("sole_half_y") = 0.065,
      py::arg("zmp_margin") = 0.015, py::arg("speed") = 0.28, py::arg("steps") = 12,
      "A push on the linear inverted pendulum under DCM tracking (the scenario of `sinew dcm-push`). Standing "
      "(default): both feet down, verdict the DCM back within 5 mm within 3 s with at most one overshoot. Walking: "
      "12 steps at 0.28 m/s, a 150 N, 0.05 s push, adjust_footstep each tick unless step_adjustment is False; "
      "verdict no fall. None: the scenario's default. Returns a dict (success, fell, dcm_error_final, overshoots, "
      "settle_time, steps_adjusted, max_dcm_error, max_zmp_fraction, force, duration, time, direction, ...). Raises "
      "ValueError naming the argument and its range for bad input.");
}

}  // namespace sinew::python
