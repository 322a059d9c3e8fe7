// SPDX-License-Identifier: BSD-3-Clause
// sinew.locomotion.RaibertHopper, HopperOptions, HopperState, HopperPhase
// (include/sinew/locomotion/raibert_hopper.hpp) and sinew.locomotion.hop(...): `sinew hop` from
// Python (apps/tools/tools/hop.hpp), the fields of its --json in a dict, with the hops and the time
// series.
#include <cmath>
#include <limits>

#include "bindings.hpp"
#include "sinew/error.hpp"
#include "sinew/locomotion/raibert_hopper.hpp"
#include "tools/hop.hpp"

namespace sinew::python {
namespace {
using locomotion::HopperOptions;
using locomotion::HopperPhase;
using locomotion::HopperState;
using locomotion::RaibertHopper;

py::object number(double x) { return std::isfinite(x) ? py::object(py::float_(x)) : py::object(py::none()); }

// The messages of run_hop name the command line's options (--speeds); here the keywords (speeds).
std::string keyword_names(std::string s) {
  for (const char* o : {"--speeds", "--segment", "--height"}) {
    const std::string opt(o);
    for (std::size_t p = s.find(opt); p != std::string::npos; p = s.find(opt)) s.replace(p, opt.size(), opt.substr(2));
  }
  return s;
}

py::dict hop(const std::vector<double>& speeds, double segment, double height, bool sweep, bool record, const py::object& out) {
  tools::HopConfig c;
  c.speeds = speeds, c.segment = segment, c.height = height, c.sweep = sweep;
  const std::string dir = out.is_none() ? std::string() : py::str(out).cast<std::string>();
  c.record = record || !dir.empty();
  tools::HopResult r;
  try {
    py::gil_scoped_release release;
    r = tools::run_hop(c);
  } catch (const ArgumentError& e) {
    throw ArgumentError(keyword_names(e.what()));
  }
  py::dict d;
  d["stable"] = r.stable, d["success"] = r.success, d["acceptance"] = r.acceptance, d["message"] = r.message;
  d["hops"] = r.hops, d["pitch_max"] = r.pitch_max, d["height_command"] = c.height;
  d["height_error"] = number(r.height_error), d["height_mean"] = number(r.height_mean);
  d["lowest_trackable_speed"] = number(r.lowest_trackable_speed), d["max_slip"] = r.max_slip, d["duration"] = r.duration;
  py::list segs, swept, hops;
  for (const tools::HopSegmentResult& s : r.segments) {
    py::dict e;
    e["speed_command"] = s.speed_command, e["speed_mean"] = number(s.speed_mean), e["hops_to_track"] = s.hops_to_track;
    e["tracked"] = s.tracked, e["hops"] = s.hops, e["speed_error_max"] = s.speed_error_max;
    segs.append(e);
  }
  for (const tools::SweepPoint& p : r.sweep) {
    py::dict e;
    e["speed"] = p.speed, e["speed_mean"] = number(p.speed_mean), e["hops_to_track"] = p.hops_to_track, e["tracked"] = p.tracked;
    swept.append(e);
  }
  for (const tools::Hop& h : r.hop_list) {
    py::dict e;
    e["segment"] = h.segment, e["speed_command"] = h.speed_command, e["t_touchdown"] = h.t_touchdown, e["t_liftoff"] = h.t_liftoff;
    e["t_next"] = h.t_next, e["foothold"] = h.foothold, e["speed"] = h.speed, e["height"] = h.height;
    e["stance_time"] = h.stance_time, e["flight_time"] = h.flight_time, e["peak_force"] = h.peak_force, e["thrust"] = h.thrust;
    hops.append(e);
  }
  d["segments"] = segs, d["sweep"] = swept, d["hop_list"] = hops;
  // the time series (every 10 ms when recording; empty otherwise)
  const auto n = static_cast<Eigen::Index>(r.samples.size());
  Eigen::MatrixXd series(n, 12);
  for (Eigen::Index i = 0; i < n; ++i) {
    const tools::HopSample& s = r.samples[static_cast<std::size_t>(i)];
    series.row(i) << s.t, s.x, s.z, s.pitch, s.leg_length, s.leg_angle, s.xdot, s.foot_force_x, s.foot_force_z, s.hip_torque, s.thrust,
        s.contact ? 1.0 : 0.0;
  }
  d["series_columns"] = std::vector<std::string>{"t", "x", "z", "pitch", "leg_length", "leg_angle", "xdot", "foot_force_x",
                                                 "foot_force_z", "hip_torque", "thrust", "contact"};
  d["series"] = series;
  d["outputs"] = dir.empty() ? std::vector<std::string>{} : tools::write_hop_outputs(c, r, dir);
  return d;
}

}  // namespace

void bind_hop(py::module_& m) {
  py::module_ l = m.attr("locomotion");
  py::enum_<HopperPhase>(l, "HopperPhase", "Phase of the hopper's state machine.")
      .value("Flight", HopperPhase::Flight)
      .value("Compression", HopperPhase::Compression)
      .value("Thrust", HopperPhase::Thrust);
  py::class_<HopperOptions> o(l, "HopperOptions",
                              "Raibert hopper controller options: the machine (body_mass, leg_mass, leg_com, spring_stiffness, "
                              "rest_length, gravity), the commands (height, speed, pitch) and the gains of the three parts.");
  o.def(py::init<>());
#define SINEW_OPT(name, doc) o.def_readwrite(#name, &HopperOptions::name, doc)
  SINEW_OPT(body_mass, "M (kg)");
  SINEW_OPT(leg_mass, "m (kg), below the spring");
  SINEW_OPT(leg_com, "r1 (m): the leg's centre of mass above the foot");
  SINEW_OPT(spring_stiffness, "k (N/m)");
  SINEW_OPT(rest_length, "L0 (m), hip to foot");
  SINEW_OPT(gravity, "m/s^2");
  SINEW_OPT(height, "hop height command (m): the body's apex above its touch-down height");
  SINEW_OPT(speed, "forward speed command (m/s)");
  SINEW_OPT(pitch, "body pitch command (rad)");
  SINEW_OPT(speed_gain, "k_x (s) of x_f = xdot T_s / 2 + k_x (xdot - xdot_d)");
  SINEW_OPT(max_leg_angle, "rad from the vertical");
  SINEW_OPT(leg_kp, "flight leg-angle servo (N m / rad)");
  SINEW_OPT(leg_kd, "flight leg-angle servo (N m s / rad)");
  SINEW_OPT(attitude_kp, "stance pitch servo (N m / rad)");
  SINEW_OPT(attitude_kd, "stance pitch servo (N m s / rad)");
  SINEW_OPT(friction, "mu of the hip torque's friction limit");
  SINEW_OPT(hip_torque_max, "N m");
  SINEW_OPT(thrust_max, "N");
  SINEW_OPT(height_adaptation, "gain of the per-hop height correction");
  SINEW_OPT(max_correction, "bound of the height correction (m)");
  SINEW_OPT(min_flight, "s in the air before a contact counts as a touch-down");
  SINEW_OPT(min_compression, "m of compression before the bottom counts");
  SINEW_OPT(lift_margin, "m short of the rest length where the thrust ends");
  SINEW_OPT(stance_time, "T_s before the first stance (s); < 0: the spring-mass closed form");
#undef SINEW_OPT
  py::class_<HopperState> s(l, "HopperState", "What the hopper controller measures (world frame; the hip is the body's centre of mass).");
  s.def(py::init<>());
  for (auto [name, member] : {std::pair{"t", &HopperState::t}, {"x", &HopperState::x}, {"z", &HopperState::z},
                              {"pitch", &HopperState::pitch}, {"xdot", &HopperState::xdot}, {"zdot", &HopperState::zdot},
                              {"pitch_rate", &HopperState::pitch_rate}, {"hip", &HopperState::hip}, {"hip_rate", &HopperState::hip_rate},
                              {"leg_length", &HopperState::leg_length}, {"leg_rate", &HopperState::leg_rate}})
    s.def_readwrite(name, member);
  s.def_readwrite("contact", &HopperState::contact, "the foot's contact switch");
  py::class_<RaibertHopper>(l, "RaibertHopper",
                            "Raibert's three-part hopper controller: thrust for the hop height, foot placement "
                            "x_f = xdot T_s / 2 + k (xdot - xdot_d) for the speed, hip torque in stance for the attitude.")
      .def(py::init<const HopperOptions&>(), py::arg("options") = HopperOptions{},
           "Raises sinew.ArgumentError naming the option and its range for a bad one.")
      .def(
          "update",
          [](RaibertHopper& h, const HopperState& st) {
            const locomotion::HopperCommand u = h.update(st);
            return py::make_tuple(u.hip_torque, u.leg_force);
          },
          py::arg("state"), "One tick: returns (hip_torque N m, leg_force N).")
      .def("set_speed", &RaibertHopper::set_speed, py::arg("speed"), "Forward speed command (m/s); False when non-finite or |v| > 10.")
      .def("set_height", &RaibertHopper::set_height, py::arg("height"), "Hop height command (m); False unless in (0, 2].")
      .def("reset", &RaibertHopper::reset)
      .def_property_readonly("phase", &RaibertHopper::phase)
      .def_property_readonly("stance_time", &RaibertHopper::stance_time, "T_s the placement uses (s)")
      .def_property_readonly("foot_placement", &RaibertHopper::foot_placement, "x_f of the last flight tick (m)")
      .def_property_readonly("leg_angle_target", &RaibertHopper::leg_angle_target, "theta_d of the last flight tick (rad)")
      .def_property_readonly("thrust", &RaibertHopper::thrust, "F of the last thrust (N)")
      .def_property_readonly("height_correction", &RaibertHopper::height_correction, "c (m)")
      .def_property_readonly("touchdowns", &RaibertHopper::touchdowns)
      .def_property_readonly("options", &RaibertHopper::options);
  l.def("spring_mass_stance_time", &locomotion::spring_mass_stance_time, py::arg("mass"), py::arg("stiffness"), py::arg("gravity"),
        py::arg("touchdown_speed"), "Closed-form stance time (s) of a mass landing on a massless vertical spring.");
  l.def("hop", &hop, py::kw_only(), py::arg("speeds") = std::vector<double>{0.0, 0.5, 1.0}, py::arg("segment") = 10.0,
        py::arg("height") = 0.15, py::arg("sweep") = true, py::arg("record") = false, py::arg("out") = py::none(),
        R"doc(Raibert's planar one-legged hopper in sinew's simulator at 1 kHz, as `sinew hop` runs it.

Keyword arguments:
  speeds    forward speed commands (m/s, each in [0, 2]), one segment each
  segment   seconds per speed, in (0, 600]
  height    hop height command (m, in [0.05, 0.4]): the body's apex above its touch-down height
  sweep     also sweep 0.05..0.5 m/s for the lowest trackable speed
  record    keep the time series (every 10 ms)
  out       directory for report.html and replay.html

Returns a dict with the fields of `sinew hop --json`: stable, success, acceptance, hops, segments
(each speed_command, speed_mean, hops_to_track, tracked, hops, speed_error_max), pitch_max,
height_command, height_error, height_mean, lowest_trackable_speed (None when not swept or none
tracked), sweep, max_slip, duration, message, outputs; and hop_list (one dict per hop), series
((n, 12), columns series_columns; empty without recording).
Raises sinew.ArgumentError (a ValueError) naming the argument for bad input.)doc");
}

}  // namespace sinew::python
