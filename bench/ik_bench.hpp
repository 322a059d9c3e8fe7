// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The TRAC-IK paper's IK benchmark (Beeson and Ames 2015; protocol in bench/README.md):
// n joint vectors uniform within the limits (std::mt19937_64 seed 42, chain joint by chain joint),
// targets by FK of the tip in the base frame, solved from the middle of the limits with 1e-5 per
// pose component and a 5 ms budget; success verified by sinew's FK (log6 error below the tolerance
// in every component) and the joint limits, for sinew's solvers and KDL's NR_JL and LMA in one run.
#include <string>
#include <vector>

namespace sinew::bench {

struct IkBenchOptions {
  std::string urdf_path, base, tip;
  int n = 10000;
  double tolerance = 1e-5, timeout = 5e-3;
  std::string solver = "all";  ///< all, sinew_lm, sinew_dls, sinew_sqp, sinew_race, sinew_race_1t, sinew_analytic, kdl_nr_jl, kdl_lma
};

struct IkSolverStats {
  std::string name;
  int n = 0;
  double success_rate = 0, mean_us = 0, median_us = 0, p99_us = 0, max_error = 0;  ///< max_error over successes
};

std::vector<IkSolverStats> run_ik_bench(const IkBenchOptions& options);

}  // namespace sinew::bench
