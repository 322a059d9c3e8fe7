// SPDX-License-Identifier: BSD-3-Clause
// sinew.locomotion.walk: `sinew walk` from Python (apps/tools/tools/walk.hpp): a biped walking in
// the simulator through footsteps, the DCM and the whole-body controller; the verdict, the
// measures, the time series and the footsteps as walked in a dict; report.html and replay.html
// on request.
#include <cmath>
#include <cstdlib>
#include <limits>
#include <optional>
#include <regex>

#include "bindings.hpp"
#include "sinew/error.hpp"
#include "tools/robots.hpp"
#include "tools/walk.hpp"

namespace sinew::python {

namespace {

using Rows = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// speed=: one (vx, vy, wz) triple or a sequence of them, one per segment.
std::vector<Vector3> speeds(const py::object& speed) {
  py::array_t<double, py::array::c_style | py::array::forcecast> a;
  try {
    a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(speed);
  } catch (const py::error_already_set&) {
  }
  PyErr_Clear();
  const bool ok = a && ((a.ndim() == 1 && a.shape(0) == 3) || (a.ndim() == 2 && a.shape(1) == 3 && a.shape(0) >= 1));
  if (!ok) throw ArgumentError("speed must be one (vx, vy, wz) triple or a sequence of them, one per segment");
  std::vector<Vector3> v;
  const auto n = a.ndim() == 1 ? 1 : a.shape(0);
  for (py::ssize_t i = 0; i < n; ++i) v.emplace_back(a.data()[3 * i], a.data()[3 * i + 1], a.data()[3 * i + 2]);
  return v;
}

// steps=: an int or a sequence of ints, one per segment.
std::vector<int> step_counts(const py::object& steps) {
  if (py::isinstance<py::bool_>(steps)) throw ArgumentError("steps must be an int or a sequence of ints, not a bool");
  if (py::isinstance<py::int_>(steps)) return {steps.cast<int>()};
  try {
    const std::vector<int> v = steps.cast<std::vector<int>>();
    if (!v.empty()) return v;
  } catch (const py::cast_error&) {
  }
  throw ArgumentError("steps must be an int or a non-empty sequence of ints, one per segment");
}

// The messages of run_walk name the command line's options (--push-force); here they name the
// keyword arguments (push_force).
std::string keyword_names(const std::string& message) {
  static const std::regex option("--(robot|speed|steps|step-time|double-support|step-height|width|push-force|push-time|"
                                 "push-duration|push-direction|posture|left-foot|right-foot)\\b");
  std::string out;
  auto it = std::sregex_iterator(message.begin(), message.end(), option);
  std::size_t last = 0;
  for (; it != std::sregex_iterator(); ++it) {
    std::string name = (*it)[1].str();
    for (char& ch : name)
      if (ch == '-') ch = '_';
    out += message.substr(last, static_cast<std::size_t>(it->position()) - last) + name;
    last = static_cast<std::size_t>(it->position() + it->length());
  }
  return out + message.substr(last);
}

py::array_t<double> rows(const std::vector<double>& flat, std::size_t n, std::size_t cols) {
  py::array_t<double> a({static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(cols)});
  std::copy(flat.begin(), flat.end(), a.mutable_data());
  return a;
}

py::dict walk_dict(const tools::WalkResult& r) {
  py::dict d;
  d["success"] = r.success, d["fell"] = r.fell, d["message"] = r.message;
  d["steps_planned"] = r.steps_planned, d["steps_taken"] = r.steps_taken, d["steps_adjusted"] = r.steps_adjusted;
  d["early_contacts"] = r.early_contacts, d["late_contacts"] = r.late_contacts;
  d["distance"] = r.distance, d["commanded"] = r.commanded, d["mean_speed"] = r.mean_speed;
  d["max_foot_slip"] = r.max_foot_slip, d["zmp_margin_min"] = r.zmp_margin_min, d["max_dcm_error"] = r.max_dcm_error;
  d["tick_us_p50"] = r.tick_us_p50, d["tick_us_p99"] = r.tick_us_p99, d["tick_us_max"] = r.tick_us_max;
  d["ticks"] = r.ticks, d["qp_failures"] = r.qp_failures, d["torque_ratio_max"] = r.torque_ratio_max;
  d["duration"] = r.duration, d["ground_z"] = r.ground_z;
  // the footsteps as walked, and the feet they started from
  std::vector<double> steps;
  std::vector<std::string> sides;
  for (const locomotion::Footstep& f : r.footsteps) {
    steps.insert(steps.end(), {f.pose.x(), f.pose.y(), f.pose.z()});
    sides.emplace_back(locomotion::to_string(f.side));
  }
  d["footsteps"] = rows(steps, r.footsteps.size(), 3), d["footstep_sides"] = sides;
  d["start_feet"] = rows({r.start_feet[0].x(), r.start_feet[0].y(), r.start_feet[0].z(), r.start_feet[1].x(), r.start_feet[1].y(),
                          r.start_feet[1].z()},
                         2, 3);
  // the time series (every 10 ms when recording; empty otherwise)
  const std::size_t n = r.samples.size();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> t, com, dcm, dcm_ref, zmp, zmp_ref, zmp_cmd, margin, tick;
  std::vector<double> contact;
  for (const tools::WalkSample& s : r.samples) {
    t.push_back(s.t);
    com.insert(com.end(), {s.com.x(), s.com.y(), s.com.z()});
    dcm.insert(dcm.end(), {s.dcm.x(), s.dcm.y()});
    dcm_ref.insert(dcm_ref.end(), {s.dcm_ref.x(), s.dcm_ref.y()});
    zmp.insert(zmp.end(), {s.zmp_valid ? s.zmp.x() : nan, s.zmp_valid ? s.zmp.y() : nan});
    zmp_ref.insert(zmp_ref.end(), {s.zmp_ref.x(), s.zmp_ref.y()});
    zmp_cmd.insert(zmp_cmd.end(), {s.zmp_cmd.x(), s.zmp_cmd.y()});
    margin.push_back(s.zmp_valid ? s.zmp_margin : nan);
    contact.insert(contact.end(), {s.contact[0] ? 1.0 : 0.0, s.contact[1] ? 1.0 : 0.0});
    tick.push_back(s.tick_us);
  }
  d["t"] = py::array_t<double>(static_cast<py::ssize_t>(n), t.data());
  d["com"] = rows(com, n, 3), d["dcm"] = rows(dcm, n, 2), d["dcm_ref"] = rows(dcm_ref, n, 2);
  d["zmp"] = rows(zmp, n, 2), d["zmp_ref"] = rows(zmp_ref, n, 2), d["zmp_cmd"] = rows(zmp_cmd, n, 2);
  d["zmp_margin"] = py::array_t<double>(static_cast<py::ssize_t>(n), margin.data());
  d["contact"] = py::array(rows(contact, n, 2)).attr("astype")("bool");
  d["tick_us"] = py::array_t<double>(static_cast<py::ssize_t>(n), tick.data());
  return d;
}

py::dict walk(const std::string& robot, const py::object& speed, const py::object& steps, double step_time, double double_support,
              double step_height, double width, double push_force, std::optional<double> push_time, double push_duration,
              const Eigen::VectorXd& push_direction, bool step_adjustment, bool record, const py::object& out,
              const std::string& posture, const std::string& left_foot, const std::string& right_foot) {
  tools::WalkConfig c;
  const tools::BipedRobot found = tools::find_biped(robot, "robot");
  c.robot = found.path, c.srdf = found.srdf;
  c.posture = posture, c.left_foot = left_foot, c.right_foot = right_foot;
  const std::vector<Vector3> v = speeds(speed);
  const std::vector<int> k = step_counts(steps);
  if (v.size() > 1 && k.size() > 1 && v.size() != k.size())
    throw ArgumentError("speed and steps: give one of each per segment (" + std::to_string(v.size()) + " speeds, " +
                        std::to_string(k.size()) + " step counts)");
  c.segments.clear();
  for (std::size_t i = 0; i < std::max(v.size(), k.size()); ++i)
    c.segments.push_back(tools::WalkSegment{v[std::min(i, v.size() - 1)], k[std::min(i, k.size() - 1)]});
  if (!(step_time >= 0.2 && step_time <= 5.0)) throw ArgumentError("step_time must be in [0.2, 5] s, not " + std::to_string(step_time));
  if (!(double_support >= 0.0) || !(step_time - double_support >= 0.1))
    throw ArgumentError("step_time must exceed double_support by at least 0.1 s (the swing), not " + std::to_string(step_time) + " and " +
                        std::to_string(double_support));
  c.timing.single_support = step_time - double_support, c.timing.double_support = double_support;
  c.step_height = step_height;
  if (!std::isfinite(width)) throw ArgumentError("width must be a finite distance (m), or -1 for the start stance's");
  c.width = width;  // < 0: the start stance's
  c.push_force = push_force, c.push_duration = push_duration;
  if (push_time) {
    c.push_time = *push_time;
    if (!(c.push_time >= 0.0)) throw ArgumentError("push_time must be >= 0 s (None: the middle of step 4's single support), not " +
                                                   std::to_string(c.push_time));
  }
  if (push_direction.size() != 2 && push_direction.size() != 3)
    throw ArgumentError("push_direction must be (x, y) or (x, y, z), not " + std::to_string(push_direction.size()) + " entries");
  if (!push_direction.allFinite()) throw ArgumentError("push_direction must be finite");
  c.push_direction = Vector3(push_direction[0], push_direction[1], 0.0);
  c.step_adjustment = step_adjustment;
  const std::string dir = out.is_none() ? std::string() : py::str(out).cast<std::string>();
  c.record = record || !dir.empty();  // the pages draw the series
  tools::WalkResult r;
  try {
    py::gil_scoped_release release;
    r = tools::run_walk(c);
  } catch (const ArgumentError& e) {
    throw ArgumentError(keyword_names(e.what()));
  }
  py::dict d = walk_dict(r);
  d["robot"] = c.robot;
  d["outputs"] = dir.empty() ? std::vector<std::string>{} : tools::write_walk_outputs(c, r, dir);
  return d;
}

}  // namespace

void bind_walk(py::module_& l) {
  l.def("walk", &walk, py::kw_only(), py::arg("robot") = "talos_reduced", py::arg("speed") = py::make_tuple(0.3, 0.0, 0.0),
        py::arg("steps") = 20, py::arg("step_time") = 0.7, py::arg("double_support") = 0.1, py::arg("step_height") = 0.05,
        py::arg("width") = -1.0, py::arg("push_force") = 0.0, py::arg("push_time") = py::none(), py::arg("push_duration") = 0.1,
        py::arg("push_direction") = Eigen::VectorXd(Eigen::Vector2d(0.0, 1.0)), py::arg("step_adjustment") = true,
        py::arg("record") = true, py::arg("out") = py::none(), py::arg("posture") = "", py::arg("left_foot") = "",
        py::arg("right_foot") = "",
        R"doc(A biped walking in sinew's simulator at 1 kHz, as `sinew walk` runs it: velocity command ->
footsteps -> walking pattern and DCM reference -> DCM tracking with ZMP limits and step adjustment ->
whole-body controller -> joint torques -> contact physics.

Keyword arguments:
  robot           bundled robot name (talos_reduced), URDF path (an SRDF beside it gives the start
                  posture), MJCF .xml path, or mujoco-humanoid
  speed           (vx, vy, wz) in m/s, m/s, rad/s in the walking frame, or a sequence of such
                  triples, one per segment
  steps           steps of each segment: an int, or a sequence (one per segment; a single speed or
                  step count is repeated over the segments of the other)
  step_time       single + double support (s); double_support: the double support (s)
  step_height     swing apex (m); width: distance between the soles (m), -1 for the start stance's
  push_force      push on the base (N, world force at the base origin; 0: none), from push_time
                  (s; None: the middle of step 4's single support) for push_duration (s) along
                  push_direction (x, y; a z entry is ignored)
  step_adjustment move the footsteps when the DCM needs it (False: keep the planned ones)
  record          keep the time series (every 10 ms)
  out             directory for report.html and replay.html (records whatever `record` says)
  posture, left_foot, right_foot   start posture (SRDF group_state or MJCF keyframe) and sole
                  frames (URDF) or foot bodies (MJCF); empty: the defaults

Returns a dict: success, fell, message, steps_planned, steps_taken, steps_adjusted, early_contacts,
late_contacts, distance and commanded ((x, y, yaw) of the feet's middle, final minus start, walked
and planned), mean_speed, max_foot_slip, zmp_margin_min, max_dcm_error, tick_us_p50, tick_us_p99,
tick_us_max (the controller's tick: footsteps + DCM + WBC), ticks, qp_failures, torque_ratio_max,
duration, ground_z, robot (the file walked); footsteps ((n, 3) x, y, yaw as walked, after any
adjustment), footstep_sides ('left' / 'right'), start_feet ((2, 3), left then right); the time
series, empty without recording: t (n,), com (n, 3), dcm, dcm_ref, zmp (measured, NaN while the
soles carry under a fifth of the weight), zmp_ref, zmp_cmd (n, 2), zmp_margin (n,), contact (n, 2
bool, the controller's left and right contacts), tick_us (n,); outputs (the pages written).
Sample k's com and dcm are those of the state its tick started from; t[k] is that tick's end.

Raises sinew.ArgumentError (a ValueError) naming the argument for bad input or a plan out of the
footstep limits; sinew.Error for a robot without the feet it needs.)doc");
}

}  // namespace sinew::python
