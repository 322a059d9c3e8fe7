// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Internal to the benchmarks: the kinematics cases shared by run_kin_bench() and the Google
// Benchmark binary (one source of truth for what each row times).
//
// The three libraries live in separate translation units. Only plain types cross between them
// (std::string, std::vector<double>, std::function, std::shared_ptr): Debian's KDL and MuJoCo are
// baseline x86-64 builds and the KDL TU is compiled without -march=native, so no Eigen object may be
// shared with it (see docs/building.md).
#include <array>
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "kin_bench.hpp"

// A call the optimiser may not inline, followed by a clobber so that its results count as used.
#define SINEW_BENCH_NOINLINE __attribute__((noinline))
namespace sinew::bench {

inline void clobber_memory() { asm volatile("" : : : "memory"); }

/// Number of samples a state cycles through: state.q by default; a state keeping them elsewhere
/// provides its own samples_of(const State&) (found by argument-dependent lookup).
template <class State>
std::size_t samples_of(const State& s) {
  return s.q.size();
}

/// n calls of f(state, sample index), cycling through the state's samples from state.i: the batch
/// function every timed case of the kinematics and dynamics benchmarks runs.
template <class State, class F>
std::function<void(std::size_t)> batch(std::shared_ptr<State> s, F f) {
  return [s = std::move(s), f](std::size_t n) {
    State& st = *s;
    std::size_t i = st.i;
    const std::size_t count = samples_of(st);
    for (std::size_t c = 0; c < n; ++c) {
      f(st, i);
      clobber_memory();
      if (++i == count) i = 0;
    }
    st.i = i;
  };
}

/// Samples per model (the protocol of bench/README.md).
constexpr int kKinSamples = 1000;

/// The rows, in table order.
inline const std::vector<std::string>& kin_algorithms() {
  static const std::vector<std::string> names = {"fk_placements",  "fk_vel_acc",           "joint_jacobians",
                                                 "frame_jacobian", "frame_jacobian_chain", "com_jacobian"};
  return names;
}

enum class Library { Sinew, Kdl, Mujoco };
inline const char* library_name(Library l) {
  return l == Library::Sinew ? "sinew" : l == Library::Kdl ? "kdl" : "mujoco";
}

/// One timed case. run(n) makes n calls, cycling through the samples (the index persists between
/// calls of run), inside the translation unit of its library.
struct TimedCase {
  std::string algorithm;
  Library library = Library::Sinew;
  std::function<void(std::size_t)> run;
};

/// The samples as plain doubles, sample-major: q of sample k is q[k * nq .. k * nq + nq).
struct Samples {
  int nq = 0, nv = 0, count = 0;
  std::vector<double> q, v, a;
  const double* q_at(int k) const { return q.data() + static_cast<std::size_t>(k) * nq; }
};

/// A sinew joint as the other libraries see it (matched by name).
struct JointInfo {
  std::string name;
  int idx_q = 0, nq = 0, idx_v = 0, nv = 0;
  bool free_flyer = false;
};

/// Values of one sample used to check that the libraries compute the same thing (not timed).
/// Jacobians are 6 x nv (LOCAL_WORLD_ALIGNED) and 3 x nv, column-major, in sinew's dof order; a
/// library leaves a vector empty when it does not compute it, and sets has_dof[k] = false for
/// columns whose convention differs (MuJoCo's free joint) or that it does not model.
struct CheckValues {
  std::array<double, 3> ee_position{0, 0, 0};
  std::vector<double> J, Jcom;
  std::vector<double> J_chain;  ///< sinew only: compute_frame_jacobian, to compare with J
  std::vector<bool> has_dof;
};

struct LibraryCases {
  std::vector<TimedCase> cases;
  std::function<CheckValues(int sample)> check;
  std::string error;  ///< why the library is not timed (empty when it is)
};

/// Everything prepared for one model: run_kin_bench() times `cases`; the GB binary registers them.
struct KinCases {
  std::string urdf_path, ee_frame;
  bool free_flyer = false;
  int nq = 0, nv = 0;
  std::vector<TimedCase> cases;
  std::vector<std::string> notes;  ///< missing libraries and the cross-check results
};

/// Loads the model into the three libraries, picks the EE and draws the samples. Throws sinew::Error.
KinCases make_kin_cases(const KinBenchOptions& options);

/// ns per call of one case with the protocol of the protocol of bench/README.md.
double time_case_ns(const TimedCase& c, int sample_count, double seconds);

/// One row per algorithm, in the given order, from the per-case times (ns_per_case[i] belongs to
/// cases[i]; absent where not timed). Shared by the kinematics and dynamics benchmarks.
std::vector<KinBenchRow> rows_in_order(const std::vector<TimedCase>& cases, const std::vector<std::string>& algorithms,
                                       const std::vector<std::optional<double>>& ns_per_case);
/// Rows in kin_algorithms() order from the per-case times (ns_per_case[i] belongs to cases.cases[i];
/// nullopt: not measured).
std::vector<KinBenchRow> assemble_rows(const KinCases& cases, const std::vector<std::optional<double>>& ns_per_case);

// ---- per-library builders (one translation unit each) ---------------------------------------

struct KdlSetup {
  std::string urdf_path, root_link, tip_link;  ///< root_link "": the root of the URDF tree
  std::vector<JointInfo> joints;
  std::shared_ptr<const Samples> samples;
};
/// In the KDL static library, compiled without -march=native.
__attribute__((visibility("default"))) LibraryCases make_kdl_cases(const KdlSetup& setup);

struct MujocoSetup {
  std::string urdf_path;
  bool free_flyer = false;
  std::vector<JointInfo> joints;
  std::string ee_joint;  ///< sinew joint carrying the EE frame ("" when it is the world)
  std::array<double, 3> ee_offset{0, 0, 0};  ///< EE origin in that joint's frame
  std::shared_ptr<const Samples> samples;
};
LibraryCases make_mujoco_cases(const MujocoSetup& setup);

}  // namespace sinew::bench
