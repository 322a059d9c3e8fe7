// SPDX-License-Identifier: BSD-3-Clause
// What `sinew wbc --out DIR` leaves behind: the HTML report (CoM and its reference, ZMP and its
// margin in the support polygon, sole normal forces, torques, tick time, the verdict) and the 3-D
// replay with an arrow along each sole's contact force, of fixed length (tools/wbc_scenarios.hpp).
#include <filesystem>

#include "sinew/error.hpp"
#include "sinew/kinematics/forward.hpp"
#include "sinew/model/urdf.hpp"
#include "sinew/report/replay.hpp"
#include "sinew/report/report.hpp"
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
  rep.add_plot("Sole normal forces (controller)", "N", {c.left_foot, c.right_foot}, t, fz);
  std::vector<std::string> names(r.joint_names.begin() + 1, r.joint_names.end());  // after the free flyer
  names.resize(static_cast<std::size_t>(na));
  rep.add_plot("Joint torques", "Nm", names, t, tau);
  rep.add_plot("Controller tick", "us", {"tick"}, t, tick);
  rep.add_summary("result", (r.success ? "success: " : "failure: ") + r.message);
  rep.add_summary("ticks", std::to_string(r.ticks));
  rep.add_summary("ticks without an optimal QP", std::to_string(r.qp_failures));
  rep.add_summary("largest foot slip", 1e3 * r.max_foot_slip, "mm");
  rep.add_summary("final CoM error", 1e3 * r.com_error_final, "mm");
  rep.add_summary("smallest ZMP margin", 1e3 * r.zmp_margin_min, "mm");
  rep.add_summary("largest torque step", r.max_dtau, "Nm");
  rep.add_summary("tick, median", r.tick_us_p50, "us");
  rep.add_summary("tick, p99", r.tick_us_p99, "us");
  rep.write(path);
}

void write_replay(const WbcScenarioConfig& c, const WbcScenarioResult& r, const std::string& path) {
  UrdfOptions uo;
  uo.free_flyer = true;
  const Model m = load_urdf(c.urdf, uo);
  report::Replay rep("sinew wbc " + c.scenario);
  const int first = report::add_robot(rep, m);
  rep.add_shape(report::Shape::plane(2.0, 2.0, -1, SE3(), "#cfd8dc"));
  const int frames[2] = {m.frame_id(c.left_foot), m.frame_id(c.right_foot)};
  int arrows[2];
  for (int i = 0; i < 2; ++i) {
    rep.add_shape(report::Shape::box(Vector3(c.sole_half_x, c.sole_half_y, 0.005), first + m.frames[static_cast<std::size_t>(frames[i])].parent_joint,
                                     m.frames[static_cast<std::size_t>(frames[i])].placement * SE3(Matrix3::Identity(), Vector3(0, 0, 0.005)),
                                     "#455a64"));
    arrows[i] = rep.add_body(i == 0 ? "left force" : "right force");
    // 0.3 m along the body's z; its pose turns it along the force
    rep.add_shape(report::Shape::cylinder(0.008, 0.3, arrows[i], SE3(Matrix3::Identity(), Vector3(0, 0, 0.15)), "#e53935"));
  }
  Data d(m);
  std::vector<SE3> poses;
  for (std::size_t i = 0; i < r.q.size(); ++i) {
    forward_kinematics(m, d, r.q[i]);
    poses.assign(d.oMi.begin(), d.oMi.end());
    for (int k = 0; k < 2; ++k) {
      const SE3 M = update_frame_placement(m, d, frames[k]);
      const Vector3 f = r.samples[i].force[static_cast<std::size_t>(k)];
      SE3 P(Matrix3::Identity(), M.translation);
      if (f.norm() > 1.0) P.rotation = Quaternion::FromTwoVectors(Vector3::UnitZ(), f).toRotationMatrix();
      else P.translation.z() -= 1.0;  // below the ground when the sole carries nothing
      poses.push_back(P);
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
