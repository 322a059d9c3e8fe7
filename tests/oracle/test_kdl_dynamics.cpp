// SPDX-License-Identifier: BSD-3-Clause
// Oracle: sinew dynamics against Orocos KDL (Debian's 1.5 build) on the bundled UR5 and Panda,
// 1000 random states (q, v, a, tau, external wrenches) per chain, fixed seeds, 1e-9 relative:
//   rnea (no wrenches and with a wrench on every chain segment)  vs ChainIdSolver_RNE::CartToJnt
//   crba (full symmetric M)                                       vs ChainDynParam::JntToMass
//   generalized_gravity                                           vs ChainDynParam::JntToGravity
//   nonlinear_effects - generalized_gravity (C v)                 vs ChainDynParam::JntToCoriolis
//   aba                                                           vs ChainFdSolver_RNE::CartToJnt
//
// KDL is reached only through reference/kdl_reference.hpp (plain doubles; the KDL translation unit
// is compiled without -march=native, see docs/building.md). A KDL chain models only its
// own segments, so sinew loads a URDF with exactly those bodies: the panda without its fingers
// (the 7-DoF arm + hand of the anchors, chain panda_link0 -> panda_hand), and the panda without
// its right finger (chain panda_link0 -> panda_leftfinger: 7 revolute joints and a prismatic one).
// The copies are made by bench/urdf_edit.cpp, the benchmarks' own model preparation.
// KDL's gravity is given in the chain base frame: the model's gravity rotated into it.
// Relative error: |x - x_kdl|_inf / |x_kdl|_inf per sample (M: over all entries).
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>

#include "kdl_reference.hpp"
#include "oracle_common.hpp"
#include "sinew/dynamics/aba.hpp"
#include "sinew/dynamics/crba.hpp"
#include "sinew/dynamics/rnea.hpp"
#include "urdf_edit.hpp"

namespace sinew::oracle {
namespace {

constexpr int kSamples = 1000;
constexpr double kTol = 1e-9;

struct KdlDynCase {
  std::string label, model, base, tip;
  std::vector<std::string> remove;  ///< links and joints removed from the URDF first
  int expected_joints;
  std::uint64_t seed;
};
void PrintTo(const KdlDynCase& c, std::ostream* os) { *os << c.label; }

double rel_err(const VectorX& x, const VectorX& ref) {
  const double s = ref.cwiseAbs().maxCoeff();
  return (x - ref).cwiseAbs().maxCoeff() / (s > 0 ? s : 1.0);
}
double rel_err(const MatrixX& x, const MatrixX& ref) {
  const double s = ref.cwiseAbs().maxCoeff();
  return (x - ref).cwiseAbs().maxCoeff() / (s > 0 ? s : 1.0);
}

class KdlDynamicsOracle : public testing::TestWithParam<KdlDynCase> {
 protected:
  void SetUp() override {
    const KdlDynCase& c = GetParam();
    urdf_ = model_path(c.model);
    if (!c.remove.empty()) {
      urdf_ = bench::write_urdf_without(urdf_, c.remove);
      temporary_ = true;
    }
    model_ = load_urdf(urdf_);
    chain_ = std::make_unique<reference::KdlChain>(urdf_, c.base, c.tip);
    ASSERT_EQ(chain_->num_joints(), c.expected_joints);
    // every moving sinew joint is in the chain, so sinew's M and tau are KDL's, reordered
    ASSERT_EQ(model_.nv, c.expected_joints) << "the URDF has bodies outside the KDL chain";
    for (const std::string& name : chain_->joint_names()) {
      const int j = model_.find_joint(name);
      ASSERT_GT(j, 0) << "KDL joint '" << name << "' is not a sinew joint";
      ASSERT_EQ(model_.joints[j].nv, 1) << name;
      q_of_kdl_.push_back(model_.joints[j].idx_q);
      v_of_kdl_.push_back(model_.joints[j].idx_v);
    }
    const int base = body_frame(model_, c.base);
    ASSERT_GE(base, 0);
    ASSERT_EQ(model_.frames[base].parent_joint, 0) << "the chain base must be fixed to the world";
    // base pose in the world is constant (fixed to the universe); gravity in base axes
    Data d(model_);
    forward_kinematics(model_, d, neutral(model_));
    update_frame_placements(model_, d);
    const Vector3 g = d.oMf[base].rotation.transpose() * model_.gravity.linear;
    chain_->set_gravity(g[0], g[1], g[2]);
    // segment k ends at the sinew body frame of the same name
    for (const std::string& s : chain_->segment_names()) {
      const int f = body_frame(model_, s);
      ASSERT_GE(f, 0) << "KDL segment '" << s << "' has no sinew body frame";
      segment_frames_.push_back(f);
    }
    // KDL applies no armature, damping or friction in these solvers; sinew's armature must be 0 here
    ASSERT_EQ(model_.armature.cwiseAbs().maxCoeff(), 0.0);
  }
  void TearDown() override {
    if (temporary_) std::remove(urdf_.c_str());
  }

  std::vector<double> to_kdl(const VectorX& x, const std::vector<int>& idx) const {
    std::vector<double> out;
    for (int i : idx) out.push_back(x[i]);
    return out;
  }
  VectorX from_kdl(const std::vector<double>& x) const {
    VectorX out = VectorX::Zero(model_.nv);
    for (size_t k = 0; k < x.size(); ++k) out[v_of_kdl_[k]] = x[k];
    return out;
  }
  MatrixX matrix_from_kdl(const std::vector<double>& H) const {
    const int n = chain_->num_joints();
    MatrixX out = MatrixX::Zero(model_.nv, model_.nv);
    for (int r = 0; r < n; ++r)
      for (int c = 0; c < n; ++c) out(v_of_kdl_[r], v_of_kdl_[c]) = H[static_cast<size_t>(r * n + c)];
    return out;
  }

  std::string urdf_;
  bool temporary_ = false;
  Model model_;
  std::unique_ptr<reference::KdlChain> chain_;
  std::vector<int> q_of_kdl_, v_of_kdl_, segment_frames_;
};

TEST_P(KdlDynamicsOracle, InverseDynamicsMassMatrixGravityCoriolisAndForwardDynamicsMatchKdl) {
  const KdlDynCase& c = GetParam();
  Data data(model_);
  MaxError e_tau{"rnea vs ChainIdSolver_RNE"}, e_tau_ext{"rnea with f_ext vs ChainIdSolver_RNE"},
      e_M{"crba vs JntToMass"}, e_g{"gravity vs JntToGravity"}, e_c{"nle - g vs JntToCoriolis"},
      e_fd{"aba vs ChainFdSolver_RNE"};
  std::uint64_t seed = c.seed;
  VectorX q(model_.nq), v(model_.nv), a(model_.nv), tau(model_.nv);
  const int nseg = chain_->num_segments();
  double tau_scale = 0, c_scale = 0;
  for (int s = 0; s < kSamples; ++s) {
    sample_configuration(model_, seed, q);
    for (int k = 0; k < model_.nv; ++k) v[k] = 2 * uniform01(seed) - 1;
    for (int k = 0; k < model_.nv; ++k) a[k] = 2 * uniform01(seed) - 1;
    for (int k = 0; k < model_.nv; ++k) tau[k] = 20 * uniform01(seed) - 10;
    const auto qk = to_kdl(q, q_of_kdl_), vk = to_kdl(v, v_of_kdl_), ak = to_kdl(a, v_of_kdl_);

    const VectorX tau_ref = from_kdl(chain_->inverse_dynamics(qk, vk, ak));
    const VectorX tau_s = rnea(model_, data, q, v, a);
    const double et = rel_err(tau_s, tau_ref);
    e_tau.update(et);
    tau_scale = std::max(tau_scale, tau_ref.cwiseAbs().maxCoeff());
    ASSERT_LE(et, kTol) << "rnea, sample " << s << "\nsinew " << tau_s.transpose() << "\nKDL   " << tau_ref.transpose();

    // a random wrench on every segment, in its own frame; sinew takes them per joint, in the joint
    // frame: the wrench of a link merged by a fixed joint is moved to its parent joint's frame
    std::vector<double> w(6 * static_cast<size_t>(nseg));
    std::vector<Force> f_ext(model_.njoints(), Force::Zero());
    for (int k = 0; k < nseg; ++k) {
      for (int r = 0; r < 6; ++r) w[6 * k + r] = 10 * uniform01(seed) - 5;
      const Force fk(Vector3(w[6 * k], w[6 * k + 1], w[6 * k + 2]), Vector3(w[6 * k + 3], w[6 * k + 4], w[6 * k + 5]));
      const Frame& fr = model_.frames[segment_frames_[k]];
      const Force fj = fr.placement.act(fk);
      f_ext[fr.parent_joint].linear += fj.linear;
      f_ext[fr.parent_joint].angular += fj.angular;
    }
    const VectorX tau_ext_ref = from_kdl(chain_->inverse_dynamics(qk, vk, ak, w));
    const VectorX tau_ext = rnea(model_, data, q, v, a, f_ext);
    const double ete = rel_err(tau_ext, tau_ext_ref);
    e_tau_ext.update(ete);
    ASSERT_LE(ete, kTol) << "rnea with external wrenches, sample " << s << "\nsinew " << tau_ext.transpose()
                         << "\nKDL   " << tau_ext_ref.transpose();

    const MatrixX M_ref = matrix_from_kdl(chain_->mass_matrix(qk));
    const MatrixX M = crba(model_, data, q);
    const double em = rel_err(M, M_ref);
    e_M.update(em);
    ASSERT_LE(em, kTol) << "crba, sample " << s << "\nsinew\n" << M << "\nKDL\n" << M_ref;

    const VectorX g_ref = from_kdl(chain_->gravity_torque(qk));
    const VectorX g = generalized_gravity(model_, data, q);
    const double eg = rel_err(g, g_ref);
    e_g.update(eg);
    ASSERT_LE(eg, kTol) << "gravity, sample " << s << "\nsinew " << g.transpose() << "\nKDL   " << g_ref.transpose();

    const VectorX c_ref = from_kdl(chain_->coriolis_torque(qk, vk));
    const VectorX cv = nonlinear_effects(model_, data, q, v) - g;
    const double ec = rel_err(cv, c_ref);
    e_c.update(ec);
    c_scale = std::max(c_scale, c_ref.cwiseAbs().maxCoeff());
    ASSERT_LE(ec, kTol) << "C v, sample " << s << "\nsinew " << cv.transpose() << "\nKDL   " << c_ref.transpose();

    const VectorX qdd_ref = from_kdl(chain_->forward_dynamics(qk, vk, to_kdl(tau, v_of_kdl_)));
    const VectorX qdd = aba(model_, data, q, v, tau);
    const double ef = rel_err(qdd, qdd_ref);
    e_fd.update(ef);
    ASSERT_LE(ef, kTol) << "aba, sample " << s << "\nsinew " << qdd.transpose() << "\nKDL   " << qdd_ref.transpose();
  }
  for (const MaxError* e : {&e_tau, &e_tau_ext, &e_M, &e_g, &e_c, &e_fd}) e->print(c.label);
  // the comparison is between non-trivial quantities
  EXPECT_GT(tau_scale, 1.0);
  EXPECT_GT(c_scale, 1e-2);
}

// The KDL side really depends on the state and on gravity (not a comparison of two constants).
TEST_P(KdlDynamicsOracle, KdlOutputsAreNotDegenerate) {
  std::uint64_t seed = GetParam().seed + 7;
  VectorX q0(model_.nq), q1(model_.nq);
  sample_configuration(model_, seed, q0);
  sample_configuration(model_, seed, q1);
  const auto g0 = chain_->gravity_torque(to_kdl(q0, q_of_kdl_)), g1 = chain_->gravity_torque(to_kdl(q1, q_of_kdl_));
  double d = 0;
  for (size_t k = 0; k < g0.size(); ++k) d = std::max(d, std::abs(g0[k] - g1[k]));
  EXPECT_GT(d, 1e-2);
  const MatrixX M0 = matrix_from_kdl(chain_->mass_matrix(to_kdl(q0, q_of_kdl_)));
  EXPECT_GT(M0.diagonal().minCoeff(), 0.0);
}

INSTANTIATE_TEST_SUITE_P(
    oracle_kdl_dynamics, KdlDynamicsOracle,
    testing::Values(KdlDynCase{"ur5_world", "ur5_robot", "world", "ee_link", {}, 6, 3001},
                    KdlDynCase{"ur5_base_link", "ur5_robot", "base_link", "ee_link", {}, 6, 3002},
                    KdlDynCase{"panda7_hand",
                               "panda",
                               "panda_link0",
                               "panda_hand",
                               {"panda_finger_joint1", "panda_finger_joint2", "panda_leftfinger", "panda_rightfinger"},
                               7,
                               4001},
                    KdlDynCase{"panda_leftfinger",
                               "panda",
                               "panda_link0",
                               "panda_leftfinger",
                               {"panda_finger_joint2", "panda_rightfinger"},
                               8,
                               4002}),
    [](const testing::TestParamInfo<KdlDynCase>& i) { return i.param.label; });

}  // namespace
}  // namespace sinew::oracle
