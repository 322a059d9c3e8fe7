// SPDX-License-Identifier: BSD-3-Clause
// Dynamics benchmark: model preparation, cross-checks and the rows (see dyn_bench.hpp). The
// samples, the joint matching and the timing protocol are the kinematics benchmark's.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "dyn_cases.hpp"
#include "dyn_sinew.hpp"
#include "kin_sinew.hpp"
#include "sinew/error.hpp"
#include "sinew/model/urdf.hpp"

namespace sinew::bench {
namespace {

// The KDL chain tip: the requested link, the model's standard end effector, or the last link of
// the deepest joint.
std::string choose_tip(const Model& model, const std::string& requested) {
  if (!requested.empty()) return model.frames[model.frame_id(requested)].name;
  for (const char* name : {"ee_link", "panda_hand", "FL_FOOT", "left_sole_link"})
    if (const int f = model.find_frame(name); f >= 0 && model.frames[f].type == FrameType::Body) return name;
  int deepest = 0;
  std::size_t depth = 0;
  for (int i = 1; i < model.njoints(); ++i)
    if (model.supports[i].size() > depth) depth = model.supports[i].size(), deepest = i;
  std::string tip;
  for (const Frame& f : model.frames)
    if (f.parent_joint == deepest && f.type == FrameType::Body) tip = f.name;
  return tip;
}

// max |a - b| / max |b| over the entries whose rows and columns are flagged (cols 0: vectors).
double rel_diff(const std::vector<double>& a, const std::vector<double>& b, const std::vector<bool>& has_dof, int n,
                bool matrix) {
  if (a.empty() || b.empty()) return std::numeric_limits<double>::quiet_NaN();
  if (a.size() != b.size()) return std::numeric_limits<double>::infinity();
  double err = 0, scale = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::size_t r = matrix ? i / n : i, c = matrix ? i % n : i;
    if (!has_dof[r] || !has_dof[c]) continue;
    err = std::max(err, std::abs(a[i] - b[i]));
    scale = std::max(scale, std::abs(b[i]));
  }
  return err / (scale > 0 ? scale : 1.0);
}

void cross_check(DynCases& out, const DynLibraryCases& sinew, const DynLibraryCases& other, const char* name,
                 double limit, const char* why) {
  if (!other.check) return;
  double e[4] = {0, 0, 0, 0};
  for (int k = 0; k < 5; ++k) {
    const DynCheckValues s = sinew.check(k), o = other.check(k);
    e[0] = std::max(e[0], rel_diff(s.tau, o.tau, o.has_dof, out.nv, false));
    e[1] = std::max(e[1], rel_diff(s.M, o.M, o.has_dof, out.nv, true));
    e[2] = std::max(e[2], rel_diff(s.qdd, o.qdd, o.has_dof, out.nv, false));
    if (!o.g.empty()) e[3] = std::max(e[3], rel_diff(s.g, o.g, o.has_dof, out.nv, false));
  }
  char buf[400];
  std::snprintf(buf, sizeof buf, "check %s vs sinew (5 samples, max rel. error): tau %.1e, M %.1e, qdd %.1e", name, e[0],
                e[1], e[2]);
  std::string s = buf;
  if (e[3] > 0) {
    std::snprintf(buf, sizeof buf, ", g %.1e", e[3]);
    s += buf;
  }
  // qdd = M^-1 (tau - h) amplifies a model difference by the conditioning of M: 100x the limit
  const double worst = std::max({e[0], e[1], e[3]});
  if (!(worst <= limit) || !(e[2] <= 100 * limit)) s += "  <-- MISMATCH";
  if (why && std::max(worst, e[2]) > 1e-9) s += why;
  out.notes.push_back(s);
}

}  // namespace

const std::vector<std::string>& dyn_algorithms() {
  static const std::vector<std::string> names = {"rnea",       "nle",           "gravity",        "crba",
                                                 "cholesky_solve", "minverse", "aba",     "centroidal",
                                                 "rnea_derivatives", "aba_derivatives"};
  return names;
}

DynCases make_dyn_cases(const DynBenchOptions& options) {
  if (!(options.seconds_per_case > 0) || !std::isfinite(options.seconds_per_case))
    throw ArgumentError("run_dyn_bench: seconds_per_case must be a positive number of seconds");
  UrdfOptions uo;
  uo.free_flyer = options.free_flyer;
  auto model = std::make_shared<const Model>(load_urdf(options.urdf_path, uo));
  auto samples = draw_samples(*model);

  DynCases out;
  out.urdf_path = options.urdf_path;
  out.free_flyer = options.free_flyer;
  out.nq = model->nq, out.nv = model->nv;
  out.tip = choose_tip(*model, options.tip);

  std::vector<JointInfo> joints;
  for (int i = 1; i < model->njoints(); ++i) {
    const JointModel& j = model->joints[i];
    joints.push_back({j.name, j.idx_q, j.nq, j.idx_v, j.nv, j.type == JointType::FreeFlyer});
  }

  DynLibraryCases sinew_cases = make_sinew_dyn_cases(model, samples);

  DynLibraryCases kdl_cases;
  if (options.free_flyer) {
    kdl_cases.error = "KDL: not timed (no free-flyer joint in KDL)";
  } else if (out.tip.empty()) {
    kdl_cases.error = "KDL: not timed (no link to end a chain at)";
  } else {
    // KDL's chain solvers model the chain only: time them when the chain is the whole robot
    const int tip_joint = model->frames[model->frame_id(out.tip)].parent_joint;
    const std::size_t chain_dofs = tip_joint > 0 ? model->supports[tip_joint].size() : 0;
    if (static_cast<int>(chain_dofs) != model->nv)
      kdl_cases.error = "KDL: not timed (the chain to " + out.tip + " has " + std::to_string(chain_dofs) + " of the " +
                        std::to_string(model->nv) + " dofs; a KDL chain would model a smaller robot)";
    else
      kdl_cases = make_kdl_dyn_cases({options.urdf_path, "", out.tip, joints, samples});
  }

  MujocoSetup ms;
  ms.urdf_path = options.urdf_path;
  ms.free_flyer = options.free_flyer;
  ms.joints = joints;
  ms.samples = samples;
  DynLibraryCases mujoco_cases = make_mujoco_dyn_cases(ms);

  for (const DynLibraryCases* lib : {&kdl_cases, &mujoco_cases})
    if (!lib->error.empty()) out.notes.push_back(lib->error);
  cross_check(out, sinew_cases, kdl_cases, "KDL", 1e-9, nullptr);
  cross_check(out, sinew_cases, mujoco_cases, "MuJoCo", 1e-4,
              " (MuJoCo keeps body inertias in principal axes: panda and talos differ from the URDF by up to "
              "3e-5 (talos: balanceinertia on one gripper link), which M^-1 amplifies in qdd; with MuJoCo's inertias "
              "tests/oracle/test_mujoco_dynamics.cpp agrees to 5e-15)");

  for (DynLibraryCases* lib : {&sinew_cases, &kdl_cases, &mujoco_cases})
    for (TimedCase& c : lib->cases) out.cases.push_back(std::move(c));
  return out;
}

std::vector<DynBenchRow> assemble_dyn_rows(const DynCases& cases, const std::vector<std::optional<double>>& ns_per_case) {
  return rows_in_order(cases.cases, dyn_algorithms(), ns_per_case);
}

std::vector<DynBenchRow> run_dyn_bench(const DynBenchOptions& options) {
  const DynCases cases = make_dyn_cases(options);
  std::vector<std::optional<double>> ns;
  for (const TimedCase& c : cases.cases) ns.push_back(time_case_ns(c, kKinSamples, options.seconds_per_case));
  return assemble_dyn_rows(cases, ns);
}

}  // namespace sinew::bench
