// SPDX-License-Identifier: BSD-3-Clause
// The convex MPC's solve (locomotion/convex_mpc.hpp) on a Go2 trotting at 1 m/s: the robot's total
// mass and composite inertia at the SRDF's "standing" posture (models/go2.urdf, go2.srdf), feet
// from that posture, a trot (diagonal pairs, 0.15 s stance, 0.3 s period) with Raibert footholds
// along a straight line, and 2000 consecutive solves, each from the previous solve's predicted
// state plus noise (a warm-up of 100 solves first, not counted). Timed around ConvexMpc::solve
// with the steady clock; prints the median, p90, p99 and max per formulation and horizon (and, for
// context, the same trot with tight friction and force limits, and four feet always in contact)
// against the targets (condensed, horizon 10: median <= 150 us, p99 <= 500 us: PASS / FAIL, never
// an exit code), with the mean build and QP parts and the QP's active-set changes.
//   bench_mpc [--models DIR] [--solves N]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "sinew/dynamics/centroidal.hpp"
#include "sinew/kinematics/forward.hpp"
#include "sinew/locomotion/convex_mpc.hpp"
#include "sinew/model/srdf.hpp"
#include "sinew/model/urdf.hpp"

using namespace sinew;
using namespace sinew::locomotion;

namespace {

constexpr double kMedianTarget = 150.0, kP99Target = 500.0;  // us, condensed N = 10

double pct(std::vector<double> x, double p) {
  if (x.empty()) return 0.0;
  std::sort(x.begin(), x.end());
  const std::size_t k = static_cast<std::size_t>(std::ceil(p * static_cast<double>(x.size()))) - 1;
  return x[std::min(k, x.size() - 1)];
}

struct Robot {
  double mass;
  Matrix3 inertia;
  double height;          // CoM above the ground
  Vector3 feet[4];        // FL, FR, RL, RR minus the CoM, standing
};

Robot go2(const std::string& dir) {
  UrdfOptions uo;
  uo.free_flyer = true;
  const Model model = load_urdf(dir + "/go2.urdf", uo);
  const VectorX q = srdf_configuration(model, dir + "/go2.srdf", "standing");
  Data data(model);
  centroidal_momentum_matrix(model, data, q, VectorX::Zero(model.nv));
  forward_kinematics(model, data, q);
  update_frame_placements(model, data);
  Robot r;
  r.mass = data.mass[0];
  r.inertia = data.Ig.bottomRightCorner<3, 3>();  // about G, world axes = base axes (standing, no rotation)
  const Vector3 G = data.com[0];
  const char* names[4] = {"FL_foot", "FR_foot", "RL_foot", "RR_foot"};
  double ground = 0;
  for (int a = 0; a < 4; ++a) {
    r.feet[a] = data.oMf[static_cast<std::size_t>(model.frame_id(names[a]))].translation - G;
    ground += r.feet[a].z() / 4;
  }
  r.height = -ground;
  for (Vector3& f : r.feet) f.z() = -r.height;  // on the ground plane
  return r;
}

struct Run {
  std::vector<double> us, build_us, qp_us;
  double iterations = 0;
  long fallbacks = 0, optimal = 0;
  int variables_max = 0;
};

// The trot: absolute MPC step j, foot a in stance when (j % 10 < 5) for FL, RR and otherwise for
// FR, RL; the stance starting at step s lands at the hip's position under the reference at s + 2.5.
Run trot(const Robot& robot, MpcFormulation f, int horizon, int solves, int warmup, bool stand, double mu, double f_max) {
  ConvexMpcOptions o;
  o.horizon = horizon, o.formulation = f, o.mu = mu, o.f_max = f_max;
  ConvexMpc mpc(robot.mass, robot.inertia, 4, o);
  const double v = 1.0, dt = o.dt;
  std::mt19937 rng(42);
  std::normal_distribution<double> n_pos(0, 2e-3), n_vel(0, 2e-2);
  Vector12 x = Vector12::Zero();
  x(5) = robot.height, x(9) = v;
  Run run;
  for (int t = 0; t < warmup + solves; ++t) {
    for (int k = 0; k < horizon; ++k) {
      const int j = t + k, phase = j % 10;
      Vector12 ref = Vector12::Zero();
      ref(3) = v * (j + 1) * dt, ref(5) = robot.height, ref(9) = v;
      mpc.set_reference(k, ref);
      const Vector3 com(v * (j + 0.5) * dt, 0, robot.height);
      for (int a = 0; a < 4; ++a) {
        const bool pair_a = a == 0 || a == 3;
        const bool stance = stand || (pair_a ? phase < 5 : phase >= 5);
        const int start = j - (phase % 5);
        const Vector3 hip_at(v * (start + 2.5) * dt, 0, robot.height);
        mpc.set_contact(k, a, stance);
        mpc.set_foot(k, a, hip_at + robot.feet[a] - com);
      }
    }
    SrbState s = SrbState::from_vector(x);
    const auto t0 = std::chrono::steady_clock::now();
    const MpcStatus st = mpc.solve(s);
    const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
    if (t >= warmup) {
      run.us.push_back(us);
      run.build_us.push_back(mpc.diagnostics().build_us);
      run.qp_us.push_back(mpc.diagnostics().qp_us);
      run.iterations += mpc.diagnostics().iterations;
      run.fallbacks += st == MpcStatus::Fallback;
      run.optimal += st == MpcStatus::Optimal;
      run.variables_max = std::max(run.variables_max, mpc.diagnostics().variables);
    }
    x = mpc.predicted(0);
    for (int i = 0; i < 12; ++i) x(i) += i < 6 ? n_pos(rng) : n_vel(rng);  // angles, position; rates, velocity
  }
  run.iterations /= std::max<std::size_t>(1, run.us.size());
  return run;
}

double mean(const std::vector<double>& x) {
  double s = 0;
  for (double v : x) s += v;
  return x.empty() ? 0.0 : s / static_cast<double>(x.size());
}

}  // namespace

int main(int argc, char** argv) {
  std::string dir = SINEW_MODELS_DIR;
  int solves = 2000;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--models") && i + 1 < argc) dir = argv[++i];
    else if (!std::strcmp(argv[i], "--solves") && i + 1 < argc) solves = std::max(1, std::atoi(argv[++i]));
    else {
      std::fprintf(stderr, "usage: bench_mpc [--models DIR] [--solves N]\n");
      return 2;
    }
  }
  const Robot robot = go2(dir);
  std::printf("Go2 (models/go2.urdf, SRDF standing): mass %.3f kg, CoM height %.3f m, inertia at the CoM (kg m^2)\n", robot.mass,
              robot.height);
  for (int i = 0; i < 3; ++i)
    std::printf("  [%8.5f %8.5f %8.5f]\n", robot.inertia(i, 0), robot.inertia(i, 1), robot.inertia(i, 2));
  std::printf("trot at 1 m/s, dt 0.03 s, %d consecutive solves (after 100 not counted), each from the last prediction + noise\n\n", solves);
  struct Case {
    const char* name;
    MpcFormulation f;
    int horizon;
    bool target, stand;
    double mu, f_max;
  };
  const Case cases[] = {{"condensed, horizon 10", MpcFormulation::Condensed, 10, true, false, 0.6, 500},
                        {"condensed, horizon 16", MpcFormulation::Condensed, 16, false, false, 0.6, 500},
                        {"sparse, horizon 10", MpcFormulation::Sparse, 10, false, false, 0.6, 500},
                        {"condensed 10, tight*", MpcFormulation::Condensed, 10, false, false, 0.15, 70},
                        {"condensed 10, 4 feet**", MpcFormulation::Condensed, 10, false, true, 0.6, 500}};
  std::printf("%-24s %8s %8s %8s %8s %8s %8s %6s %5s %9s  %s\n", "solve (us)", "median", "p90", "p99", "max", "build", "qp", "iters", "n",
              "fallback", "targets (median <= 150, p99 <= 500 us)");
  for (const Case& c : cases) {
    const Run r = trot(robot, c.f, c.horizon, solves, 100, c.stand, c.mu, c.f_max);
    const double m = pct(r.us, 0.5), p99 = pct(r.us, 0.99);
    std::printf("%-24s %8.1f %8.1f %8.1f %8.1f %8.1f %8.1f %6.2f %5d %9ld  ", c.name, m, pct(r.us, 0.9), p99, pct(r.us, 1.0),
                mean(r.build_us), mean(r.qp_us), r.iterations, r.variables_max, r.fallbacks);
    if (c.target) std::printf("median %s, p99 %s\n", m <= kMedianTarget ? "PASS" : "FAIL", p99 <= kP99Target ? "PASS" : "FAIL");
    else std::printf("(context, no target)\n");
  }
  std::printf("\n* mu 0.15, f_max 70 N (two feet cannot carry the weight): bounds and friction rows in the working set (timing only: the body sinks).\n"
              "** every foot in contact on every step, 120 variables: the size a QP keeping the feet in the air would have.\n");
  std::printf("build, qp: means of the model + QP construction and of qp::Solver::solve; iters: mean active-set changes;\n"
              "n: the largest QP (variables). No reference QP solver is linked in this process (docs/mpc.md).\n");
  return 0;
}
