// SPDX-License-Identifier: BSD-3-Clause
// Oracle: sinew kinematics against MuJoCo 2.2 (Debian build) on every bundled model, fixed base
// and, for the legged and humanoid robots, with a free-flyer root.
//
// MuJoCo loads the same URDF (reference/mujoco_urdf.hpp, fusestatic off: every URDF link is a
// MuJoCo body of the same name). Joints are matched by name. Conventions:
//  - free joint qpos [p, w, x, y, z]   vs sinew free-flyer q [p, x, y, z, w];
//  - free joint qvel [v in world axes; w in body axes] vs sinew v [v in body axes; w in body axes],
//    so qvel_lin = R v_lin and the MuJoCo Jacobian columns map as J_sinew_lin = J_mj_lin R;
//  - mj_jac at the body origin (world axes, [jacp; jacr]) is sinew's LOCAL_WORLD_ALIGNED;
//  - mj_objectVelocity of mjOBJ_XBODY (at the body origin, world axes, [rot; lin]) is frame_velocity
//    LWA (mjOBJ_BODY would be taken at the body centre of mass);
//  - subtree_com of the world body and mj_jacSubtreeCom(world) cover all bodies, as
//    sinew::center_of_mass and jacobian_center_of_mass do (a fixed base included).
// balanceinertia alters a few rotational inertias (TALOS gripper), never masses or centres of mass.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cstdint>
#include <cstdio>

#include "mujoco_urdf.hpp"
#include "oracle_common.hpp"
#include "sinew/kinematics/center_of_mass.hpp"

namespace sinew::oracle {
namespace {

constexpr int kSamples = 200;
constexpr double kTolPos = 1e-12;  // positions, centres of mass (m)
constexpr double kTolRot = 1e-12;  // rotation matrix entries
constexpr double kTolJac = 1e-12;  // Jacobian entries and velocities

using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

class MujocoOracle : public testing::TestWithParam<ModelCase> {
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
    ASSERT_NE(m_, nullptr) << "MuJoCo " << mj_versionString() << " cannot load " << model_path(c.name)
                           << " (free_flyer=" << c.free_flyer << "): " << err;
    d_ = mj_makeData(m_);
    ASSERT_NE(d_, nullptr);

    // joints by name, one MuJoCo joint per sinew joint
    ASSERT_EQ(m_->njnt, model_.njoints() - 1);
    ASSERT_EQ(m_->nq, model_.nq);
    ASSERT_EQ(m_->nv, model_.nv);
    for (int i = 1; i < model_.njoints(); ++i) {
      const JointModel& j = model_.joints[i];
      const int id = mj_name2id(m_, mjOBJ_JOINT, j.name.c_str());
      ASSERT_GE(id, 0) << "sinew joint '" << j.name << "' is not a MuJoCo joint";
      const int type = m_->jnt_type[id];
      int expected = -1;
      if (is_revolute(j.type)) expected = mjJNT_HINGE;
      if (is_prismatic(j.type)) expected = mjJNT_SLIDE;
      if (j.type == JointType::FreeFlyer) expected = mjJNT_FREE;
      ASSERT_NE(expected, -1) << "joint type of '" << j.name << "' not handled by this test";
      ASSERT_EQ(type, expected) << "MuJoCo joint type of '" << j.name << "'";
      qpos_adr_.push_back(m_->jnt_qposadr[id]);
      dof_adr_.push_back(m_->jnt_dofadr[id]);
      joint_body_.push_back(m_->jnt_bodyid[id]);
    }
    // bodies by name (MuJoCo's world body 0 is sinew's universe, or the URDF's "world" link)
    for (int b = 0; b < m_->nbody; ++b) {
      const char* name = mj_id2name(m_, mjOBJ_BODY, b);
      int f = name ? body_frame(model_, name) : -1;
      if (b == 0 && f < 0) f = 0;
      ASSERT_GE(f, 0) << "MuJoCo body '" << (name ? name : "?") << "' has no sinew body frame";
      body_frames_.push_back(f);
    }
    for (int f = 1; f < model_.nframes(); ++f) {
      if (model_.frames[f].type != FrameType::Body) continue;
      ASSERT_GE(mj_name2id(m_, mjOBJ_BODY, model_.frames[f].name.c_str()), 0)
          << "sinew link '" << model_.frames[f].name << "' is not a MuJoCo body";
    }
  }
  void TearDown() override {
    if (d_) mj_deleteData(d_);
    if (m_) mj_deleteModel(m_);
  }

  int free_joint_index() const {
    for (int i = 1; i < model_.njoints(); ++i)
      if (model_.joints[i].type == JointType::FreeFlyer) return i;
    return -1;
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
  /// World rotation of a MuJoCo body (after mj_kinematics).
  Matrix3 body_rotation(int b) const { return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d_->xmat + 9 * b); }

  /// sinew v -> MuJoCo qvel (needs mj_kinematics for the free joint's rotation).
  void set_qvel(const VectorX& v) {
    for (int i = 1; i < model_.njoints(); ++i) {
      const JointModel& j = model_.joints[i];
      double* qv = d_->qvel + dof_adr_[i - 1];
      if (j.type == JointType::FreeFlyer) {
        const Vector3 vw = body_rotation(joint_body_[i - 1]) * v.segment<3>(j.idx_v);
        for (int k = 0; k < 3; ++k) qv[k] = vw[k];
        for (int k = 0; k < 3; ++k) qv[3 + k] = v[j.idx_v + 3 + k];
      } else {
        qv[0] = v[j.idx_v];
      }
    }
  }
  /// MuJoCo 3 x nv row-major Jacobian -> sinew's columns and velocity convention.
  Matrix3X to_sinew_columns(const RowMat& Jmj) const {
    Matrix3X J = Matrix3X::Zero(3, model_.nv);
    for (int i = 1; i < model_.njoints(); ++i) {
      const JointModel& j = model_.joints[i];
      const int a = dof_adr_[i - 1];
      if (j.type == JointType::FreeFlyer) {
        J.middleCols<3>(j.idx_v) = Jmj.middleCols<3>(a) * body_rotation(joint_body_[i - 1]);
        J.middleCols<3>(j.idx_v + 3) = Jmj.middleCols<3>(a + 3);
      } else {
        J.col(j.idx_v) = Jmj.col(a).transpose();
      }
    }
    return J;
  }

  Model model_;
  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
  std::vector<int> qpos_adr_, dof_adr_, joint_body_, body_frames_;
};

TEST_P(MujocoOracle, ModelsAgree) {
  EXPECT_NEAR(mj_getTotalmass(m_), model_.total_mass(), 1e-12 * model_.total_mass());
  EXPECT_GT(model_.total_mass(), 0.0);
}

TEST_P(MujocoOracle, BodyPlacementsJacobiansAndCentreOfMassAgree) {
  Data data(model_);
  Matrix6X J(6, model_.nv);
  RowMat jacp(3, model_.nv), jacr(3, model_.nv);
  MaxError e_pos{"body positions"}, e_rot{"body rotations"}, e_jac{"body Jacobians (mj_jac vs LWA)"},
      e_com{"centre of mass"}, e_jcom{"CoM Jacobian (mj_jacSubtreeCom)"};
  std::uint64_t seed = 5150 + static_cast<std::uint64_t>(GetParam().free_flyer);
  VectorX q(model_.nq);
  for (int s = 0; s < kSamples; ++s) {
    sample_configuration(model_, seed, q);
    set_qpos(q);
    mj_kinematics(m_, d_);
    mj_comPos(m_, d_);
    compute_joint_jacobians(model_, data, q);
    update_frame_placements(model_, data);
    for (int b = 0; b < m_->nbody; ++b) {
      const int f = body_frames_[b];
      const SE3& M = data.oMf[f];
      const Vector3 p = Eigen::Map<const Vector3>(d_->xpos + 3 * b);
      const double ep = max_abs_diff(M.translation, p), er = max_abs_diff(M.rotation, body_rotation(b));
      e_pos.update(ep);
      e_rot.update(er);
      const char* name = mj_id2name(m_, mjOBJ_BODY, b);
      ASSERT_LE(ep, kTolPos) << "position of '" << name << "', sample " << s << "\nsinew " << M.translation.transpose()
                             << "\nMuJoCo " << p.transpose();
      ASSERT_LE(er, kTolRot) << "rotation of '" << name << "', sample " << s << "\nsinew\n" << M.rotation
                             << "\nMuJoCo\n" << body_rotation(b);
      mj_jac(m_, d_, jacp.data(), jacr.data(), d_->xpos + 3 * b, b);
      frame_jacobian(model_, data, f, ReferenceFrame::LocalWorldAligned, J);
      Matrix6X Jref(6, model_.nv);
      Jref.topRows<3>() = to_sinew_columns(jacp);
      Jref.bottomRows<3>() = to_sinew_columns(jacr);
      const double ej = max_abs_diff(J, Jref);
      e_jac.update(ej);
      ASSERT_LE(ej, kTolJac) << "Jacobian of '" << name << "', sample " << s << "\nsinew LWA\n" << J << "\nMuJoCo\n" << Jref;
    }
    const Vector3 c_mj = Eigen::Map<const Vector3>(d_->subtree_com);
    const Vector3 c = center_of_mass(model_, data, q);
    e_com.update(max_abs_diff(c, c_mj));
    ASSERT_LE(max_abs_diff(c, c_mj), kTolPos) << "centre of mass, sample " << s << "\nsinew " << c.transpose()
                                              << "\nMuJoCo " << c_mj.transpose();
    mj_jacSubtreeCom(m_, d_, jacp.data(), 0);
    const Matrix3X Jc_mj = to_sinew_columns(jacp);
    const Matrix3X& Jc = jacobian_center_of_mass(model_, data, q);
    e_jcom.update(max_abs_diff(Jc, Jc_mj));
    ASSERT_LE(max_abs_diff(Jc, Jc_mj), kTolJac) << "CoM Jacobian, sample " << s << "\nsinew\n" << Jc << "\nMuJoCo\n" << Jc_mj;
  }
  for (const MaxError* e : {&e_pos, &e_rot, &e_jac, &e_com, &e_jcom}) e->print(GetParam().label());
}

// Body velocities: sinew forward_kinematics(q, v) + frame_velocity(LWA) against mj_objectVelocity,
// which also checks the free-flyer velocity convention end to end.
TEST_P(MujocoOracle, BodyVelocitiesAgree) {
  Data data(model_);
  MaxError e_vel{"body velocities (LWA)"}, e_vcom{"CoM velocity"};
  std::uint64_t seed = 6160 + static_cast<std::uint64_t>(GetParam().free_flyer);
  VectorX q(model_.nq), v(model_.nv);
  double res[6];
  for (int s = 0; s < kSamples; ++s) {
    sample_configuration(model_, seed, q);
    for (int k = 0; k < model_.nv; ++k) v[k] = 2 * uniform01(seed) - 1;
    set_qpos(q);
    mj_kinematics(m_, d_);
    mj_comPos(m_, d_);
    set_qvel(v);
    mj_comVel(m_, d_);
    forward_kinematics(model_, data, q, v);
    for (int b = 1; b < m_->nbody; ++b) {
      mj_objectVelocity(m_, d_, mjOBJ_XBODY, b, res, 0);  // XBODY: at xpos (BODY would be at the CoM)
      const Motion ref(Vector3(res[3], res[4], res[5]), Vector3(res[0], res[1], res[2]));
      const Motion vs = frame_velocity(model_, data, body_frames_[b], ReferenceFrame::LocalWorldAligned);
      const double e = max_abs_diff(vs.vector(), ref.vector());
      e_vel.update(e);
      ASSERT_LE(e, kTolJac) << "velocity of '" << mj_id2name(m_, mjOBJ_BODY, b) << "', sample " << s << "\nsinew "
                            << vs.vector().transpose() << "\nMuJoCo " << ref.vector().transpose();
    }
    // centre-of-mass velocity: MuJoCo's subtree CoM Jacobian times qvel
    RowMat jacp(3, model_.nv);
    mj_jacSubtreeCom(m_, d_, jacp.data(), 0);
    const Vector3 vc_mj = jacp * Eigen::Map<const VectorX>(d_->qvel, model_.nv);
    center_of_mass(model_, data, q, v);
    e_vcom.update(max_abs_diff(data.vcom, vc_mj));
    ASSERT_LE(max_abs_diff(data.vcom, vc_mj), kTolJac) << "CoM velocity, sample " << s;
  }
  e_vel.print(GetParam().label());
  e_vcom.print(GetParam().label());
}

INSTANTIATE_TEST_SUITE_P(oracle_mujoco, MujocoOracle, testing::ValuesIn(all_model_cases()),
                         [](const testing::TestParamInfo<ModelCase>& i) { return i.param.label(); });

}  // namespace
}  // namespace sinew::oracle
