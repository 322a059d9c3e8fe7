// SPDX-License-Identifier: BSD-3-Clause
// Oracle: sinew dynamics against MuJoCo 2.2 (Debian build) on every bundled model, fixed base and,
// for the legged and humanoid robots, with a free-flyer root; 1000 random states each, fixed seeds:
//   rnea(q, v, a)          vs mj_rne(flg_acc = 1)  after mj_kinematics, mj_comPos, mj_comVel
//   nonlinear_effects(q, v) vs mj_rne(flg_acc = 0) (+ the free joint's frame term, below)
//   generalized_gravity(q) vs mj_rne(flg_acc = 0) at qvel = 0
//   crba(q)                vs mj_fullM(qM)         after mj_kinematics, mj_comPos, mj_crb
//
// Alignment: MuJoCo loads the same URDF (reference/mujoco_urdf.hpp, fusestatic off: every URDF link
// is a MuJoCo body of the same name; joints are matched by name). opt.gravity is set to the model's
// gravity; damping and frictionloss are set to 0 in MuJoCo (they act in mj_passive and the
// constraint stage, not in these calls, and sinew keeps them out of rnea/crba too); armature is set
// to the same random value (0 to 0.1) on every one-dof joint in both. MuJoCo's crb puts armature on
// the diagonal of M as sinew does, but mj_rne leaves armature out, so armature * a is subtracted from
// sinew's tau before comparing.
//
// Free flyer (see test_mujoco.cpp): MuJoCo's qpos is [p, w, x, y, z] (sinew [p, x, y, z, w]) and its
// qvel is [R v_lin; w] with R the base rotation (sinew: v_lin in body axes). With qvel = T v,
//   qacc = T a + Tdot v,   Tdot v = [R (w x v_lin); 0],   tau_sinew = T^T tau_mj,   M_sinew = T^T M_mj T
// (generalised forces are dual to the velocities), so h_sinew = T^T (mj_rne(flg_acc = 0) + M_mj Tdot v).
//
// Inertias: MuJoCo's compiler stores each body inertia in principal axes (body_iquat + diagonal
// body_inertia), and its eigen-decomposition does not reproduce a full URDF inertia tensor exactly:
// panda (off-diagonal products of inertia) and talos (plus balanceinertia on one gripper link) come
// back altered, ur5 (diagonal URDF inertias) and most other models do not. So there are two tests:
//  - MatchesMujocoWithMujocosInertias: sinew's body inertias are replaced by the ones MuJoCo keeps
//    (rebuilt from body_mass, body_ipos, body_iquat, body_inertia, merged per sinew joint), then every
//    model agrees to 1e-9 relative: this compares the algorithms at full precision;
//  - MatchesMujocoWithUrdfInertias: the model as loaded from the URDF. Where MuJoCo's inertias equal
//    the URDF's (to 1e-12 relative) the tolerance is 1e-9; where they do not, the test measures the
//    inertia change (max over bodies of |I_mj - I_urdf| / |I_urdf|, 6x6 spatial matrices) and allows
//    kInertiaGain times it, the precision MuJoCo keeps. kInertiaGain was measured (see its comment).
// Relative error: |x - x_mj|_inf / |x_mj|_inf per sample (M: over all entries).
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <Eigen/Eigenvalues>

#include <cstdint>
#include <cstdio>

#include "mujoco_urdf.hpp"
#include "oracle_common.hpp"
#include "sinew/dynamics/aba.hpp"
#include "sinew/dynamics/crba.hpp"
#include "sinew/dynamics/rnea.hpp"

namespace sinew::oracle {
namespace {

constexpr int kSamples = 1000;
constexpr double kTol = 1e-9;
// With URDF inertias that MuJoCo altered by a relative amount d (6x6 spatial inertia, worst body),
// the measured errors over 1000 states were at most 2.2 d (go2 M: d 4.6e-10, error 1.0e-9; panda
// M 0.44 d with d 9.2e-8, error 4.0e-8, the "3e-8" of the anchors; talos M 1.5 d with d 3.4e-5,
// which is balanceinertia's change of gripper_left_motor_single_link). The printed "[ floor ]" line
// gives the ratios of every run; kInertiaGain bounds them with a margin of about 4.5.
// With MuJoCo's own inertias every model agrees to 5e-15, so these floors are the inertia
// round-trip, not the algorithms.
constexpr double kInertiaGain = 10.0;

using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

double rel_err(const VectorX& x, const VectorX& ref) {
  const double s = ref.cwiseAbs().maxCoeff();
  return (x - ref).cwiseAbs().maxCoeff() / (s > 0 ? s : 1.0);
}
double rel_err(const MatrixX& x, const MatrixX& ref) {
  const double s = ref.cwiseAbs().maxCoeff();
  return (x - ref).cwiseAbs().maxCoeff() / (s > 0 ? s : 1.0);
}

struct Errors {
  double tau = 0, M = 0, h = 0, g = 0;
};

class MujocoDynamicsOracle : public testing::TestWithParam<ModelCase> {
 protected:
  void SetUp() override {
    const ModelCase& c = GetParam();
    model_ = load_case(c);
    reference::MujocoUrdfOptions opt;
    opt.free_flyer = c.free_flyer;
    opt.fuse_static = false;
    opt.balance_inertia = true;
    const std::string path = reference::write_mujoco_urdf(model_path(c.name), opt);
    char err[1024] = "";
    m_ = mj_loadXML(path.c_str(), nullptr, err, sizeof err);
    std::remove(path.c_str());
    ASSERT_NE(m_, nullptr) << "MuJoCo cannot load " << c.label() << ": " << err;
    d_ = mj_makeData(m_);
    ASSERT_EQ(m_->njnt, model_.njoints() - 1);
    ASSERT_EQ(m_->nq, model_.nq);
    ASSERT_EQ(m_->nv, model_.nv);

    // alignment: gravity, damping, friction loss, armature
    for (int k = 0; k < 3; ++k) m_->opt.gravity[k] = model_.gravity.linear[k];
    ASSERT_EQ(model_.gravity.angular.norm(), 0.0);
    for (int k = 0; k < m_->nv; ++k) m_->dof_damping[k] = 0, m_->dof_frictionloss[k] = 0, m_->dof_armature[k] = 0;
    model_.armature.setZero();
    std::uint64_t aseed = 99 + static_cast<std::uint64_t>(c.free_flyer);

    for (int i = 1; i < model_.njoints(); ++i) {
      const JointModel& j = model_.joints[i];
      const int id = mj_name2id(m_, mjOBJ_JOINT, j.name.c_str());
      ASSERT_GE(id, 0) << "sinew joint '" << j.name << "' is not a MuJoCo joint";
      const bool free = j.type == JointType::FreeFlyer;
      ASSERT_TRUE(free || (j.nv == 1 && (is_revolute(j.type) || is_prismatic(j.type)))) << j.name;
      ASSERT_EQ(m_->jnt_type[id], free ? mjJNT_FREE : is_revolute(j.type) ? mjJNT_HINGE : mjJNT_SLIDE) << j.name;
      qpos_adr_.push_back(m_->jnt_qposadr[id]);
      dof_adr_.push_back(m_->jnt_dofadr[id]);
      joint_body_.push_back(m_->jnt_bodyid[id]);
      if (!free) {
        const double arm = 0.1 * uniform01(aseed);
        model_.armature[j.idx_v] = arm;
        m_->dof_armature[m_->jnt_dofadr[id]] = arm;
      }
    }
    model_mj_ = model_;
    // MuJoCo's body inertias, merged per sinew joint (bodies welded by fixed joints included)
    std::vector<Inertia> merged(model_.njoints(), Inertia::Zero());
    for (int b = 1; b < m_->nbody; ++b) {
      const char* name = mj_id2name(m_, mjOBJ_BODY, b);
      const int f = name ? body_frame(model_, name) : -1;
      ASSERT_GE(f, 0) << "MuJoCo body '" << (name ? name : "?") << "' has no sinew body frame";
      if (model_.frames[f].parent_joint == 0) continue;  // fixed to the world: no dynamics
      double Rq[9];
      mju_quat2Mat(Rq, m_->body_iquat + 4 * b);
      const Matrix3 R = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(Rq);
      const Vector3 diag = Eigen::Map<const Vector3>(m_->body_inertia + 3 * b);
      const Inertia Ib(m_->body_mass[b], Eigen::Map<const Vector3>(m_->body_ipos + 3 * b),
                       R * diag.asDiagonal() * R.transpose());
      merged[model_.frames[f].parent_joint] += Ib.transformed(model_.frames[f].placement);
    }
    for (int i = 1; i < model_.njoints(); ++i) {
      const double scale = model_.inertias[i].matrix().cwiseAbs().maxCoeff();
      const double d = (merged[i].matrix() - model_.inertias[i].matrix()).cwiseAbs().maxCoeff() / (scale > 0 ? scale : 1.0);
      inertia_change_ = std::max(inertia_change_, d);
      model_mj_.inertias[i] = merged[i];
    }
    model_mj_.refresh_inertias();
    std::printf("[ inertia   ] %-28s MuJoCo's inertias vs the URDF's: max relative change %.3e\n", c.label().c_str(),
                inertia_change_);
  }
  void TearDown() override {
    if (d_) mj_deleteData(d_);
    if (m_) mj_deleteModel(m_);
  }

  /// Compares `model` (sinew) with MuJoCo on kSamples states; returns the max relative errors, and
  /// fails (ASSERT) at the first sample above tol.
  void compare(const Model& model, double tol, std::uint64_t seed, Errors& e) {
    Data data(model);
    const int nv = model.nv;
    VectorX q(model.nq), v(nv), a(nv), qvel(nv), qacc(nv), Tdv(nv), res(nv);
    MatrixX T(nv, nv);
    RowMat Mmj(nv, nv);
    for (int s = 0; s < kSamples; ++s) {
      sample_configuration(model, seed, q);
      for (int k = 0; k < nv; ++k) v[k] = 2 * uniform01(seed) - 1;
      for (int k = 0; k < nv; ++k) a[k] = 2 * uniform01(seed) - 1;
      set_qpos(q);
      mj_kinematics(m_, d_);
      mj_comPos(m_, d_);
      velocity_map(v, T, Tdv);
      // M
      mj_crb(m_, d_);
      mj_fullM(m_, Mmj.data(), d_->qM);
      const MatrixX M_ref = T.transpose() * Mmj * T;
      const MatrixX& M = crba(model, data, q);
      const double em = rel_err(M, M_ref);
      e.M = std::max(e.M, em);
      ASSERT_LE(em, tol) << "crba, sample " << s << "\nsinew\n" << M << "\nMuJoCo\n" << M_ref;
      // tau
      qvel = T * v;
      qacc = T * a + Tdv;
      Eigen::Map<VectorX>(d_->qvel, nv) = qvel;
      Eigen::Map<VectorX>(d_->qacc, nv) = qacc;
      mj_comVel(m_, d_);
      mj_rne(m_, d_, 1, res.data());
      const VectorX tau_ref = T.transpose() * res;
      const VectorX tau = rnea(model, data, q, v, a) - model.armature.cwiseProduct(a);
      const double et = rel_err(tau, tau_ref);
      e.tau = std::max(e.tau, et);
      ASSERT_LE(et, tol) << "rnea, sample " << s << "\nsinew  " << tau.transpose() << "\nMuJoCo " << tau_ref.transpose();
      // h = C v + g: MuJoCo's bias plus the frame term of the free joint (armature: Tdv has no 1-dof part)
      mj_rne(m_, d_, 0, res.data());
      const VectorX h_ref = T.transpose() * (res + Mmj * Tdv);
      const VectorX& h = nonlinear_effects(model, data, q, v);
      const double eh = rel_err(h, h_ref);
      e.h = std::max(e.h, eh);
      ASSERT_LE(eh, tol) << "nle, sample " << s << "\nsinew  " << h.transpose() << "\nMuJoCo " << h_ref.transpose();
      // g
      Eigen::Map<VectorX>(d_->qvel, nv).setZero();
      mj_comVel(m_, d_);
      mj_rne(m_, d_, 0, res.data());
      const VectorX g_ref = T.transpose() * res;
      const VectorX& g = generalized_gravity(model, data, q);
      const double eg = rel_err(g, g_ref);
      e.g = std::max(e.g, eg);
      ASSERT_LE(eg, tol) << "gravity, sample " << s << "\nsinew  " << g.transpose() << "\nMuJoCo " << g_ref.transpose();
    }
  }

  void set_qpos(const VectorX& q) {
    for (int i = 1; i < model_.njoints(); ++i) {
      const JointModel& j = model_.joints[i];
      double* qp = d_->qpos + qpos_adr_[i - 1];
      if (j.type == JointType::FreeFlyer) {
        for (int k = 0; k < 3; ++k) qp[k] = q[j.idx_q + k];
        qp[3] = q[j.idx_q + 6];  // w
        for (int k = 0; k < 3; ++k) qp[4 + k] = q[j.idx_q + 3 + k];
      } else {
        qp[0] = q[j.idx_q];
      }
    }
  }
  /// qvel = T v (after mj_kinematics: the free body's rotation) and Tdot v.
  void velocity_map(const VectorX& v, MatrixX& T, VectorX& Tdv) const {
    T.setZero();
    Tdv.setZero();
    for (int i = 1; i < model_.njoints(); ++i) {
      const JointModel& j = model_.joints[i];
      const int a = dof_adr_[i - 1];
      if (j.type == JointType::FreeFlyer) {
        const Matrix3 R = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d_->xmat + 9 * joint_body_[i - 1]);
        T.block<3, 3>(a, j.idx_v) = R;
        T.block<3, 3>(a + 3, j.idx_v + 3).setIdentity();
        const Vector3 vl = v.segment<3>(j.idx_v), w = v.segment<3>(j.idx_v + 3);
        Tdv.segment<3>(a) = R * w.cross(vl);
      } else {
        T(a, j.idx_v) = 1.0;
      }
    }
  }

  Model model_, model_mj_;
  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
  std::vector<int> qpos_adr_, dof_adr_, joint_body_;
  double inertia_change_ = 0;
};

void print(const std::string& label, const char* which, const Errors& e) {
  std::printf("[ max error ] %-28s %-18s rnea %.3e  crba %.3e  nle %.3e  gravity %.3e\n", label.c_str(), which, e.tau,
              e.M, e.h, e.g);
}

TEST_P(MujocoDynamicsOracle, MatchesMujocoWithMujocosInertias) {
  Errors e;
  compare(model_mj_, kTol, 7001 + 2 * static_cast<std::uint64_t>(GetParam().free_flyer), e);
  print(GetParam().label(), "MuJoCo inertias", e);
}

TEST_P(MujocoDynamicsOracle, MatchesMujocoWithUrdfInertias) {
  const bool altered = inertia_change_ > 1e-12;
  const double tol = altered ? std::max(kTol, kInertiaGain * inertia_change_) : kTol;
  Errors e;
  compare(model_, tol, 8001 + 2 * static_cast<std::uint64_t>(GetParam().free_flyer), e);
  print(GetParam().label(), "URDF inertias", e);
  if (altered)
    std::printf("[ floor     ] %-28s inertia change %.3e, tolerance %.3e; ratio to the inertia change: rnea %.2f crba "
                "%.2f nle %.2f gravity %.2f\n",
                GetParam().label().c_str(), inertia_change_, tol, e.tau / inertia_change_, e.M / inertia_change_,
                e.h / inertia_change_, e.g / inertia_change_);
}

// Forward dynamics (beyond the brief's list, same alignment): aba(q, v, tau) against mj_forward with
// qfrc_applied = T^-T tau and constraints and passive forces disabled, qdd = T^-1 (qacc - Tdot v).
// MuJoCo's inertias, 1e-9 relative to |qdd|. qdd = M^-1 (tau - h) amplifies rounding by the
// conditioning of M, which is printed (measured: at most 6e3, talos_reduced_ff; error 4e-14).
TEST_P(MujocoDynamicsOracle, ForwardDynamicsMatchesMjForward) {
  m_->opt.disableflags |= mjDSBL_CONSTRAINT | mjDSBL_PASSIVE | mjDSBL_CONTACT | mjDSBL_EQUALITY | mjDSBL_LIMIT;
  const Model& model = model_mj_;
  Data data(model);
  const int nv = model.nv;
  VectorX q(model.nq), v(nv), tau(nv), Tdv(nv);
  MatrixX T(nv, nv);
  double worst = 0, worst_cond = 0;
  std::uint64_t seed = 9001 + static_cast<std::uint64_t>(GetParam().free_flyer);
  for (int s = 0; s < kSamples; ++s) {
    sample_configuration(model, seed, q);
    for (int k = 0; k < nv; ++k) v[k] = 2 * uniform01(seed) - 1;
    for (int k = 0; k < nv; ++k) tau[k] = 20 * uniform01(seed) - 10;
    set_qpos(q);
    mj_kinematics(m_, d_);
    velocity_map(v, T, Tdv);
    Eigen::Map<VectorX>(d_->qvel, nv) = T * v;
    Eigen::Map<VectorX>(d_->qfrc_applied, nv) = T * tau;  // T^-T = T: orthogonal blocks
    mj_forward(m_, d_);
    ASSERT_EQ(d_->nefc, 0);
    const VectorX qdd_ref = T.transpose() * (Eigen::Map<const VectorX>(d_->qacc, nv) - Tdv);
    const VectorX& qdd = aba(model, data, q, v, tau);
    const Eigen::SelfAdjointEigenSolver<MatrixX> eig(crba(model, data, q));
    const double cond = eig.eigenvalues().maxCoeff() / eig.eigenvalues().minCoeff();
    worst_cond = std::max(worst_cond, cond);
    const double tol = kTol;
    const double e = rel_err(qdd, qdd_ref);
    worst = std::max(worst, e);
    ASSERT_LE(e, tol) << "aba, sample " << s << ", cond(M) " << cond << "\nsinew  " << qdd.transpose() << "\nMuJoCo "
                      << qdd_ref.transpose();
  }
  std::printf("[ max error ] %-28s %-18s aba %.3e (max cond(M) %.2e)\n", GetParam().label().c_str(), "MuJoCo inertias",
              worst, worst_cond);
}

INSTANTIATE_TEST_SUITE_P(oracle_mujoco_dynamics, MujocoDynamicsOracle, testing::ValuesIn(all_model_cases()),
                         [](const testing::TestParamInfo<ModelCase>& i) { return i.param.label(); });

}  // namespace
}  // namespace sinew::oracle
