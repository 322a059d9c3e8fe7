// SPDX-License-Identifier: BSD-3-Clause
// What `sinew walk --out DIR` leaves behind: the HTML report (an x-y chart of the footprints with
// the support polygon of each stance, the CoM, DCM and ZMP paths and their references; the time
// series of the DCM, the ZMP and its margin, the CoM height, the tick time; the verdict) and the
// 3-D replay of the walk with the footprints on the floor (tools/walk.hpp).
#include <algorithm>
#include <filesystem>

#include "sinew/error.hpp"
#include "sinew/kinematics/forward.hpp"
#include "sinew/locomotion/zmp.hpp"
#include "sinew/report/replay.hpp"
#include "sinew/report/report.hpp"
#include "tools/biped_scene.hpp"
#include "tools/walk.hpp"

namespace sinew::tools {
namespace {
namespace fs = std::filesystem;
using Vector2 = Eigen::Vector2d;

// The rectangle of a sole at (x, y, yaw), in mm, closed.
void footprint(const Vector3& pose, const Vector2& half, std::vector<double>& x, std::vector<double>& y) {
  const SE3 M = locomotion::sole_placement(pose, 0.0);
  for (const auto& [sx, sy] : {std::pair{1, 1}, {-1, 1}, {-1, -1}, {1, -1}}) {
    const Vector3 p = M.act(Vector3(sx * half.x(), sy * half.y(), 0.0));
    x.push_back(1e3 * p.x()), y.push_back(1e3 * p.y());
  }
}

void write_report(const WalkResult& r, const std::string& path) {
  report::Report rep(std::string("sinew walk (") + (r.success ? "success" : "failure") + ")");
  const std::size_t n = r.samples.size();
  std::vector<double> t(n);
  const auto N = static_cast<Eigen::Index>(n);
  MatrixX dcm(N, 4), zmp(N, 6), margin(N, 1), height(N, 1), tick(N, 1);
  for (std::size_t i = 0; i < n; ++i) {
    const WalkSample& s = r.samples[i];
    const auto k = static_cast<Eigen::Index>(i);
    t[i] = s.t;
    dcm.row(k) << 1e3 * s.dcm.x(), 1e3 * s.dcm.y(), 1e3 * s.dcm_ref.x(), 1e3 * s.dcm_ref.y();
    zmp.row(k) << 1e3 * s.zmp.x(), 1e3 * s.zmp.y(), 1e3 * s.zmp_ref.x(), 1e3 * s.zmp_ref.y(), 1e3 * s.zmp_cmd.x(), 1e3 * s.zmp_cmd.y();
    margin(k, 0) = 1e3 * s.zmp_margin;
    height(k, 0) = 1e3 * s.com.z();
    tick(k, 0) = s.tick_us;
  }
  {
    report::XYPlot& xy = rep.add_xy_plot("Footprints, support polygons, CoM, DCM and ZMP (x-y, world)", "mm");
    // the stances: the start, then the support polygon of each double support
    Vector3 at[2] = {r.start_feet[0], r.start_feet[1]};
    for (int i = 0; i < 2; ++i) {
      std::vector<double> x, y;
      footprint(at[i], r.sole_half[i], x, y);
      xy.add_curve(i == 0 ? "left sole, start" : "right sole, start", x, y, true);
    }
    std::vector<double> fx, fy;  // every footstep, one curve (rectangles joined by their first corner)
    for (std::size_t k = 0; k < r.footsteps.size(); ++k) {
      const locomotion::Footstep& f = r.footsteps[k];
      std::vector<double> x, y;
      footprint(f.pose, r.sole_half[static_cast<int>(f.side)], x, y);
      x.push_back(x.front()), y.push_back(y.front());
      fx.insert(fx.end(), x.begin(), x.end()), fy.insert(fy.end(), y.begin(), y.end());
    }
    xy.add_curve("footsteps (as walked)", fx, fy);
    std::vector<double> px, py;  // the double-support polygons, joined likewise
    for (const locomotion::Footstep& f : r.footsteps) {
      at[static_cast<int>(f.side)] = f.pose;
      locomotion::SupportPolygon s;
      for (int i = 0; i < 2; ++i) s.add_sole(locomotion::sole_placement(at[i], 0.0), r.sole_half[i].x(), r.sole_half[i].y());
      s.hull();
      for (int v = 0; v <= s.size(); ++v) px.push_back(1e3 * s.vertex(v % s.size()).x()), py.push_back(1e3 * s.vertex(v % s.size()).y());
    }
    xy.add_curve("support polygons (double support)", px, py);
    std::vector<double> cx, cy, dx, dy, rx, ry, zx, zy, qx, qy;
    for (const WalkSample& s : r.samples) {
      cx.push_back(1e3 * s.com.x()), cy.push_back(1e3 * s.com.y());
      dx.push_back(1e3 * s.dcm.x()), dy.push_back(1e3 * s.dcm.y());
      rx.push_back(1e3 * s.dcm_ref.x()), ry.push_back(1e3 * s.dcm_ref.y());
      qx.push_back(1e3 * s.zmp_ref.x()), qy.push_back(1e3 * s.zmp_ref.y());
      if (s.zmp_valid) zx.push_back(1e3 * s.zmp.x()), zy.push_back(1e3 * s.zmp.y());
    }
    xy.add_curve("CoM", cx, cy);
    xy.add_curve("DCM", dx, dy);
    xy.add_curve("DCM reference", rx, ry);
    xy.add_curve("ZMP reference", qx, qy);
    xy.add_curve("ZMP (measured)", zx, zy);
  }
  rep.add_plot("DCM and its reference (world)", "mm", {"x", "y", "x ref", "y ref"}, t, dcm);
  rep.add_plot("ZMP: measured, reference and the tracker's command", "mm", {"x", "y", "x ref", "y ref", "x cmd", "y cmd"}, t, zmp);
  rep.add_plot("ZMP margin inside the soles in contact", "mm", {"margin"}, t, margin);
  rep.add_plot("CoM height", "mm", {"z"}, t, height);
  rep.add_plot("Controller tick (footsteps + DCM + WBC)", "us", {"tick"}, t, tick);
  rep.add_summary("result", (r.success ? "success: " : "failure: ") + r.message);
  rep.add_summary("steps", std::to_string(r.steps_taken) + " of " + std::to_string(r.steps_planned) + " landed, " +
                               std::to_string(r.steps_adjusted) + " adjusted");
  rep.add_summary("distance x, y", std::to_string(r.distance.x()) + ", " + std::to_string(r.distance.y()) + " m (commanded " +
                                       std::to_string(r.commanded.x()) + ", " + std::to_string(r.commanded.y()) + ")");
  rep.add_summary("yaw", r.distance.z(), "rad");
  rep.add_summary("mean speed", r.mean_speed, "m/s");
  rep.add_summary("largest foot slip in stance", 1e3 * r.max_foot_slip, "mm");
  rep.add_summary("smallest ZMP margin", 1e3 * r.zmp_margin_min, "mm");
  rep.add_summary("largest DCM error", 1e3 * r.max_dcm_error, "mm");
  rep.add_summary("largest torque / its limit", 100 * r.torque_ratio_max, "%");
  rep.add_summary("tick, median", r.tick_us_p50, "us");
  rep.add_summary("tick, p99", r.tick_us_p99, "us");
  rep.write(path);
}

void write_replay(const WalkResult& r, const std::string& path) {
  const Model& m = r.model;
  report::Replay rep("sinew walk: the footsteps as walked on the floor");
  const int first = report::add_robot(rep, m);
  // a floor under the whole walk
  Vector2 lo = Vector2::Constant(-0.5), hi = Vector2::Constant(0.5);
  for (const locomotion::Footstep& f : r.footsteps) lo = lo.cwiseMin(f.pose.head<2>()), hi = hi.cwiseMax(f.pose.head<2>());
  const Vector2 mid = 0.5 * (lo + hi), half = 0.5 * (hi - lo) + Vector2::Constant(1.0);
  rep.add_shape(report::Shape::plane(half.x(), half.y(), -1, SE3(Matrix3::Identity(), Vector3(mid.x(), mid.y(), r.ground_z)), "#cfd8dc"));
  for (const locomotion::Footstep& f : r.footsteps) {  // 1 mm thick prints on the floor
    const Vector2& h = r.sole_half[static_cast<int>(f.side)];
    SE3 P = locomotion::sole_placement(f.pose, r.ground_z + 0.0005);
    rep.add_shape(report::Shape::box(Vector3(h.x(), h.y(), 0.0005), -1, P, f.side == locomotion::Side::Left ? "#1e88e5" : "#e53935"));
  }
  add_collision_shapes(rep, r.geoms, first);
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

std::vector<std::string> write_walk_outputs(const WalkConfig&, const WalkResult& r, const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error("cannot create the output directory " + dir + ": " + ec.message());
  const std::string html = (fs::path(dir) / "report.html").string(), replay = (fs::path(dir) / "replay.html").string();
  write_report(r, html);
  write_replay(r, replay);
  return {html, replay};
}

}  // namespace sinew::tools
