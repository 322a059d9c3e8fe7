// SPDX-License-Identifier: BSD-3-Clause
// The IK benchmark of ik_bench.hpp: sinew's LM and DLS against KDL's NR_JL and LMA on the same targets.
#include "ik_bench.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <random>
#include <stdexcept>

#include "kdl_reference.hpp"
#include "sinew/ik/analytic6r.hpp"
#include "sinew/ik/numerical.hpp"
#include "sinew/ik/race.hpp"
#include "sinew/ik/sqp.hpp"
#include "sinew/kinematics/forward.hpp"
#include "sinew/model/urdf.hpp"
#include "sinew/spatial/se3_lie.hpp"

namespace sinew::bench {
namespace {

IkSolverStats summarize(const std::string& name, const std::vector<double>& us, const std::vector<double>& err, int ok) {
  IkSolverStats s;
  s.name = name;
  s.n = static_cast<int>(us.size());
  std::vector<double> t = us;
  std::sort(t.begin(), t.end());
  for (double x : us) s.mean_us += x / static_cast<double>(us.size());
  s.median_us = t[t.size() / 2];
  s.p99_us = t[std::min(t.size() - 1, t.size() * 99 / 100)];
  s.success_rate = static_cast<double>(ok) / static_cast<double>(us.size());
  for (double e : err) s.max_error = std::max(s.max_error, e);
  return s;
}

}  // namespace

std::vector<IkSolverStats> run_ik_bench(const IkBenchOptions& o) {
  const Model model = load_urdf(o.urdf_path);
  const int base = model.frame_id(o.base), tip = model.frame_id(o.tip);
  const reference::KdlChain kdl(o.urdf_path, o.base, o.tip);
  // chain joints in KDL's order, as indices into sinew's q
  std::vector<int> idx;
  for (const std::string& name : kdl.joint_names()) idx.push_back(model.joints[model.joint_id(name)].idx_q);
  const int nj = static_cast<int>(idx.size());
  std::vector<double> lo(nj), hi(nj), kdl_lo(nj), kdl_hi(nj);
  for (int k = 0; k < nj; ++k) {
    lo[k] = model.lower_position_limit[idx[k]];
    hi[k] = model.upper_position_limit[idx[k]];
    const bool unbounded = !std::isfinite(lo[k]);
    kdl_lo[k] = unbounded ? -3.4e38 : lo[k];  // TRAC-IK's "unbounded" marker, FLT_MAX
    kdl_hi[k] = unbounded ? 3.4e38 : hi[k];
    if (unbounded) {
      lo[k] = -M_PI;
      hi[k] = M_PI;
    }
  }
  // targets
  Data data(model);
  std::mt19937_64 rng(42);
  VectorX q0 = neutral(model), mid = neutral(model);
  for (int k = 0; k < nj; ++k) mid[idx[k]] = std::isfinite(model.lower_position_limit[idx[k]]) ? 0.5 * (lo[k] + hi[k]) : 0.0;
  std::vector<SE3> goals;  // tip in the world (sinew) ...
  std::vector<std::vector<double>> goals_kdl;  // ... and in the base frame (KDL)
  for (int s = 0; s < o.n; ++s) {
    VectorX q = q0;
    for (int k = 0; k < nj; ++k) q[idx[k]] = std::uniform_real_distribution<double>(lo[k], hi[k])(rng);
    forward_kinematics(model, data, q);
    const SE3 oMb = update_frame_placement(model, data, base), oMt = update_frame_placement(model, data, tip);
    goals.push_back(oMt);
    const SE3 bMt = oMb.actInv(oMt);
    std::vector<double> p(12);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) p[3 * r + c] = bMt.rotation(r, c);
    for (int r = 0; r < 3; ++r) p[9 + r] = bMt.translation[r];
    goals_kdl.push_back(p);
  }
  // success: sinew's FK of the answer within tolerance, limits respected
  auto check = [&](const VectorX& q, int s, double& err) {
    for (int k = 0; k < model.nq; ++k)
      if (q[k] < model.lower_position_limit[k] - 1e-12 || q[k] > model.upper_position_limit[k] + 1e-12) return false;
    forward_kinematics(model, data, q);
    err = log6(goals[s].actInv(update_frame_placement(model, data, tip))).vector().cwiseAbs().maxCoeff();
    return err < o.tolerance;
  };
  using clock = std::chrono::steady_clock;
  std::vector<IkSolverStats> out;
  auto run = [&](const std::string& name, const std::function<VectorX(int)>& solve) {
    if (o.solver != "all" && o.solver != name) return;
    std::vector<double> us, errs;
    int ok = 0;
    for (int s = 0; s < o.n; ++s) {
      const auto t0 = clock::now();
      const VectorX q = solve(s);
      us.push_back(std::chrono::duration<double, std::micro>(clock::now() - t0).count());
      double e = 0;
      if (check(q, s, e)) {
        ++ok;
        errs.push_back(e);
      }
    }
    out.push_back(summarize(name, us, errs, ok));
  };
  for (IkMethod method : {IkMethod::LevenbergMarquardt, IkMethod::DampedLeastSquares}) {
    IkOptions opt;
    opt.method = method;
    opt.tolerance = o.tolerance;
    opt.time_budget = o.timeout;
    IkSolver solver(model, opt);
    solver.set_chain(base, tip);
    run(method == IkMethod::LevenbergMarquardt ? "sinew_lm" : "sinew_dls", [&](int s) {
      IkTarget t;
      t.frame = tip;
      t.pose = goals[s];
      return VectorX(solver.solve(t, mid).q);
    });
  }
  {
    SqpIkOptions opt;
    opt.tolerance = o.tolerance;
    opt.time_budget = o.timeout;
    SqpIkSolver solver(model, opt);
    solver.set_chain(base, tip);
    run("sinew_sqp", [&](int s) {
      IkTarget t;
      t.frame = tip;
      t.pose = goals[s];
      return VectorX(solver.solve(t, mid).q);
    });
  }
  for (bool threaded : {true, false}) {
    RaceOptions opt;
    opt.tolerance = o.tolerance;
    opt.time_budget = o.timeout;
    opt.threaded = threaded;
    RacingIkSolver solver(model, opt);
    solver.set_chain(base, tip);
    run(threaded ? "sinew_race" : "sinew_race_1t", [&](int s) {
      IkTarget t;
      t.frame = tip;
      t.pose = goals[s];
      return VectorX(solver.solve(t, mid).q);
    });
  }
  if (const auto arm = detect_analytic_6r(model, tip)) {  // the closest solution within limits
    Analytic6RSolutions sol;
    VectorX q = mid;
    run("sinew_analytic", [&](int s) {
      analytic_6r_ik(*arm, goals[s], mid, sol);
      q = mid;
      if (sol.count > 0) set_chain_configuration(*arm, sol.q[0], q);
      return q;
    });
  }
  std::vector<double> seed(nj), qk;
  for (int k = 0; k < nj; ++k) seed[k] = mid[idx[k]];
  auto to_sinew = [&](const std::vector<double>& qc) {
    VectorX q = q0;
    for (int k = 0; k < nj; ++k) q[idx[k]] = qc[k];
    return q;
  };
  run("kdl_nr_jl", [&](int s) {
    kdl.ik_nr_jl(kdl_lo, kdl_hi, goals_kdl[s], seed, o.tolerance, o.timeout, qk);
    return to_sinew(qk);
  });
  run("kdl_lma", [&](int s) {
    kdl.ik_lma(goals_kdl[s], seed, o.tolerance, qk);
    return to_sinew(qk);
  });
  return out;
}

}  // namespace sinew::bench
