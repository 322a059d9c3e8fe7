// SPDX-License-Identifier: BSD-3-Clause
// Kinematics benchmark: model preparation, the timing protocol and the rows (see kin_bench.hpp and
// the protocol of bench/README.md).
#include "kin_bench.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "kin_cases.hpp"
#include "kin_sinew.hpp"
#include "sinew/error.hpp"
#include "sinew/model/configuration.hpp"
#include "sinew/model/urdf.hpp"

namespace sinew::bench {
namespace {

constexpr int kSamples = kKinSamples;
constexpr std::uint64_t kSeed = 12345;

// The requested frame, the model's standard end effector, or the last frame of the longest chain.
int choose_ee(const Model& model, const std::string& requested) {
  if (!requested.empty()) return model.frame_id(requested);
  for (const char* name : {"ee_link", "panda_hand", "FL_FOOT", "left_sole_link"})
    if (const int f = model.find_frame(name); f >= 0) return f;
  int deepest = 0;
  std::size_t depth = 0;
  for (int i = 1; i < model.njoints(); ++i)
    if (model.supports[i].size() > depth) depth = model.supports[i].size(), deepest = i;
  int frame = 0;
  for (int f = 0; f < model.nframes(); ++f)
    if (model.frames[f].parent_joint == deepest) frame = f;
  return frame;
}

// max |a - b| / max(1, max |b|) over the columns flagged in has_dof (rows per column: `rows`).
double rel_diff(const std::vector<double>& a, const std::vector<double>& b, const std::vector<bool>& has_dof,
                int rows) {
  if (a.empty() || b.empty() || a.size() != b.size()) return std::numeric_limits<double>::quiet_NaN();
  double err = 0, scale = 1;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!has_dof.empty() && !has_dof[i / rows]) continue;
    err = std::max(err, std::abs(a[i] - b[i]));
    scale = std::max(scale, std::abs(b[i]));
  }
  return err / scale;
}

// The factor c minimising |c a - b| over the flagged columns (1 when a is zero).
double best_scale(const std::vector<double>& a, const std::vector<double>& b, const std::vector<bool>& has_dof, int rows) {
  double ab = 0, aa = 0;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
    if (!has_dof.empty() && !has_dof[i / rows]) continue;
    ab += a[i] * b[i], aa += a[i] * a[i];
  }
  return aa > 0 ? ab / aa : 1.0;
}

std::string format_check(const char* what, double ee, double J, double Jcom, double com_scale) {
  char buf[400];
  std::snprintf(buf, sizeof buf, "check %s vs sinew (5 samples, max rel. error): EE position %.1e, EE Jacobian %.1e",
                what, ee, J);
  std::string s = buf;
  if (!std::isnan(Jcom)) {
    if (std::abs(com_scale - 1.0) > 1e-9)
      std::snprintf(buf, sizeof buf, ", CoM Jacobian %.1e after scaling sinew's by %.6f (total-mass convention: "
                    "sinew counts bodies fixed to the world, MuJoCo does not)", Jcom, com_scale);
    else
      std::snprintf(buf, sizeof buf, ", CoM Jacobian %.1e", Jcom);
    s += buf;
  }
  if (ee > 1e-9 || J > 1e-9 || (!std::isnan(Jcom) && Jcom > 1e-6)) s += "  <-- MISMATCH";
  return s;
}

void cross_check(KinCases& out, const LibraryCases& sinew, const LibraryCases& other, const char* name) {
  if (!other.check) return;
  double ee = 0, J = 0, Jcom = 0, scale = 1;
  bool has_com = false;
  for (int k = 0; k < 5; ++k) {
    const CheckValues s = sinew.check(k), o = other.check(k);
    ee = std::max(ee, rel_diff({s.ee_position.begin(), s.ee_position.end()},
                               {o.ee_position.begin(), o.ee_position.end()}, {}, 3));
    J = std::max(J, rel_diff(s.J, o.J, o.has_dof, 6));
    if (!o.Jcom.empty()) {
      has_com = true;
      // A constant factor is a convention (which bodies the total mass counts), not an error.
      scale = best_scale(s.Jcom, o.Jcom, o.has_dof, 3);
      if (std::abs(scale - 1.0) < 1e-12) scale = 1.0;
      std::vector<double> scaled = s.Jcom;
      for (double& x : scaled) x *= scale;
      Jcom = std::max(Jcom, rel_diff(scaled, o.Jcom, o.has_dof, 3));
    }
  }
  out.notes.push_back(format_check(name, ee, J, has_com ? Jcom : std::numeric_limits<double>::quiet_NaN(), scale));
}

}  // namespace

// 1000 samples from one splitmix64 stream (seed 12345): q by random_configuration, then v and a
// uniform in [-1, 1], sample after sample.
std::shared_ptr<Samples> draw_samples(const Model& model) {
  auto s = std::make_shared<Samples>();
  s->nq = model.nq, s->nv = model.nv, s->count = kSamples;
  s->q.resize(std::size_t(kSamples) * model.nq);
  s->v.resize(std::size_t(kSamples) * model.nv);
  s->a.resize(std::size_t(kSamples) * model.nv);
  std::uint64_t seed = kSeed;
  VectorX q(model.nq);
  for (int k = 0; k < kSamples; ++k) {
    random_configuration(model, seed, q);
    std::copy(q.data(), q.data() + model.nq, s->q.begin() + std::ptrdiff_t(k) * model.nq);
    for (int i = 0; i < model.nv; ++i) s->v[std::size_t(k) * model.nv + i] = 2.0 * uniform01(seed) - 1.0;
    for (int i = 0; i < model.nv; ++i) s->a[std::size_t(k) * model.nv + i] = 2.0 * uniform01(seed) - 1.0;
  }
  return s;
}

KinCases make_kin_cases(const KinBenchOptions& options) {
  if (!(options.seconds_per_case > 0) || !std::isfinite(options.seconds_per_case))
    throw ArgumentError("run_kin_bench: seconds_per_case must be a positive number of seconds");
  UrdfOptions uo;
  uo.free_flyer = options.free_flyer;
  auto model = std::make_shared<const Model>(load_urdf(options.urdf_path, uo));
  const int ee = choose_ee(*model, options.frame);
  const Frame& frame = model->frames[ee];
  auto samples = draw_samples(*model);

  KinCases out;
  out.urdf_path = options.urdf_path;
  out.ee_frame = frame.name;
  out.free_flyer = options.free_flyer;
  out.nq = model->nq, out.nv = model->nv;

  std::vector<JointInfo> joints;
  for (int i = 1; i < model->njoints(); ++i) {
    const JointModel& j = model->joints[i];
    joints.push_back({j.name, j.idx_q, j.nq, j.idx_v, j.nv, j.type == JointType::FreeFlyer});
  }

  LibraryCases sinew_cases = make_sinew_cases(model, ee, samples);
  {  // sinew's two frame-Jacobian routines must agree
    double d = 0;
    for (int k = 0; k < 5; ++k) {
      const CheckValues c = sinew_cases.check(k);
      d = std::max(d, rel_diff(c.J_chain, c.J, {}, 6));
    }
    char buf[160];
    std::snprintf(buf, sizeof buf, "check sinew compute_frame_jacobian vs compute_joint_jacobians+frame_jacobian: %.1e%s",
                  d, d > 1e-12 ? "  <-- MISMATCH" : "");
    out.notes.push_back(buf);
  }

  LibraryCases kdl_cases;
  if (options.free_flyer) {
    kdl_cases.error = "KDL: not timed (no free-flyer joint in KDL)";
  } else if (frame.type != FrameType::Body) {
    kdl_cases.error = "KDL: not timed (EE frame " + frame.name + " is not a link)";
  } else {
    kdl_cases = make_kdl_cases({options.urdf_path, "", frame.name, joints, samples});
  }

  MujocoSetup ms;
  ms.urdf_path = options.urdf_path;
  ms.free_flyer = options.free_flyer;
  ms.joints = joints;
  ms.ee_joint = frame.parent_joint > 0 ? model->joints[frame.parent_joint].name : "";
  for (int r = 0; r < 3; ++r) ms.ee_offset[r] = frame.placement.translation[r];
  ms.samples = samples;
  LibraryCases mujoco_cases = make_mujoco_cases(ms);

  for (const LibraryCases* lib : {&kdl_cases, &mujoco_cases})
    if (!lib->error.empty()) out.notes.push_back(lib->error);
  cross_check(out, sinew_cases, kdl_cases, "KDL");
  cross_check(out, sinew_cases, mujoco_cases, "MuJoCo");

  for (LibraryCases* lib : {&sinew_cases, &kdl_cases, &mujoco_cases})
    for (TimedCase& c : lib->cases) out.cases.push_back(std::move(c));
  return out;
}

double time_case_ns(const TimedCase& c, int sample_count, double seconds) {
  using clock = std::chrono::steady_clock;
  const auto since = [](clock::time_point t0) { return std::chrono::duration<double>(clock::now() - t0).count(); };
  // Warm-up: at least 50 ms and two full passes over the samples.
  const std::size_t pass = static_cast<std::size_t>(std::max(sample_count, 1));
  std::size_t calls = 0;
  const auto t0 = clock::now();
  double elapsed = 0;
  while (calls < 2 * pass || elapsed < 0.05) {
    c.run(pass);
    calls += pass;
    elapsed = since(t0);
  }
  // Calls per repeat: about 1 ms, at least 20.
  constexpr double kRepeat = 1e-3;
  std::size_t n = std::max<std::size_t>(20, static_cast<std::size_t>(kRepeat * calls / elapsed));
  const auto t1 = clock::now();
  c.run(n);
  n = std::max<std::size_t>(20, static_cast<std::size_t>(kRepeat * n / since(t1)));
  // Repeats: as many as fit in `seconds` (at least 11, odd), each giving ns per call; the median.
  const int repeats = std::max(11, static_cast<int>(std::lround(seconds / kRepeat))) | 1;
  std::vector<double> ns(repeats);
  for (double& x : ns) {
    const auto t = clock::now();
    c.run(n);
    x = since(t) * 1e9 / static_cast<double>(n);
  }
  std::nth_element(ns.begin(), ns.begin() + repeats / 2, ns.end());
  return ns[repeats / 2];
}

std::vector<KinBenchRow> rows_in_order(const std::vector<TimedCase>& cases, const std::vector<std::string>& algorithms,
                                       const std::vector<std::optional<double>>& ns_per_case) {
  std::vector<KinBenchRow> rows;
  for (const std::string& algorithm : algorithms) {
    KinBenchRow row{algorithm, std::numeric_limits<double>::quiet_NaN(), std::nullopt, std::nullopt};
    for (std::size_t i = 0; i < cases.size(); ++i) {
      const TimedCase& c = cases[i];
      if (c.algorithm != algorithm || i >= ns_per_case.size() || !ns_per_case[i]) continue;
      if (c.library == Library::Sinew) row.sinew_ns = *ns_per_case[i];
      if (c.library == Library::Kdl) row.kdl_ns = ns_per_case[i];
      if (c.library == Library::Mujoco) row.mujoco_ns = ns_per_case[i];
    }
    rows.push_back(row);
  }
  return rows;
}

std::vector<KinBenchRow> assemble_rows(const KinCases& cases, const std::vector<std::optional<double>>& ns_per_case) {
  return rows_in_order(cases.cases, kin_algorithms(), ns_per_case);
}

std::vector<KinBenchRow> run_kin_bench(const KinBenchOptions& options) {
  const KinCases cases = make_kin_cases(options);
  std::vector<std::optional<double>> ns;
  for (const TimedCase& c : cases.cases) ns.push_back(time_case_ns(c, kSamples, options.seconds_per_case));
  return assemble_rows(cases, ns);
}

}  // namespace sinew::bench
