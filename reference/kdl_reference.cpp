// SPDX-License-Identifier: BSD-3-Clause
// Orocos KDL chain behind a pimpl; see kdl_reference.hpp. Compiled without -march=native.
#include "kdl_reference.hpp"

#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfdsolver_recursive_newton_euler.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/frames.hpp>
#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>

#include <chrono>
#include <stdexcept>

namespace sinew::reference {

struct KdlChain::Impl {
  KDL::Tree tree;
  KDL::Chain chain;
  std::unique_ptr<KDL::ChainFkSolverPos_recursive> fk;
  std::unique_ptr<KDL::ChainJntToJacSolver> jac;
  // dynamics solvers, created on first use (set_gravity recreates them)
  KDL::Vector gravity{0.0, 0.0, -9.81};
  std::unique_ptr<KDL::ChainIdSolver_RNE> id;
  std::unique_ptr<KDL::ChainDynParam> dyn;
  std::unique_ptr<KDL::ChainFdSolver_RNE> fd;
  void make_dynamics() {
    id = std::make_unique<KDL::ChainIdSolver_RNE>(chain, gravity);
    dyn = std::make_unique<KDL::ChainDynParam>(chain, gravity);
    fd = std::make_unique<KDL::ChainFdSolver_RNE>(chain, gravity);
  }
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

namespace {
std::vector<double> from_jnt(const KDL::JntArray& a) {
  std::vector<double> out(a.rows());
  for (unsigned i = 0; i < a.rows(); ++i) out[i] = a(i);
  return out;
}
void check_rc(int rc, const char* what) {
  if (rc < 0) throw std::runtime_error(std::string("KDL ") + what + " failed: " + std::to_string(rc));
}
}  // namespace
namespace {
KDL::Frame frame_from(const std::vector<double>& p) {
  return KDL::Frame(KDL::Rotation(p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7], p[8]), KDL::Vector(p[9], p[10], p[11]));
}
}  // namespace

bool KdlChain::ik_nr_jl(const std::vector<double>& lower, const std::vector<double>& upper, const std::vector<double>& pose12,
                        const std::vector<double>& seed, double eps, double timeout_s, std::vector<double>& q_out) const {
  const int n = num_joints();
  KDL::ChainIkSolverVel_pinv vik(impl_->chain);
  KDL::ChainIkSolverPos_NR_JL ik(impl_->chain, to_jnt(lower, n), to_jnt(upper, n), *impl_->fk, vik, 1, eps);
  const KDL::Frame T = frame_from(pose12);
  KDL::JntArray q = to_jnt(seed, n), out(static_cast<unsigned>(n));
  const auto start = std::chrono::steady_clock::now();
  bool converged = false;
  for (;;) {
    converged = ik.CartToJnt(q, T, out) >= 0;
    q = out;
    if (converged || std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > timeout_s) break;
  }
  q_out = from_jnt(q);
  return converged;
}

bool KdlChain::ik_lma(const std::vector<double>& pose12, const std::vector<double>& seed, double eps,
                      std::vector<double>& q_out) const {
  const int n = num_joints();
  // weights L = 1 on every component, as in the anchors (KDL's default L de-weights orientation 100x
  // and then fails every check at 1e-5 per component)
  const Eigen::Matrix<double, 6, 1> L = Eigen::Matrix<double, 6, 1>::Ones();
  KDL::ChainIkSolverPos_LMA ik(impl_->chain, L, eps, 500, 1e-15);
  KDL::JntArray out(static_cast<unsigned>(n));
  const bool converged = ik.CartToJnt(to_jnt(seed, n), frame_from(pose12), out) >= 0;
  q_out = from_jnt(out);
  return converged;
}

void KdlChain::set_gravity(double gx, double gy, double gz) {
  impl_->gravity = KDL::Vector(gx, gy, gz);
  impl_->make_dynamics();
}


std::vector<double> KdlChain::inverse_dynamics(const std::vector<double>& q, const std::vector<double>& qd,
                                               const std::vector<double>& qdd, const std::vector<double>& f_ext) const {
  if (!impl_->id) impl_->make_dynamics();
  const int n = num_joints(), ns = num_segments();
  KDL::Wrenches w(static_cast<size_t>(ns), KDL::Wrench::Zero());
  if (!f_ext.empty()) {
    if (static_cast<int>(f_ext.size()) != 6 * ns)
      throw std::runtime_error("KdlChain::inverse_dynamics: f_ext needs 6 doubles per segment");
    for (int s = 0; s < ns; ++s)
      w[s] = KDL::Wrench(KDL::Vector(f_ext[6 * s], f_ext[6 * s + 1], f_ext[6 * s + 2]),
                         KDL::Vector(f_ext[6 * s + 3], f_ext[6 * s + 4], f_ext[6 * s + 5]));
  }
  KDL::JntArray tau(static_cast<unsigned>(n));
  check_rc(impl_->id->CartToJnt(to_jnt(q, n), to_jnt(qd, n), to_jnt(qdd, n), w, tau), "ChainIdSolver_RNE");
  return from_jnt(tau);
}

std::vector<double> KdlChain::mass_matrix(const std::vector<double>& q) const {
  if (!impl_->dyn) impl_->make_dynamics();
  const int n = num_joints();
  KDL::JntSpaceInertiaMatrix H(static_cast<unsigned>(n));
  check_rc(impl_->dyn->JntToMass(to_jnt(q, n), H), "ChainDynParam::JntToMass");
  std::vector<double> out(static_cast<size_t>(n) * n);
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) out[static_cast<size_t>(r * n + c)] = H(r, c);
  return out;
}

std::vector<double> KdlChain::gravity_torque(const std::vector<double>& q) const {
  if (!impl_->dyn) impl_->make_dynamics();
  const int n = num_joints();
  KDL::JntArray g(static_cast<unsigned>(n));
  check_rc(impl_->dyn->JntToGravity(to_jnt(q, n), g), "ChainDynParam::JntToGravity");
  return from_jnt(g);
}

std::vector<double> KdlChain::coriolis_torque(const std::vector<double>& q, const std::vector<double>& qd) const {
  if (!impl_->dyn) impl_->make_dynamics();
  const int n = num_joints();
  KDL::JntArray c(static_cast<unsigned>(n));
  check_rc(impl_->dyn->JntToCoriolis(to_jnt(q, n), to_jnt(qd, n), c), "ChainDynParam::JntToCoriolis");
  return from_jnt(c);
}

std::vector<double> KdlChain::forward_dynamics(const std::vector<double>& q, const std::vector<double>& qd,
                                               const std::vector<double>& tau) const {
  if (!impl_->fd) impl_->make_dynamics();
  const int n = num_joints();
  KDL::Wrenches w(static_cast<size_t>(num_segments()), KDL::Wrench::Zero());
  KDL::JntArray qdd(static_cast<unsigned>(n));
  check_rc(impl_->fd->CartToJnt(to_jnt(q, n), to_jnt(qd, n), to_jnt(tau, n), w, qdd), "ChainFdSolver_RNE");
  return from_jnt(qdd);
}

}  // namespace sinew::reference
