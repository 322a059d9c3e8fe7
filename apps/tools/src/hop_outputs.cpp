// SPDX-License-Identifier: BSD-3-Clause
// What `sinew hop --out DIR` leaves behind: the HTML report (the body's path and the footholds in
// the x-z plane; the foot's ground force; the gait diagram: each stance a phase band, the contact
// switch and the controller's phase; the hop speeds and heights against their commands; pitch, leg
// length and angle, hip torque and thrust; the verdict) and the 3-D replay of the hops with the
// footholds on the floor (tools/hop.hpp).
#include <filesystem>

#include "sinew/error.hpp"
#include "sinew/kinematics/forward.hpp"
#include "sinew/report/replay.hpp"
#include "sinew/report/report.hpp"
#include "tools/biped_scene.hpp"
#include "tools/hop.hpp"

namespace sinew::tools {
namespace {
namespace fs = std::filesystem;

std::string fixed(double x, int digits = 3) {
  char b[48];
  std::snprintf(b, sizeof b, "%.*f", digits, x);
  return b;
}

void write_report(const HopConfig& c, const HopResult& r, const std::string& path) {
  report::Report rep(std::string("sinew hop (") + (r.success ? "success" : "failure") + ")");
  const std::size_t n = r.samples.size();
  const auto N = static_cast<Eigen::Index>(n);
  std::vector<double> t(n);
  MatrixX force(N, 2), gait(N, 2), speed(N, 2), pitch(N, 1), leg(N, 2), effort(N, 2);
  for (std::size_t i = 0; i < n; ++i) {
    const HopSample& s = r.samples[i];
    const auto k = static_cast<Eigen::Index>(i);
    t[i] = s.t;
    force.row(k) << s.foot_force_x, s.foot_force_z;
    gait.row(k) << (s.contact ? 1.0 : 0.0), static_cast<double>(s.phase);
    speed.row(k) << s.xdot, s.speed_command;
    pitch(k, 0) = s.pitch;
    leg.row(k) << s.leg_length, s.leg_angle;
    effort.row(k) << s.hip_torque, s.thrust;
  }
  {
    report::XYPlot& xy = rep.add_xy_plot("Body path and footholds (x-z plane, world)", "m");
    std::vector<double> bx, bz, fx, fz;
    for (const HopSample& s : r.samples) bx.push_back(s.x), bz.push_back(s.z);
    xy.add_curve("body centre of mass", bx, bz);
    for (const Hop& h : r.hop_list) {  // a 4 cm triangle on the floor at each foothold, joined
      for (const auto& [dx, dz] : {std::pair{-0.02, 0.0}, {0.0, 0.04}, {0.02, 0.0}, {-0.02, 0.0}})
        fx.push_back(h.foothold + dx), fz.push_back(dz);
    }
    xy.add_curve("footholds", fx, fz);
  }
  rep.add_plot("Ground force on the foot (world)", "N", {"x (friction)", "z (normal)"}, t, force);
  rep.add_plot("Gait diagram: contact switch and phase (0 flight, 1 compression, 2 thrust)", "", {"contact", "phase"}, t, gait);
  rep.add_plot("Forward speed: body and command", "m/s", {"body xdot", "command"}, t, speed);
  std::vector<double> th;
  MatrixX hops(static_cast<Eigen::Index>(r.hop_list.size()), 4);
  for (std::size_t i = 0; i < r.hop_list.size(); ++i) {
    const Hop& h = r.hop_list[i];
    th.push_back(h.t_touchdown);
    hops.row(static_cast<Eigen::Index>(i)) << h.speed, h.speed_command, h.height, c.height;
    rep.add_phase("stance", h.t_touchdown, h.t_liftoff);
  }
  rep.add_plot("Per-hop mean speed against the command (at each touch-down)", "m/s", {"hop speed", "command"}, th, hops.leftCols(2));
  rep.add_plot("Hop height (apex above the next touch-down height) against the command", "m", {"hop height", "command"}, th, hops.rightCols(2));
  rep.add_plot("Body pitch", "rad", {"pitch"}, t, pitch);
  rep.add_plot("Leg: length (hip to foot) and angle from the vertical", "m, rad", {"length", "angle"}, t, leg);
  rep.add_plot("Hip torque and leg thrust", "N m, N", {"hip torque", "thrust"}, t, effort);
  rep.add_summary("result", (r.success ? "success: " : "failure: ") + r.message);
  rep.add_summary("hops", std::to_string(r.hops) + (r.stable ? " (no fall)" : " (fell)"));
  for (const HopSegmentResult& s : r.segments)
    rep.add_summary("speed " + fixed(s.speed_command, 2) + " m/s",
                    "mean " + fixed(s.speed_mean) + " m/s over its last half of " + std::to_string(s.hops) + " hops, tracked from hop " +
                        std::to_string(s.hops_to_track) + (s.tracked ? "" : " (not within " + std::to_string(c.track_within) + ")"));
  rep.add_summary("largest pitch", r.pitch_max, "rad");
  rep.add_summary("hop height", "mean " + fixed(r.height_mean) + " m (command " + fixed(c.height) + "), largest error " +
                                    fixed(100 * r.height_error, 1) + " % after " + std::to_string(c.settle_hops) + " hops");
  if (c.sweep)
    rep.add_summary("lowest trackable speed", std::isfinite(r.lowest_trackable_speed) ? fixed(r.lowest_trackable_speed, 2) + " m/s" : "none swept");
  rep.add_summary("largest foot slip in a stance", 1e3 * r.max_slip, "mm");
  rep.write(path);
}

void write_replay(const HopResult& r, const std::string& path) {
  const Model& m = r.model;
  report::Replay rep("sinew hop: Raibert's hopper, the footholds on the floor");
  const int first = report::add_robot(rep, m);
  double lo = -1.0, hi = 1.0;
  for (const Hop& h : r.hop_list) lo = std::min(lo, h.foothold - 1.0), hi = std::max(hi, h.foothold + 1.0);
  rep.add_shape(report::Shape::plane(0.5 * (hi - lo), 1.0, -1, SE3(Matrix3::Identity(), Vector3(0.5 * (lo + hi), 0.0, 0.0)), "#cfd8dc"));
  for (const Hop& h : r.hop_list)  // a 1 mm thick print on the floor at each foothold
    rep.add_shape(report::Shape::box(Vector3(0.03, 0.03, 0.0005), -1, SE3(Matrix3::Identity(), Vector3(h.foothold, 0.0, 0.0005)), "#1e88e5"));
  add_collision_shapes(rep, r.geoms, first);
  for (const Hop& h : r.hop_list) rep.add_phase("stance", h.t_touchdown, h.t_liftoff);
  Data d(m);
  std::vector<SE3> poses;
  for (std::size_t i = 0; i < r.q.size(); ++i) {
    forward_kinematics(m, d, r.q[i]);
    poses.assign(d.oMi.begin(), d.oMi.end());
    rep.add_frame(r.samples[i].t, poses);
  }
  rep.write(path);
}

}  // namespace

std::vector<std::string> write_hop_outputs(const HopConfig& c, const HopResult& r, const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error("cannot create the output directory " + dir + ": " + ec.message());
  const std::string html = (fs::path(dir) / "report.html").string(), replay = (fs::path(dir) / "replay.html").string();
  write_report(c, r, html);
  write_replay(r, replay);
  return {html, replay};
}

}  // namespace sinew::tools
