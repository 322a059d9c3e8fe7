// SPDX-License-Identifier: BSD-3-Clause
// Orocos KDL's timed calls for the dynamics benchmark. Built WITHOUT -march=native (Debian's KDL
// is a baseline x86-64 build, see docs/building.md) in sinew_bench_kdl; only the plain
// types of kin_cases.hpp / dyn_cases.hpp cross. The chain is the kinematics benchmark's.
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfdsolver_recursive_newton_euler.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/jntspaceinertiamatrix.hpp>

#include "dyn_cases.hpp"
#include "kdl_bench_chain.hpp"

namespace sinew::bench {
namespace {

struct State {
  KDL::Chain chain;
  std::unique_ptr<KDL::ChainIdSolver_RNE> id;
  std::unique_ptr<KDL::ChainDynParam> dyn;
  std::unique_ptr<KDL::ChainFdSolver_RNE> fd;
  std::vector<KDL::JntArray> q, v, a;  ///< a doubles as tau for forward dynamics
  KDL::Wrenches f_ext;
  KDL::JntArray out, out2;
  KDL::JntSpaceInertiaMatrix H;
  std::vector<int> dof;
  int nv = 0;
  std::size_t i = 0;
};

SINEW_BENCH_NOINLINE void call_rnea(State& s, std::size_t i) { s.id->CartToJnt(s.q[i], s.v[i], s.a[i], s.f_ext, s.out); }
SINEW_BENCH_NOINLINE void call_nle(State& s, std::size_t i) {
  s.dyn->JntToCoriolis(s.q[i], s.v[i], s.out);
  s.dyn->JntToGravity(s.q[i], s.out2);
  s.out.data += s.out2.data;
}
SINEW_BENCH_NOINLINE void call_gravity(State& s, std::size_t i) { s.dyn->JntToGravity(s.q[i], s.out); }
SINEW_BENCH_NOINLINE void call_crba(State& s, std::size_t i) { s.dyn->JntToMass(s.q[i], s.H); }
SINEW_BENCH_NOINLINE void call_aba(State& s, std::size_t i) { s.fd->CartToJnt(s.q[i], s.v[i], s.a[i], s.f_ext, s.out); }

std::shared_ptr<State> make_state(const KdlSetup& setup, const KDL::Tree& tree, std::string& error) {
  auto s = std::make_shared<State>();
  std::vector<int> q_index;
  if (!make_kdl_chain(setup, tree, s->chain, q_index, s->dof, error)) return nullptr;
  const Samples& smp = *setup.samples;
  const unsigned nj = s->chain.getNrOfJoints();
  for (int k = 0; k < smp.count; ++k) {
    KDL::JntArray q(nj), v(nj), a(nj);
    for (unsigned r = 0; r < nj; ++r) {
      q(r) = smp.q_at(k)[q_index[r]];
      v(r) = smp.v[std::size_t(k) * smp.nv + s->dof[r]];
      a(r) = smp.a[std::size_t(k) * smp.nv + s->dof[r]];
    }
    s->q.push_back(q), s->v.push_back(v), s->a.push_back(a);
  }
  const KDL::Vector g(0.0, 0.0, -9.81);
  s->id = std::make_unique<KDL::ChainIdSolver_RNE>(s->chain, g);
  s->dyn = std::make_unique<KDL::ChainDynParam>(s->chain, g);
  s->fd = std::make_unique<KDL::ChainFdSolver_RNE>(s->chain, g);
  s->f_ext.assign(s->chain.getNrOfSegments(), KDL::Wrench::Zero());
  s->out = KDL::JntArray(nj);
  s->out2 = KDL::JntArray(nj);
  s->H = KDL::JntSpaceInertiaMatrix(nj);
  s->nv = smp.nv;
  return s;
}

}  // namespace

DynLibraryCases make_kdl_dyn_cases(const KdlSetup& setup) {
  DynLibraryCases out;
  KDL::Tree tree;
  if (!parse_kdl_tree(setup.urdf_path, tree, out.error)) return out;
  std::shared_ptr<State> states[6];
  for (auto& s : states)
    if (!(s = make_state(setup, tree, out.error))) return out;
  out.cases.push_back({"rnea", Library::Kdl, batch(states[0], call_rnea)});
  out.cases.push_back({"nle", Library::Kdl, batch(states[1], call_nle)});
  out.cases.push_back({"gravity", Library::Kdl, batch(states[2], call_gravity)});
  out.cases.push_back({"crba", Library::Kdl, batch(states[3], call_crba)});
  out.cases.push_back({"aba", Library::Kdl, batch(states[4], call_aba)});
  std::shared_ptr<State> st = states[5];
  out.check = [st](int k) {
    State& s = *st;
    const std::size_t nv = static_cast<std::size_t>(s.nv), n = s.dof.size();
    DynCheckValues c;
    c.tau.assign(nv, 0.0), c.qdd.assign(nv, 0.0), c.g.assign(nv, 0.0), c.M.assign(nv * nv, 0.0);
    c.has_dof.assign(nv, false);
    call_rnea(s, k);
    for (std::size_t r = 0; r < n; ++r) c.tau[s.dof[r]] = s.out(r), c.has_dof[s.dof[r]] = true;
    call_gravity(s, k);
    for (std::size_t r = 0; r < n; ++r) c.g[s.dof[r]] = s.out(r);
    call_aba(s, k);
    for (std::size_t r = 0; r < n; ++r) c.qdd[s.dof[r]] = s.out(r);
    call_crba(s, k);
    for (std::size_t r = 0; r < n; ++r)
      for (std::size_t col = 0; col < n; ++col) c.M[s.dof[r] * nv + s.dof[col]] = s.H(r, col);
    return c;
  };
  return out;
}

}  // namespace sinew::bench
