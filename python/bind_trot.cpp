// SPDX-License-Identifier: BSD-3-Clause
// sinew.locomotion.trot: `sinew trot` from Python (apps/tools/tools/trot.hpp): a quadruped in the
// simulator through gait, footholds, convex MPC and whole-body control; the fields of
// `sinew trot --json` in a dict, with the time series when recording, and report.html and
// replay.html on request.
#include <cmath>
#include <cstdio>
#include <optional>
#include <regex>

#include "bindings.hpp"
#include "sinew/error.hpp"
#include "tools/robots.hpp"
#include "tools/trot.hpp"

namespace sinew::python {

namespace {

// A progress callback that raised: the run stops and the Python exception is re-raised.
struct ProgressRaised {};

// The messages of run_trot name the command line's options (--push-force); here they name the
// keyword arguments (push_force).
std::string keyword_names(const std::string& message) {
  static const std::regex option("--(robot|feet|height|foot-radius|gait|speed|duration|period|swing-height|horizon|push-force|"
                                 "push-time|push-duration|push-direction|no-mpc|no-wbc)\\b");
  std::string out;
  std::size_t last = 0;
  for (auto it = std::sregex_iterator(message.begin(), message.end(), option); it != std::sregex_iterator(); ++it) {
    std::string name = (*it)[1].str();
    for (char& ch : name)
      if (ch == '-') ch = '_';
    if (name == "no_mpc") name = "use_mpc=False";
    if (name == "no_wbc") name = "use_wbc=False";
    out += message.substr(last, static_cast<std::size_t>(it->position()) - last) + name;
    last = static_cast<std::size_t>(it->position() + it->length());
  }
  return out + message.substr(last);
}

Vector3 speed3(const py::object& s, const std::string& what) {
  try {
    const std::vector<double> v = s.cast<std::vector<double>>();
    if (v.size() == 3) return Vector3(v[0], v[1], v[2]);
    throw ArgumentError(what + " must be (vx, vy, wz): three numbers, not " + std::to_string(v.size()));
  } catch (const py::cast_error&) {
    throw ArgumentError(what + " must be (vx, vy, wz): three numbers");
  }
}

// segments=: a sequence of dicts {gait, speed, duration} (each key optional) or of
// (gait, speed, duration) tuples.
std::vector<tools::TrotSegment> segment_list(const py::object& segments) {
  std::vector<tools::TrotSegment> out;
  if (py::isinstance<py::str>(segments) || !py::isinstance<py::sequence>(segments))
    throw ArgumentError("segments must be a sequence of dicts {gait, speed, duration} or of (gait, speed, duration) tuples");
  for (const py::handle& h : segments.cast<py::sequence>()) {
    tools::TrotSegment s;
    const std::string at = "segments[" + std::to_string(out.size()) + "]";
    if (py::isinstance<py::dict>(h)) {
      const py::dict d = h.cast<py::dict>();
      for (const auto& kv : d) {
        const std::string k = py::str(kv.first).cast<std::string>();
        if (k != "gait" && k != "speed" && k != "duration") throw ArgumentError(at + ": unknown key '" + k + "' (gait, speed, duration)");
      }
      if (d.contains("gait")) s.gait = d["gait"].cast<std::string>();
      if (d.contains("speed")) s.speed = speed3(d["speed"], at + " speed");
      if (d.contains("duration")) s.duration = d["duration"].cast<double>();
    } else if (py::isinstance<py::tuple>(h) && py::len(h) == 3) {
      const py::tuple t = h.cast<py::tuple>();
      s.gait = t[0].cast<std::string>(), s.speed = speed3(t[1], at + " speed"), s.duration = t[2].cast<double>();
    } else {
      throw ArgumentError(at + " must be a dict {gait, speed, duration} or a (gait, speed, duration) tuple");
    }
    out.push_back(s);
  }
  if (out.empty()) throw ArgumentError("segments must hold at least one segment");
  return out;
}

Eigen::MatrixXd rows(const std::vector<double>& flat, std::size_t n, std::size_t cols) {
  Eigen::MatrixXd a(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(cols));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < cols; ++j) a(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = flat[i * cols + j];
  return a;
}

py::dict trot(const std::string& robot, const std::optional<std::vector<std::string>>& feet, std::optional<double> height,
              std::optional<double> foot_radius, const py::object& segments, const std::optional<std::string>& gait,
              const py::object& speed, std::optional<double> duration, double push_force, std::optional<double> push_time,
              double push_duration, const Eigen::VectorXd& push_direction, bool use_mpc, bool use_wbc, int horizon,
              std::optional<double> period, std::optional<double> swing_height, double tolerance, const py::object& out,
              const py::object& progress) {
  tools::TrotConfig c;
  c.robot = tools::find_robot(robot);
  if (feet) {
    if (feet->size() != 4) throw ArgumentError("feet: four foot frames FL, FR, RL, RR, not " + std::to_string(feet->size()));
    for (std::size_t i = 0; i < 4; ++i) c.feet[i] = (*feet)[i];
  }
  if (height) {
    if (!(*height > 0.02 && *height < 5.0)) throw ArgumentError("height must be in (0.02, 5) m, not " + std::to_string(*height));
    c.height = *height;
  }
  if (foot_radius) {
    if (!(*foot_radius >= 0.001 && *foot_radius <= 0.5)) throw ArgumentError("foot_radius must be in [0.001, 0.5] m, not " + std::to_string(*foot_radius));
    c.foot_radius = *foot_radius;
  }
  if (!segments.is_none()) {
    if (gait || !speed.is_none() || duration)
      throw ArgumentError("segments: give either segments or gait / speed / duration, not both");
    c.segments = segment_list(segments);
  } else {
    tools::TrotSegment s;
    if (gait) s.gait = *gait;
    if (!speed.is_none()) s.speed = speed3(speed, "speed");
    if (duration) s.duration = *duration;
    c.segments = {s};
  }
  c.push_force = push_force, c.push_duration = push_duration;
  if (push_time) {
    if (!(*push_time >= 0.0)) throw ArgumentError("push_time must be >= 0 s (None: the middle of the run), not " + std::to_string(*push_time));
    c.push_time = *push_time;
  }
  if (push_direction.size() != 2 && push_direction.size() != 3)
    throw ArgumentError("push_direction must be (x, y) or (x, y, z), not " + std::to_string(push_direction.size()) + " entries");
  if (!push_direction.allFinite()) throw ArgumentError("push_direction must be finite");
  c.push_direction = Vector3(push_direction[0], push_direction[1], 0.0);
  if (!use_mpc && !use_wbc) throw ArgumentError("use_mpc and use_wbc: without both nothing computes the stance forces; keep one");
  c.controller.use_mpc = use_mpc, c.controller.use_wbc = use_wbc;
  if (horizon < 2 || horizon > 40) throw ArgumentError("horizon must be in [2, 40] steps of 30 ms, not " + std::to_string(horizon));
  c.controller.mpc.horizon = horizon;
  if (period) {
    if (!(*period >= 0.1 && *period <= 5.0)) throw ArgumentError("period must be in [0.1, 5] s, not " + std::to_string(*period));
    c.period = *period;
  }
  if (swing_height) {
    if (!(*swing_height >= 0.005 && *swing_height <= 0.5))
      throw ArgumentError("swing_height must be in [0.005, 0.5] m, not " + std::to_string(*swing_height));
    c.swing_height = *swing_height;
  }
  if (!(tolerance >= 0.0 && tolerance <= 10.0)) throw ArgumentError("tolerance must be in [0, 10], not " + std::to_string(tolerance));
  c.tolerance = tolerance;
  const std::string dir = out.is_none() ? std::string() : py::str(out).cast<std::string>();
  c.record = !dir.empty();
  // progress: False, True (a bar on stderr) or a callable taking the fraction done
  const bool bar = py::isinstance<py::bool_>(progress) && progress.cast<bool>();
  const bool call = !py::isinstance<py::bool_>(progress) && !progress.is_none();
  if (call && !PyCallable_Check(progress.ptr())) throw ArgumentError("progress must be a bool or a callable taking the fraction done");
  std::function<void(double)> report;
  if (bar)
    report = [](double f) {
      const int n = static_cast<int>(f * 40);
      std::fprintf(stderr, "\r  [%.*s%*s] %3.0f %%", n, "########################################", 40 - n, "", 100 * f);
      if (f >= 1.0) std::fprintf(stderr, "\r%60s\r", "");
    };
  if (call)
    report = [&progress](double f) {
      py::gil_scoped_acquire gil;
      try {
        progress(f);
      } catch (py::error_already_set& e) {
        e.restore();  // the error indicator holds it until the run has unwound
        throw ProgressRaised{};
      }
    };
  tools::TrotResult r;
  try {
    py::gil_scoped_release release;
    r = tools::run_trot(c, report);
  } catch (const ArgumentError& e) {
    throw ArgumentError(keyword_names(e.what()));
  } catch (const ProgressRaised&) {
    throw py::error_already_set();
  }
  py::dict d;
  d["robot"] = robot, d["success"] = r.success, d["fell"] = r.fell, d["gait"] = r.gait;
  d["mean_velocity"] = r.mean_velocity, d["velocity_error"] = r.velocity_error, d["commanded"] = c.segments.back().speed;
  d["distance"] = r.distance;
  d["mpc_us_p50"] = r.mpc_us_p50, d["mpc_us_p99"] = r.mpc_us_p99, d["wbc_us_p50"] = r.wbc_us_p50, d["wbc_us_p99"] = r.wbc_us_p99;
  d["horizon_shortened"] = r.horizon_shortened, d["mpc_fallbacks"] = r.mpc_fallbacks, d["wbc_fallbacks"] = r.wbc_fallbacks;
  d["mpc_solves"] = r.mpc_solves;
  d["touchdowns"] = r.touchdowns, d["early_contacts"] = r.early_contacts, d["late_contacts"] = r.late_contacts;
  d["torque_ratio_max"] = r.torque_ratio_max, d["mass"] = r.mass, d["height"] = r.height, d["foot_radius"] = r.foot_radius;
  d["max_speed"] = r.max_speed, d["duration"] = r.duration, d["message"] = r.message;
  // the time series (every 10 ms when recording, i.e. with out=; empty otherwise)
  const std::size_t n = r.samples.size();
  std::vector<double> t, com, vel, cmd, force, foothold, mpc_us, wbc_us, stance;
  for (const tools::TrotSample& s : r.samples) {
    t.push_back(s.t), mpc_us.push_back(s.mpc_us), wbc_us.push_back(s.wbc_us);
    com.insert(com.end(), {s.com.x(), s.com.y(), s.com.z()});
    vel.insert(vel.end(), {s.velocity.x(), s.velocity.y(), s.velocity.z()});
    cmd.insert(cmd.end(), {s.command.x(), s.command.y(), s.command.z()});
    for (std::size_t i = 0; i < 4; ++i) {
      force.push_back(s.force[i]), stance.push_back(s.stance[i] ? 1.0 : 0.0);
      foothold.insert(foothold.end(), {s.foothold[i].x(), s.foothold[i].y(), s.foothold[i].z()});
    }
  }
  d["t"] = Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(t.data(), static_cast<Eigen::Index>(n)));
  d["com"] = rows(com, n, 3), d["velocity"] = rows(vel, n, 3), d["command"] = rows(cmd, n, 3);
  d["force"] = rows(force, n, 4), d["stance"] = py::array(py::cast(rows(stance, n, 4))).attr("astype")("bool");
  d["footholds"] = py::array(py::cast(rows(foothold, n, 12))).attr("reshape")(static_cast<py::ssize_t>(n), 4, 3);
  d["sample_mpc_us"] = Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(mpc_us.data(), static_cast<Eigen::Index>(n)));
  d["sample_wbc_us"] = Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(wbc_us.data(), static_cast<Eigen::Index>(n)));
  d["outputs"] = dir.empty() ? std::vector<std::string>{} : tools::write_trot_outputs(c, r, dir);
  return d;
}

}  // namespace

void bind_trot(py::module_& l) {
  l.def("trot", &trot, py::kw_only(), py::arg("robot") = "go2", py::arg("feet") = py::none(), py::arg("height") = py::none(),
        py::arg("foot_radius") = py::none(), py::arg("segments") = py::none(), py::arg("gait") = py::none(),
        py::arg("speed") = py::none(), py::arg("duration") = py::none(), py::arg("push_force") = 0.0,
        py::arg("push_time") = py::none(), py::arg("push_duration") = 0.1,
        py::arg("push_direction") = Eigen::VectorXd(Eigen::Vector2d(0.0, 1.0)), py::arg("use_mpc") = true,
        py::arg("use_wbc") = true, py::arg("horizon") = 10, py::arg("period") = py::none(), py::arg("swing_height") = py::none(),
        py::arg("tolerance") = 0.1, py::arg("out") = py::none(), py::arg("progress") = false,
        R"doc(A quadruped in sinew's simulator at 1 kHz, as `sinew trot` runs it: velocity command -> gait
scheduler -> footholds -> convex MPC -> whole-body control -> joint torques -> contact physics.
The GIL is released while it runs.

Keyword arguments:
  robot          bundled robot (go2, solo12) or a quadruped URDF path
  feet           the four foot frames FL, FR, RL, RR (None: the robot's usual names)
  height         standing base height (m, in (0.02, 5); None: 0.75 of the straight legs' length)
  foot_radius    radius of the spherical feet (m; None: the URDF's foot sphere, else 0.02)
  segments       a sequence of dicts {gait, speed, duration} (or (gait, speed, duration) tuples),
                 run one after the other (gait switches while moving); or, for one segment:
  gait           stand, trot, pace, bound, pronk or walk (None: trot)
  speed          (vx, vy, wz) in m/s, m/s, rad/s in the base's yaw frame (None: (0.5, 0, 0))
  duration       seconds (None: 10)
  push_force     push on the base (N; 0: none), from push_time (s; None: the middle of the run)
                 for push_duration (s) along push_direction (x, y; a z entry is ignored)
  use_mpc        False: the WBC alone shares the load (no MPC force reference)
  use_wbc        False: each leg applies the MPC's force or follows its swing alone
  horizon        MPC horizon, steps of 30 ms (2..40)
  period         gait period (s, 0.1..5; None: each gait's own)
  swing_height   swing apex above the ground (m; None: 0.08)
  tolerance      largest velocity error that counts as tracked (success)
  out            directory for report.html and replay.html (also records the time series)
  progress       True: a progress bar on stderr; or a callable taking the fraction done (called
                 with the GIL held; an exception it raises stops the run and is re-raised)

Returns a dict with the fields of `sinew trot --json`: robot, success, fell, gait, mean_velocity
((vx, vy, wz) over the last half of the last segment), velocity_error, commanded, distance (x, y,
yaw travelled), mpc_us_p50, mpc_us_p99, wbc_us_p50, wbc_us_p99, horizon_shortened, mpc_fallbacks,
wbc_fallbacks, touchdowns, early_contacts, late_contacts, torque_ratio_max, mass, height,
max_speed, duration, message, outputs; and mpc_solves, foot_radius, and the time series (every
10 ms with out=, empty otherwise): t (n,), com, velocity, command (n, 3), force (n, 4, sensed normal
forces), stance (n, 4 bool), footholds (n, 4, 3), sample_mpc_us, sample_wbc_us (n,).

Raises sinew.ArgumentError (a ValueError) naming the argument for bad input: an unknown gait, feet
the robot does not have, a height out of the legs' reach, a speed beyond the gait's reach, joints
too weak to stand; sinew.Error for an unknown robot.)doc");
}

}  // namespace sinew::python
