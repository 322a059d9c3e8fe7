// SPDX-License-Identifier: BSD-3-Clause
// Orocos KDL's timed calls for the kinematics benchmark. This translation unit is built WITHOUT
// -march=native (Debian's KDL is a baseline x86-64 build, see docs/building.md) and shares
// no Eigen object with the rest of the benchmark: only the plain types of kin_cases.hpp cross.
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/frames.hpp>
#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>

#include "kdl_bench_chain.hpp"
#include "kin_cases.hpp"

namespace sinew::bench {
namespace {

struct State {
  KDL::Chain chain;
  std::unique_ptr<KDL::ChainFkSolverPos_recursive> fk;
  std::unique_ptr<KDL::ChainJntToJacSolver> jac;
  std::vector<KDL::JntArray> q;
  KDL::Frame frame;
  KDL::Jacobian J;
  std::vector<int> dof;  ///< sinew dof of each chain joint
  int nv = 0;
  std::size_t i = 0;
};

SINEW_BENCH_NOINLINE void call_fk(KDL::ChainFkSolverPos_recursive& fk, const KDL::JntArray& q, KDL::Frame& f) {
  fk.JntToCart(q, f);
}
SINEW_BENCH_NOINLINE void call_jac(KDL::ChainJntToJacSolver& jac, const KDL::JntArray& q, KDL::Jacobian& J) {
  jac.JntToJac(q, J);
}

// A fresh state per case, so that no two cases share solver workspaces.
std::shared_ptr<State> make_state(const KdlSetup& setup, const KDL::Tree& tree, std::string& error) {
  auto s = std::make_shared<State>();
  const Samples& smp = *setup.samples;
  std::vector<int> q_index;
  if (!make_kdl_chain(setup, tree, s->chain, q_index, s->dof, error)) return nullptr;
  const unsigned nj = s->chain.getNrOfJoints();
  for (int k = 0; k < smp.count; ++k) {
    KDL::JntArray q(nj);
    for (unsigned r = 0; r < nj; ++r) q(r) = smp.q_at(k)[q_index[r]];
    s->q.push_back(q);
  }
  s->fk = std::make_unique<KDL::ChainFkSolverPos_recursive>(s->chain);
  s->jac = std::make_unique<KDL::ChainJntToJacSolver>(s->chain);
  s->J = KDL::Jacobian(nj);
  s->nv = smp.nv;
  return s;
}

}  // namespace

bool parse_kdl_tree(const std::string& urdf_path, KDL::Tree& tree, std::string& error) {
  bool parsed = false;
  try {
    parsed = kdl_parser::treeFromFile(urdf_path, tree);
  } catch (const std::exception& e) {
    error = std::string("KDL: ") + e.what();
    return false;
  }
  if (!parsed) error = "KDL: cannot parse " + urdf_path;
  return parsed;
}

bool make_kdl_chain(const KdlSetup& setup, const KDL::Tree& tree, KDL::Chain& chain, std::vector<int>& q_index,
                    std::vector<int>& dof, std::string& error) {
  const std::string root = setup.root_link.empty() ? tree.getRootSegment()->first : setup.root_link;
  if (!tree.getChain(root, setup.tip_link, chain)) {
    error = "KDL: no chain " + root + " -> " + setup.tip_link;
    return false;
  }
  q_index.clear();
  dof.clear();
  for (const KDL::Segment& seg : chain.segments) {
    if (seg.getJoint().getType() == KDL::Joint::None) continue;
    const std::string& name = seg.getJoint().getName();
    const JointInfo* info = nullptr;
    for (const JointInfo& j : setup.joints)
      if (j.name == name) info = &j;
    if (!info || info->nq != 1 || info->nv != 1) {
      error = "KDL: chain joint " + name + " has no matching one-dof sinew joint";
      return false;
    }
    q_index.push_back(info->idx_q);
    dof.push_back(info->idx_v);
  }
  return true;
}

LibraryCases make_kdl_cases(const KdlSetup& setup) {
  LibraryCases out;
  KDL::Tree tree;
  if (!parse_kdl_tree(setup.urdf_path, tree, out.error)) return out;
  std::shared_ptr<State> states[4];
  for (auto& s : states)
    if (!(s = make_state(setup, tree, out.error))) return out;
  out.cases.push_back({"fk_placements", Library::Kdl,
                       batch(states[0], [](State& s, std::size_t i) { call_fk(*s.fk, s.q[i], s.frame); })});
  out.cases.push_back({"frame_jacobian", Library::Kdl,
                       batch(states[1], [](State& s, std::size_t i) { call_jac(*s.jac, s.q[i], s.J); })});
  out.cases.push_back({"frame_jacobian_chain", Library::Kdl,
                       batch(states[2], [](State& s, std::size_t i) { call_jac(*s.jac, s.q[i], s.J); })});
  std::shared_ptr<State> st = states[3];
  out.check = [st](int k) {
    CheckValues c;
    call_fk(*st->fk, st->q[k], st->frame);
    for (int r = 0; r < 3; ++r) c.ee_position[r] = st->frame.p(r);
    call_jac(*st->jac, st->q[k], st->J);
    c.J.assign(6 * static_cast<std::size_t>(st->nv), 0.0);
    for (std::size_t col = 0; col < st->dof.size(); ++col)
      for (int r = 0; r < 6; ++r) c.J[6 * static_cast<std::size_t>(st->dof[col]) + r] = st->J(r, col);
    c.has_dof.assign(st->nv, true);
    return c;
  };
  return out;
}

}  // namespace sinew::bench
