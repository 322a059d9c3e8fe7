// SPDX-License-Identifier: BSD-3-Clause
// What `sinew trot --out DIR` leaves behind: the HTML report (velocity against the command, the
// gait diagram, the feet's sensed normal forces, the footholds and the base path in x-y, the MPC
// and WBC times; the verdict) and the 3-D replay with the footholds on the floor (tools/trot.hpp).
#include <filesystem>

#include "sinew/error.hpp"
#include "sinew/kinematics/forward.hpp"
#include "sinew/report/replay.hpp"
#include "sinew/report/report.hpp"
#include "tools/biped_scene.hpp"
#include "tools/trot.hpp"

namespace sinew::tools {
namespace {
namespace fs = std::filesystem;
const char* kLegNames[4] = {"FL", "FR", "RL", "RR"};

void write_report(const TrotResult& r, const std::string& path) {
  report::Report rep(std::string("sinew trot (") + (r.success ? "success" : "failure") + ")");
  const std::size_t n = r.samples.size();
  std::vector<double> t(n);
  const auto N = static_cast<Eigen::Index>(n);
  MatrixX vel(N, 6), gait(N, 4), force(N, 4), height(N, 1), times(N, 2);
  for (std::size_t i = 0; i < n; ++i) {
    const TrotSample& s = r.samples[i];
    const auto k = static_cast<Eigen::Index>(i);
    t[i] = s.t;
    vel.row(k) << s.velocity.x(), s.velocity.y(), s.velocity.z(), s.command.x(), s.command.y(), s.command.z();
    for (int l = 0; l < 4; ++l) {
      gait(k, l) = (3 - l) + (s.stance[static_cast<std::size_t>(l)] ? 0.8 : 0.0);
      force(k, l) = s.force[static_cast<std::size_t>(l)];
    }
    height(k, 0) = 1e3 * s.com.z();
    times.row(k) << s.mpc_us, s.wbc_us;
  }
  rep.add_plot("Base velocity (yaw frame) and the command", "m/s, rad/s", {"v_x", "v_y", "omega_z", "v_x cmd", "v_y cmd", "omega_z cmd"}, t, vel);
  rep.add_plot("Gait diagram: each leg high while in stance (FL top, RR bottom)", "leg", {"FL", "FR", "RL", "RR"}, t, gait);
  rep.add_plot("Feet: sensed normal force", "N", {"FL", "FR", "RL", "RR"}, t, force);
  rep.add_plot("Base height", "mm", {"z"}, t, height);
  rep.add_plot("MPC solve (the last one) and WBC tick", "us", {"MPC", "WBC"}, t, times);
  {
    report::XYPlot& xy = rep.add_xy_plot("Base path and footholds (x-y, world)", "mm");
    std::vector<double> bx, by;
    for (const TrotSample& s : r.samples) bx.push_back(1e3 * s.com.x()), by.push_back(1e3 * s.com.y());
    xy.add_curve("base", bx, by);
    for (int l = 0; l < 4; ++l) {  // the foothold of each stance, where it started
      std::vector<double> fx, fy;
      bool was = false;
      for (const TrotSample& s : r.samples) {
        const bool st = s.stance[static_cast<std::size_t>(l)];
        if (st && !was) fx.push_back(1e3 * s.foothold[static_cast<std::size_t>(l)].x()), fy.push_back(1e3 * s.foothold[static_cast<std::size_t>(l)].y());
        was = st;
      }
      xy.add_curve(std::string(kLegNames[l]) + " footholds", fx, fy);
    }
  }
  rep.add_summary("result", (r.success ? "success: " : "failure: ") + r.message);
  rep.add_summary("gait", r.gait);
  rep.add_summary("mean velocity", std::to_string(r.mean_velocity.x()) + ", " + std::to_string(r.mean_velocity.y()) + " m/s, " +
                                       std::to_string(r.mean_velocity.z()) + " rad/s");
  rep.add_summary("velocity error", r.velocity_error);
  rep.add_summary("distance x", r.distance.x(), "m");
  rep.add_summary("touch-downs (early, late)", std::to_string(r.touchdowns) + " (" + std::to_string(r.early_contacts) + ", " +
                                                   std::to_string(r.late_contacts) + ")");
  rep.add_summary("MPC solve, median", r.mpc_us_p50, "us");
  rep.add_summary("MPC solve, p99", r.mpc_us_p99, "us");
  rep.add_summary("MPC fallbacks", static_cast<double>(r.mpc_fallbacks));
  rep.add_summary("horizon shortened", static_cast<double>(r.horizon_shortened));
  rep.add_summary("WBC tick, median", r.wbc_us_p50, "us");
  rep.add_summary("WBC tick, p99", r.wbc_us_p99, "us");
  rep.add_summary("largest torque / its limit", 100 * r.torque_ratio_max, "%");
  rep.write(path);
}

void write_replay(const TrotResult& r, const std::string& path) {
  const Model& m = r.model;
  report::Replay rep("sinew trot: the run, with the footholds on the floor");
  const int first = report::add_robot(rep, m);
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(-0.5), hi = Eigen::Vector2d::Constant(0.5);
  for (const TrotSample& s : r.samples) lo = lo.cwiseMin(s.com.head<2>()), hi = hi.cwiseMax(s.com.head<2>());
  const Eigen::Vector2d mid = 0.5 * (lo + hi), half = 0.5 * (hi - lo) + Eigen::Vector2d::Constant(1.0);
  rep.add_shape(report::Shape::plane(half.x(), half.y(), -1, SE3(Matrix3::Identity(), Vector3(mid.x(), mid.y(), 0.0)), "#cfd8dc"));
  std::array<bool, 4> was{};
  for (const TrotSample& s : r.samples)
    for (int l = 0; l < 4; ++l) {
      const bool st = s.stance[static_cast<std::size_t>(l)];
      if (st && !was[static_cast<std::size_t>(l)]) {
        const Vector3& f = s.foothold[static_cast<std::size_t>(l)];
        rep.add_shape(report::Shape::cylinder(0.015, 0.001, -1, SE3(Matrix3::Identity(), Vector3(f.x(), f.y(), f.z() + 0.0005)),
                                              l % 3 == 0 ? "#1e88e5" : "#e53935"));
      }
      was[static_cast<std::size_t>(l)] = st;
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

std::vector<std::string> write_trot_outputs(const TrotConfig&, const TrotResult& r, const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error("cannot create the output directory " + dir + ": " + ec.message());
  const std::string html = (fs::path(dir) / "report.html").string(), replay = (fs::path(dir) / "replay.html").string();
  write_report(r, html);
  write_replay(r, replay);
  return {html, replay};
}

}  // namespace sinew::tools
