// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Internal to the benchmarks: the dynamics cases shared by run_dyn_bench() and bench_dynamics (one
// source of truth for what each row times). The types, the samples and the timing protocol are the
// kinematics benchmark's (kin_cases.hpp); only plain types cross between the libraries' TUs.
#include <functional>
#include <string>
#include <vector>

#include "dyn_bench.hpp"
#include "kin_cases.hpp"

namespace sinew::bench {

/// Values of one sample, in sinew's dof order and velocity convention (not timed): tau = rnea,
/// M row-major (nv x nv), qdd = forward dynamics for tau = a; empty when the library has no call.
/// has_dof[k] = false for dofs the library does not model.
struct DynCheckValues {
  std::vector<double> tau, M, qdd, g;
  std::vector<bool> has_dof;
};

struct DynLibraryCases {
  std::vector<TimedCase> cases;
  std::function<DynCheckValues(int sample)> check;
  std::string error;  ///< why the library is not timed (empty when it is)
};

struct DynCases {
  std::string urdf_path, tip;
  bool free_flyer = false;
  int nq = 0, nv = 0;
  std::vector<TimedCase> cases;
  std::vector<std::string> notes;  ///< missing libraries and the cross-check results
};

/// Loads the model into the three libraries and draws the samples. Throws sinew::Error.
DynCases make_dyn_cases(const DynBenchOptions& options);

/// Rows in dyn_algorithms() order (ns_per_case[i] belongs to cases.cases[i]; nullopt: not measured).
std::vector<DynBenchRow> assemble_dyn_rows(const DynCases& cases, const std::vector<std::optional<double>>& ns_per_case);

// ---- per-library builders (one translation unit each) ---------------------------------------
/// In the KDL static library, compiled without -march=native. Gravity (0, 0, -9.81) in the chain base.
__attribute__((visibility("default"))) DynLibraryCases make_kdl_dyn_cases(const KdlSetup& setup);
/// MuJoCo (setup.ee_joint and ee_offset are not used).
DynLibraryCases make_mujoco_dyn_cases(const MujocoSetup& setup);

}  // namespace sinew::bench
