// SPDX-License-Identifier: BSD-3-Clause
// `sinew dyn ROBOT --q ... --v ... --a ... [--tau ...]`: inverse dynamics tau, the mass matrix M,
// h = C v + G and G at a state; with --tau also the forward dynamics qdd (ABA).
#include <cstdio>
#include <iostream>

#include "cli.hpp"
#include "sinew/error.hpp"
#include "sinew/dynamics/aba.hpp"
#include "sinew/dynamics/crba.hpp"
#include "sinew/dynamics/rnea.hpp"

namespace sinew::cli {

namespace {
struct DynArgs : RobotArgs {
  std::vector<double> q, v, a, tau;
};

void print_vector(const char* label, const VectorX& x) {
  std::printf("%-5s [", label);
  for (Eigen::Index i = 0; i < x.size(); ++i) std::printf("%s%s", i ? " " : "", fmt(x[i], 6).c_str());
  std::printf("]\n");
}

void run(const DynArgs& args) {
  const Model m = load_robot(args);
  const VectorX q = configuration_arg(m, args.q);
  const VectorX v = tangent_arg(m, args.v, "--v"), a = tangent_arg(m, args.a, "--a");
  Data d(m);
  const VectorX tau = rnea(m, d, q, v, a);
  const MatrixX M = crba(m, d, q);
  const VectorX h = nonlinear_effects(m, d, q, v);
  const VectorX g = generalized_gravity(m, d, q);
  VectorX qdd;
  if (!args.tau.empty()) qdd = aba(m, d, q, v, tangent_arg(m, args.tau, "--tau"));
  // a result that is not a number is an error, never printed as one
  if (!tau.allFinite() || !M.allFinite() || !h.allFinite() || !g.allFinite())
    throw Error("the dynamics of '" + m.name + "' are not finite at this state (--q, --v, --a too large: they overflow)");
  if (qdd.size() && !qdd.allFinite())
    throw Error("qdd is not finite: " + std::string(M.diagonal().minCoeff() <= 0.0
                                                        ? "the mass matrix is singular (a moving joint carries no mass or inertia)"
                                                        : "--tau or the state is too large (the solve overflows)"));
  if (args.json) {
    nlohmann::json rows = nlohmann::json::array();
    for (Eigen::Index r = 0; r < M.rows(); ++r) rows.push_back(vector_json(M.row(r).transpose()));
    nlohmann::json out = {{"name", m.name}, {"nv", m.nv}, {"q", vector_json(q)}, {"v", vector_json(v)},
                          {"a", vector_json(a)}, {"tau", vector_json(tau)}, {"M", rows},
                          {"h", vector_json(h)}, {"g", vector_json(g)}};
    if (qdd.size()) out["qdd"] = vector_json(qdd);
    std::cout << out.dump(2) << "\n";
    return;
  }
  std::printf("dynamics of '%s' (nv = %d): M(q) qdd + h(q, v) = tau, h = C(q, v) v + G(q); SI units\n", m.name.c_str(), m.nv);
  std::printf("(q, v, a default to neutral / zero; entries in the model's q and v order)\n\n");
  print_vector("tau", tau);
  print_vector("h", h);
  print_vector("G", g);
  if (qdd.size()) print_vector("qdd", qdd);
  std::printf("M (%d x %d)\n", m.nv, m.nv);
  for (Eigen::Index r = 0; r < M.rows(); ++r) {
    std::printf("  ");
    for (Eigen::Index c = 0; c < M.cols(); ++c) std::printf("%11s", fmt(M(r, c), 5).c_str());
    std::printf("\n");
  }
}
}  // namespace

void setup_dyn(CLI::App& app) {
  auto args = std::make_shared<DynArgs>();
  CLI::App* cmd = app.add_subcommand("dyn", "inverse dynamics, mass matrix, h and G at a state (and qdd given --tau)");
  add_robot_args(*cmd, *args);
  auto vec = [&](const char* name, std::vector<double>& x, const char* what) {
    cmd->add_option(name, x, what)->delimiter(',')->allow_extra_args();
  };
  vec("--q", args->q, "configuration, nq values in the model's q order (default: neutral)");
  vec("--v", args->v, "velocity, nv values (default: zero)");
  vec("--a", args->a, "acceleration, nv values (default: zero)");
  vec("--tau", args->tau, "joint torques, nv values: also print the forward dynamics qdd");
  cmd->callback([args] { run(*args); });
}

}  // namespace sinew::cli
