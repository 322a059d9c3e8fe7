// SPDX-License-Identifier: BSD-3-Clause
// What `sinew demo` leaves behind: the trajectory as CSV, the HTML report (plots with the phases
// marked, the summary) and the 3-D replay (include/tools/peg_in_hole.hpp).
#include <filesystem>
#include <sstream>
#include <fstream>

#include "tools/peg_in_hole.hpp"
#include "sinew/detail/atomic_write.hpp"
#include "sinew/error.hpp"
#include "sinew/kinematics/forward.hpp"
#include "sinew/report/replay.hpp"
#include "sinew/report/report.hpp"

namespace sinew::demo {

namespace {
namespace fs = std::filesystem;

std::vector<std::string> names(const char* prefix, int n) {
  std::vector<std::string> v;
  for (int i = 1; i <= n; ++i) v.push_back(prefix + std::to_string(i));
  return v;
}

void write_csv(const PegInHoleResult& r, const std::string& path) {
  std::ostringstream f;
  const int nv = static_cast<int>(r.q.cols());
  f << "t,phase";
  for (const auto& n : names("q", nv)) f << "," << n;
  for (const auto& n : names("tau", nv)) f << "," << n;
  f << ",tip_x,tip_y,tip_z,ref_x,ref_y,ref_z,force_x,force_y,force_z,K_lateral,K_insertion\n";
  for (Eigen::Index i = 0; i < r.q.rows(); ++i) {
    f << r.t[i] << "," << r.phases[r.phase[i]].name;
    for (const MatrixX* M : {&r.q, &r.tau, &r.tip, &r.tip_ref, &r.force, &r.stiffness})
      for (Eigen::Index j = 0; j < M->cols(); ++j) f << "," << (*M)(i, j);
    f << "\n";
  }
  detail::write_file_atomically(path, f.str());
}

void write_report(const PegInHoleConfig& c, const PegInHoleResult& r, const std::string& path) {
  report::Report rep(std::string("sinew demo: peg in hole (") + (r.success ? "success" : "failure") + ")");
  const int nv = static_cast<int>(r.q.cols());
  MatrixX tip_mm(r.tip.rows(), 6), force(r.force.rows(), 4);
  tip_mm << 1e3 * r.tip, 1e3 * r.tip_ref;
  force << r.force, r.force.rowwise().norm();
  rep.add_plot("Peg tip position against its reference", "mm", {"x", "y", "z", "x ref", "y ref", "z ref"}, r.t, tip_mm);
  rep.add_plot("Contact force on the peg (world)", "N", {"Fx", "Fy", "Fz", "|F|"}, r.t, force);
  rep.add_plot("Task stiffness", "N/m", {"lateral", "insertion axis"}, r.t, r.stiffness);
  rep.add_plot("Joint positions", "rad", names("q", nv), r.t, r.q);
  rep.add_plot("Joint torques", "Nm", names("tau", nv), r.t, r.tau);
  for (const PhaseRecord& p : r.phases) rep.add_phase(p.name, p.t_start, p.t_end);
  rep.add_summary("result", r.success ? "success: " + r.message : "failure: " + r.message);
  rep.add_summary("insertion depth", 1e3 * r.insertion_depth, "mm");
  rep.add_summary("required depth", 1e3 * c.required_depth, "mm");
  rep.add_summary("peak contact force", r.peak_force, "N");
  rep.add_summary("final contact force", r.final_force, "N");
  rep.add_summary("hole offset from the estimate", 1e3 * (r.true_hole - c.hole).head<2>().norm(), "mm");
  rep.add_summary("clearance per side", 1e3 * c.clearance, "mm");
  rep.add_summary("controller tick, median", r.tick_us_p50, "us");
  rep.add_summary("controller tick, p99", r.tick_us_p99, "us");
  rep.add_summary("real-time factor", r.real_time_factor);
  rep.add_summary("simulated time", r.sim_time, "s");
  rep.write(path);
}

void write_replay(const PegInHoleConfig& c, const PegInHoleResult& r, const std::string& path) {
  const sim::Scene scene = make_scene(c);
  const Model& m = scene.model;
  report::Replay rep("sinew demo: peg in hole");
  report::add_robot(rep, m);
  SE3 table;
  table.translation = Vector3(0.35, 0.0, -0.02);
  rep.add_shape(report::Shape::box(Vector3(0.55, 0.45, 0.02), -1, table, "#8d6e63"));
  for (const contact::Geom& g : scene.geoms)
    if (g.body == 0 && g.shape == contact::Shape::Box) rep.add_shape(report::Shape::box(g.size, -1, g.placement, "#607d8b"));
  for (const PhaseRecord& p : r.phases) rep.add_phase(p.name, p.t_start, p.t_end);
  Data d(m);
  for (Eigen::Index i = 0; i < r.q.rows(); ++i) {
    forward_kinematics(m, d, r.q.row(i).transpose());
    rep.add_frame(r.t[i], d.oMi);
  }
  rep.write(path);
}
}  // namespace

std::vector<std::string> write_peg_in_hole_outputs(const PegInHoleConfig& c, const PegInHoleResult& r, const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error("cannot create the output directory " + dir + ": " + ec.message());
  const std::string csv = (fs::path(dir) / "trajectory.csv").string(), html = (fs::path(dir) / "report.html").string(),
                    replay = (fs::path(dir) / "replay.html").string();
  write_csv(r, csv);
  write_report(c, r, html);
  write_replay(c, r, replay);
  return {csv, html, replay};
}

}  // namespace sinew::demo
