// SPDX-License-Identifier: BSD-3-Clause
// What `sinew wbc --out DIR` leaves behind: the HTML report (CoM and its reference, ZMP and its
// margin in the support polygon, an x-y chart of the CoM and ZMP paths over the soles and their
// support polygon, sole normal forces, torques, tick time, the verdict) and the 3-D
// replay with an arrow along each sole's contact force, its length proportional to the force
// (tools/wbc_scenarios.hpp).
#include <filesystem>

#include "sinew/error.hpp"
#include "sinew/kinematics/forward.hpp"
#include "sinew/report/replay.hpp"
#include "sinew/report/report.hpp"
#include "tools/biped_scene.hpp"
#include "tools/wbc_scenarios.hpp"

namespace sinew::tools {
namespace {
namespace fs = std::filesystem;

void write_report(const WbcScenarioConfig& c, const WbcScenarioResult& r, const std::string& path) {
  report::Report rep("sinew wbc " + c.scenario + " (" + (r.success ? "success" : "failure") + ")");
  const std::size_t n = r.samples.size();
  std::vector<double> t(n);
  MatrixX com(static_cast<Eigen::Index>(n), 6), zmp(static_cast<Eigen::Index>(n), 3), fz(static_cast<Eigen::Index>(n), 2),
      tick(static_cast<Eigen::Index>(n), 1);
  const Eigen::Index na = n ? static_cast<Eigen::Index>(r.samples[0].tau.size()) : 0;
  MatrixX tau(static_cast<Eigen::Index>(n), na);
  for (std::size_t i = 0; i < n; ++i) {
    const WbcSample& s = r.samples[i];
    const auto k = static_cast<Eigen::Index>(i);
    t[i] = s.t;
    com.row(k) << 1e3 * s.com.transpose(), 1e3 * s.com_ref.transpose();
    zmp.row(k) << 1e3 * s.zmp.x(), 1e3 * s.zmp.y(), 1e3 * s.zmp_margin;
    fz.row(k) << s.fz[0], s.fz[1];
    tick(k, 0) = s.tick_us;
    for (Eigen::Index j = 0; j < na; ++j) tau(k, j) = s.tau[static_cast<std::size_t>(j)];
  }
  rep.add_plot("Centre of mass and its reference (world)", "mm", {"x", "y", "z", "x ref", "y ref", "z ref"}, t, com);
  rep.add_plot("ZMP (measured centre of pressure) and its margin inside the support polygon", "mm",
               {"x", "y", "margin"}, t, zmp);
  {  // x-y: the soles and their support polygon at the start, the CoM and ZMP paths
    report::XYPlot& xy = rep.add_xy_plot("CoM, ZMP and support polygon (x-y, world; the soles at the start)", "mm");
    std::vector<Eigen::Vector2d> corners;
    if (!r.q.empty()) {
      Data d(r.model);
      forward_kinematics(r.model, d, r.q.front());
      for (int k = 0; k < 2; ++k) {
        const SE3 M = update_frame_placement(r.model, d, r.sole_frames[k]);
        std::vector<double> x, y;
        for (const auto& [sx, sy] : {std::pair{1, 1}, {-1, 1}, {-1, -1}, {1, -1}}) {
          const Vector3 p = M.act(Vector3(sx * r.sole_half[k].x(), sy * r.sole_half[k].y(), 0.0));
          x.push_back(1e3 * p.x()), y.push_back(1e3 * p.y());
          corners.emplace_back(p.x(), p.y());
        }
        xy.add_curve(r.foot_names[k], x, y, true);
      }
      // their convex hull (gift wrapping over the eight corners)
      std::vector<double> hx, hy;
      std::size_t start = 0;
      for (std::size_t i = 1; i < corners.size(); ++i)
        if (corners[i].x() < corners[start].x()) start = i;
      std::size_t cur = start;
      do {
        hx.push_back(1e3 * corners[cur].x()), hy.push_back(1e3 * corners[cur].y());
        std::size_t next = (cur + 1) % corners.size();
        for (std::size_t i = 0; i < corners.size(); ++i) {
          const Eigen::Vector2d a = corners[next] - corners[cur], b = corners[i] - corners[cur];
          if (a.x() * b.y() - a.y() * b.x() < 0) next = i;  // i is right of cur -> next: wrap counter-clockwise
        }
        cur = next;
      } while (cur != start && hx.size() <= corners.size());
      xy.add_curve("support polygon (both soles)", hx, hy, true);
    }
    std::vector<double> cx, cy, zx, zy;
    for (const WbcSample& s : r.samples) {
      cx.push_back(1e3 * s.com.x()), cy.push_back(1e3 * s.com.y());
      if (s.zmp_valid) zx.push_back(1e3 * s.zmp.x()), zy.push_back(1e3 * s.zmp.y());
    }
    xy.add_curve("CoM", cx, cy);
    xy.add_curve("ZMP", zx, zy);
  }
  rep.add_plot("Sole normal forces (controller)", "N", {r.foot_names[0], r.foot_names[1]}, t, fz);
  std::vector<std::string> names(r.joint_names.begin() + 1, r.joint_names.end());  // after the free flyer
  names.resize(static_cast<std::size_t>(na));
  rep.add_plot("Joint torques", "Nm", names, t, tau);
  if (!r.task_names.empty()) {  // tasks added after the first sample (none today) would be missing
    const auto nt = static_cast<Eigen::Index>(r.task_names.size());
    MatrixX err = MatrixX::Zero(static_cast<Eigen::Index>(n), nt);
    for (std::size_t i = 0; i < n; ++i)
      for (Eigen::Index j = 0; j < nt && j < static_cast<Eigen::Index>(r.samples[i].task_error.size()); ++j)
        err(static_cast<Eigen::Index>(i), j) = r.samples[i].task_error[static_cast<std::size_t>(j)];
    rep.add_plot("Task errors |A x - a_des| (acceleration level; a box task: its violation)", "m/s^2, rad/s^2",
                 r.task_names, t, err);
  }
  rep.add_plot("Controller tick", "us", {"tick"}, t, tick);
  rep.add_summary("result", (r.success ? "success: " : "failure: ") + r.message);
  rep.add_summary("ticks", std::to_string(r.ticks));
  rep.add_summary("ticks without an optimal QP", std::to_string(r.qp_failures));
  rep.add_summary("largest foot slip", 1e3 * r.max_foot_slip, "mm");
  rep.add_summary("final CoM error", 1e3 * r.com_error_final, "mm");
  rep.add_summary("smallest ZMP margin", 1e3 * r.zmp_margin_min, "mm");
  rep.add_summary("largest torque step", r.max_dtau, "Nm");
  rep.add_summary("largest torque / its limit", 100 * r.torque_ratio_max, "%");
  rep.add_summary("soles (half-sides)", r.foot_names[0] + " " + std::to_string(r.sole_half[0].x()) + " x " +
                                            std::to_string(r.sole_half[0].y()) + " m, " + r.foot_names[1] + " " +
                                            std::to_string(r.sole_half[1].x()) + " x " + std::to_string(r.sole_half[1].y()) + " m");
  rep.add_summary("tick, median", r.tick_us_p50, "us");
  rep.add_summary("tick, p99", r.tick_us_p99, "us");
  rep.write(path);
}

// The contact-force arrows: kArrowSegments cylinders of kSegment each per foot, along the force,
// overlapping so that together they span |f| kArrowScale from the sole (up to their total length).
constexpr double kArrowScale = 0.5e-3;  // m per N
constexpr double kSegment = 0.02;       // m
constexpr int kArrowSegments = 24;      // 0.48 m: 960 N

void write_replay(const WbcScenarioConfig& c, const WbcScenarioResult& r, const std::string& path) {
  const Model& m = r.model;
  report::Replay rep("sinew wbc " + c.scenario + ": contact-force arrows 0.5 mm per N (1 m per 2000 N, up to 960 N)");
  const int first = report::add_robot(rep, m);
  rep.add_shape(report::Shape::plane(2.0, 2.0, -1, SE3(), "#cfd8dc"));
  add_collision_shapes(rep, r.geoms, first);  // see-through: the force arrows run inside the legs
  for (int i = 0; i < 2; ++i) {
    for (int k = 0; k < kArrowSegments; ++k) {
      const int b = rep.add_body((i == 0 ? "left force " : "right force ") + std::to_string(k));
      rep.add_shape(report::Shape::cylinder(0.012, kSegment, b, SE3(), "#e53935"));
    }
  }
  Data d(m);
  std::vector<SE3> poses;
  for (std::size_t i = 0; i < r.q.size(); ++i) {
    forward_kinematics(m, d, r.q[i]);
    poses.assign(d.oMi.begin(), d.oMi.end());
    for (int k = 0; k < 2; ++k) {
      const SE3 M = update_frame_placement(m, d, r.sole_frames[k]);
      const Vector3 f = r.samples[i].force[static_cast<std::size_t>(k)];
      const double len = std::min(kArrowScale * f.norm(), kSegment * kArrowSegments);
      SE3 P(Matrix3::Identity(), M.translation);
      if (len > 1e-4) P.rotation = Quaternion::FromTwoVectors(Vector3::UnitZ(), f).toRotationMatrix();
      for (int s = 0; s < kArrowSegments; ++s) {
        SE3 S = P;
        if (len < kSegment) {  // shorter than a segment: hidden below the ground
          S.translation.z() -= 1.0;
        } else {  // segment s centred at min((s + 1/2) kSegment, len - kSegment / 2) along the force
          const double at = std::min((s + 0.5) * kSegment, len - 0.5 * kSegment);
          S.translation += P.rotation.col(2) * at;
        }
        poses.push_back(S);
      }
    }
    rep.add_frame(r.samples[i].t, poses);
  }
  rep.write(path);
}

}  // namespace

std::vector<std::string> write_wbc_outputs(const WbcScenarioConfig& c, const WbcScenarioResult& r, const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error("cannot create the output directory " + dir + ": " + ec.message());
  const std::string html = (fs::path(dir) / "report.html").string(), replay = (fs::path(dir) / "replay.html").string();
  write_report(c, r, html);
  write_replay(c, r, replay);
  return {html, replay};
}

}  // namespace sinew::tools
