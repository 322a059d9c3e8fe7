// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Dynamics benchmark: sinew against Orocos KDL and MuJoCo in the same run, with the protocol and
// the plumbing of the kinematics benchmark (kin_bench.hpp, the protocol of bench/README.md: 1000
// samples, warm-up, ~1 ms calibrated repeats, median over repeats, noinline wrappers followed by a
// compiler memory clobber). Rows (one call = everything listed):
//   rnea            rnea(q, v, a)               | ChainIdSolver_RNE::CartToJnt | mj_kinematics + mj_comPos + mj_comVel + mj_rne(flg_acc 1)
//   nle             nonlinear_effects(q, v)     | JntToCoriolis + JntToGravity | same with mj_rne(flg_acc 0)
//   gravity         generalized_gravity(q)      | JntToGravity                 | -
//   crba            crba(q)                     | JntToMass                    | mj_kinematics + mj_comPos + mj_crb + mj_fullM
//   cholesky_solve  crba + factorize_mass_matrix + solve_mass_matrix(b)
//                                               | -                            | mj_kinematics + mj_comPos + mj_crb + mj_factorM + mj_solveM
//   minverse        compute_minverse(q)         | -                            | -
//   aba             aba(q, v, tau)              | ChainFdSolver_RNE::CartToJnt | mj_forward (qfrc_applied = tau)
//   centroidal      centroidal_momentum_matrix(q, v) | -                       | -
//   rnea_derivatives rnea_derivatives(q, v, a)  | -                            | -
//   aba_derivatives  aba_derivatives(q, v, tau) | -                            | -
// MuJoCo rows copy qpos, qvel (and qacc or qfrc_applied) into mjData on every call; its damping,
// friction loss and armature are zeroed (as in the anchors). KDL is timed for fixed-base models.
// tau (aba) is the sample's `a` vector (uniform in [-1, 1], as the anchors draw tau).
#include <string>
#include <vector>

#include "kin_bench.hpp"

namespace sinew::bench {

/// Same fields as the kinematics rows: algorithm, sinew_ns, kdl_ns, mujoco_ns.
using DynBenchRow = KinBenchRow;

struct DynBenchOptions {
  std::string urdf_path;
  bool free_flyer = false;
  std::string tip;  ///< KDL chain tip link; empty: the model's end effector as in the kinematics benchmark
  double seconds_per_case = 0.2;
};

/// Times every row; throws sinew::Error on bad input (unreadable URDF, bad time).
std::vector<DynBenchRow> run_dyn_bench(const DynBenchOptions& options);

/// The rows, in table order.
const std::vector<std::string>& dyn_algorithms();

}  // namespace sinew::bench
