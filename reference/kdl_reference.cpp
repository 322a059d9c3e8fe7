// Orocos KDL chain behind a pimpl; see kdl_reference.hpp. Compiled without -march=native.
#include "kdl_reference.hpp"

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/frames.hpp>
#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>

#include <stdexcept>

namespace sinew::reference {

struct KdlChain::Impl {
  KDL::Tree tree;
  KDL::Chain chain;
  std::unique_ptr<KDL::ChainFkSolverPos_recursive> fk;
  std::unique_ptr<KDL::ChainJntToJacSolver> jac;
};

KdlChain::KdlChain(const std::string& path, const std::string& base, const std::string& tip)
    : impl_(std::make_unique<Impl>()) {
  if (!kdl_parser::treeFromFile(path, impl_->tree)) throw std::runtime_error(path + ": kdl_parser cannot read it");
  if (!impl_->tree.getChain(base, tip, impl_->chain))
    throw std::runtime_error(path + ": KDL has no chain " + base + " -> " + tip);
  impl_->fk = std::make_unique<KDL::ChainFkSolverPos_recursive>(impl_->chain);
  impl_->jac = std::make_unique<KDL::ChainJntToJacSolver>(impl_->chain);
}

KdlChain::~KdlChain() = default;
KdlChain::KdlChain(KdlChain&&) noexcept = default;
KdlChain& KdlChain::operator=(KdlChain&&) noexcept = default;

int KdlChain::num_joints() const { return static_cast<int>(impl_->chain.getNrOfJoints()); }
int KdlChain::num_segments() const { return static_cast<int>(impl_->chain.getNrOfSegments()); }

std::vector<std::string> KdlChain::joint_names() const {
  std::vector<std::string> out;
  for (const KDL::Segment& s : impl_->chain.segments)
    if (s.getJoint().getType() != KDL::Joint::None) out.push_back(s.getJoint().getName());
  return out;
}

std::vector<std::string> KdlChain::segment_names() const {
  std::vector<std::string> out;
  for (const KDL::Segment& s : impl_->chain.segments) out.push_back(s.getName());
  return out;
}

std::vector<std::string> KdlChain::segment_joint_names() const {
  std::vector<std::string> out;
  for (const KDL::Segment& s : impl_->chain.segments) out.push_back(s.getJoint().getName());
  return out;
}

namespace {
KDL::JntArray to_jnt(const std::vector<double>& q, int n) {
  if (static_cast<int>(q.size()) != n)
    throw std::runtime_error("KdlChain: q has " + std::to_string(q.size()) + " entries, expected " + std::to_string(n));
  KDL::JntArray a(static_cast<unsigned>(n));
  for (int i = 0; i < n; ++i) a(i) = q[i];
  return a;
}
}  // namespace

std::vector<double> KdlChain::fk(const std::vector<double>& q, int segments) const {
  const KDL::JntArray a = to_jnt(q, num_joints());
  KDL::Frame F;
  const int rc = impl_->fk->JntToCart(a, F, segments);
  if (rc < 0) throw std::runtime_error("KDL ChainFkSolverPos_recursive failed: " + std::to_string(rc));
  std::vector<double> out(12);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out[3 * r + c] = F.M(r, c);
  for (int r = 0; r < 3; ++r) out[9 + r] = F.p(r);
  return out;
}

std::vector<double> KdlChain::jacobian(const std::vector<double>& q, int segments) const {
  const int n = num_joints();
  const KDL::JntArray a = to_jnt(q, n);
  KDL::Jacobian J(static_cast<unsigned>(n));
  const int rc = impl_->jac->JntToJac(a, J, segments);
  if (rc < 0) throw std::runtime_error("KDL ChainJntToJacSolver failed: " + std::to_string(rc));
  std::vector<double> out(6 * static_cast<size_t>(n));
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < n; ++c) out[static_cast<size_t>(r * n + c)] = J(r, c);
  return out;
}

}  // namespace sinew::reference
