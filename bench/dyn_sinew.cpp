// SPDX-License-Identifier: BSD-3-Clause
// sinew's timed calls for the dynamics benchmark (rows in dyn_bench.hpp).
#include "dyn_sinew.hpp"

#include "sinew/dynamics/aba.hpp"
#include "sinew/dynamics/forward_dynamics_derivatives.hpp"
#include "sinew/dynamics/centroidal.hpp"
#include "sinew/dynamics/cholesky.hpp"
#include "sinew/dynamics/crba.hpp"
#include "sinew/dynamics/rnea.hpp"
#include "sinew/dynamics/rnea_derivatives.hpp"
#include "sinew/model/data.hpp"

namespace sinew::bench {
namespace {

struct State {
  std::shared_ptr<const Model> model;
  Data data;
  std::vector<VectorX> q, v, a;
  VectorX x;
  std::size_t i = 0;

  State(std::shared_ptr<const Model> m, const Samples& s) : model(std::move(m)), data(*model) {
    for (int k = 0; k < s.count; ++k) {
      q.push_back(Eigen::Map<const VectorX>(s.q.data() + std::size_t(k) * s.nq, s.nq));
      v.push_back(Eigen::Map<const VectorX>(s.v.data() + std::size_t(k) * s.nv, s.nv));
      a.push_back(Eigen::Map<const VectorX>(s.a.data() + std::size_t(k) * s.nv, s.nv));
    }
    x = VectorX::Zero(model->nv);
  }
};

// ---- the timed calls: one noinline wrapper each, the sample by reference --------------------

SINEW_BENCH_NOINLINE void call_rnea(const Model& m, Data& d, const VectorX& q, const VectorX& v, const VectorX& a) {
  rnea(m, d, q, v, a);
}
SINEW_BENCH_NOINLINE void call_nle(const Model& m, Data& d, const VectorX& q, const VectorX& v) {
  nonlinear_effects(m, d, q, v);
}
SINEW_BENCH_NOINLINE void call_gravity(const Model& m, Data& d, const VectorX& q) { generalized_gravity(m, d, q); }
SINEW_BENCH_NOINLINE void call_crba(const Model& m, Data& d, const VectorX& q) { crba(m, d, q); }
SINEW_BENCH_NOINLINE void call_cholesky_solve(const Model& m, Data& d, const VectorX& q, const VectorX& b, VectorX& x) {
  crba(m, d, q);
  factorize_mass_matrix(m, d);
  x = b;
  solve_mass_matrix(m, d, x);
}
SINEW_BENCH_NOINLINE void call_minverse(const Model& m, Data& d, const VectorX& q) { compute_minverse(m, d, q); }
SINEW_BENCH_NOINLINE void call_aba(const Model& m, Data& d, const VectorX& q, const VectorX& v, const VectorX& tau) {
  aba(m, d, q, v, tau);
}
SINEW_BENCH_NOINLINE void call_centroidal(const Model& m, Data& d, const VectorX& q, const VectorX& v) {
  centroidal_momentum_matrix(m, d, q, v);
}
SINEW_BENCH_NOINLINE void call_rnea_derivatives(const Model& m, Data& d, const VectorX& q, const VectorX& v,
                                                const VectorX& a) {
  rnea_derivatives(m, d, q, v, a);
}
SINEW_BENCH_NOINLINE void call_aba_derivatives(const Model& m, Data& d, const VectorX& q, const VectorX& v,
                                               const VectorX& tau) {
  forward_dynamics_derivatives(m, d, q, v, tau);
}

std::vector<double> to_vec(const VectorX& x) { return {x.data(), x.data() + x.size()}; }

}  // namespace

DynLibraryCases make_sinew_dyn_cases(std::shared_ptr<const Model> model, std::shared_ptr<const Samples> samples) {
  DynLibraryCases out;
  auto make_state = [&] { return std::make_shared<State>(model, *samples); };
  auto add = [&](const char* name, auto f) { out.cases.push_back({name, Library::Sinew, batch(make_state(), f)}); };
  add("rnea", [](State& s, std::size_t i) { call_rnea(*s.model, s.data, s.q[i], s.v[i], s.a[i]); });
  add("nle", [](State& s, std::size_t i) { call_nle(*s.model, s.data, s.q[i], s.v[i]); });
  add("gravity", [](State& s, std::size_t i) { call_gravity(*s.model, s.data, s.q[i]); });
  add("crba", [](State& s, std::size_t i) { call_crba(*s.model, s.data, s.q[i]); });
  add("cholesky_solve", [](State& s, std::size_t i) { call_cholesky_solve(*s.model, s.data, s.q[i], s.a[i], s.x); });
  add("minverse", [](State& s, std::size_t i) { call_minverse(*s.model, s.data, s.q[i]); });
  add("aba", [](State& s, std::size_t i) { call_aba(*s.model, s.data, s.q[i], s.v[i], s.a[i]); });
  add("centroidal", [](State& s, std::size_t i) { call_centroidal(*s.model, s.data, s.q[i], s.v[i]); });
  add("rnea_derivatives",
      [](State& s, std::size_t i) { call_rnea_derivatives(*s.model, s.data, s.q[i], s.v[i], s.a[i]); });
  add("aba_derivatives",
      [](State& s, std::size_t i) { call_aba_derivatives(*s.model, s.data, s.q[i], s.v[i], s.a[i]); });

  auto st = make_state();
  out.check = [st](int k) {
    const Model& m = *st->model;
    Data& d = st->data;
    DynCheckValues c;
    c.tau = to_vec(rnea(m, d, st->q[k], st->v[k], st->a[k]));
    const MatrixX& M = crba(m, d, st->q[k]);
    for (int r = 0; r < m.nv; ++r)
      for (int col = 0; col < m.nv; ++col) c.M.push_back(M(r, col));
    c.qdd = to_vec(aba(m, d, st->q[k], st->v[k], st->a[k]));
    c.g = to_vec(generalized_gravity(m, d, st->q[k]));
    c.has_dof.assign(m.nv, true);
    return c;
  };
  return out;
}

}  // namespace sinew::bench
