// SPDX-License-Identifier: BSD-3-Clause
// Oracle: sinew forward kinematics and frame Jacobians against Orocos KDL (Debian's 1.5 build)
// on the bundled UR5 and Panda, 1000 random configurations each, tolerance 1e-12.
//
// KDL is reached only through reference/kdl_reference.hpp (plain doubles; the KDL translation
// unit is compiled without -march=native, see docs/building.md). KDL's chain
// Jacobian is the twist [linear; angular] of the segment frame origin in the chain base axes,
// i.e. sinew's LOCAL_WORLD_ALIGNED rotated into the base frame. Joints are matched by name.
#include <gtest/gtest.h>

#include <cstdint>

#include "kdl_reference.hpp"
#include "oracle_common.hpp"

namespace sinew::oracle {
namespace {

constexpr int kSamples = 1000;
constexpr double kTol = 1e-12;

struct KdlCase {
  std::string model, base, tip;
  int expected_joints;
  std::uint64_t seed;
};

void PrintTo(const KdlCase& c, std::ostream* os) { *os << c.model << " " << c.base << "->" << c.tip; }

std::string kdl_case_name(const testing::TestParamInfo<KdlCase>& info) {
  return info.param.model + "_" + info.param.base + "_to_" + info.param.tip;
}

SE3 pose_from12(const std::vector<double>& x) {
  SE3 M;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) M.rotation(r, c) = x[3 * r + c];
  M.translation = Vector3(x[9], x[10], x[11]);
  return M;
}

class KdlOracle : public testing::TestWithParam<KdlCase> {
 protected:
  void SetUp() override {
    const KdlCase& c = GetParam();
    model_ = load_urdf(model_path(c.model));
    chain_ = std::make_unique<reference::KdlChain>(model_path(c.model), c.base, c.tip);
    ASSERT_EQ(chain_->num_joints(), c.expected_joints) << "KDL chain " << c.base << " -> " << c.tip;
    // KDL q index k <-> sinew joint of the same name
    for (const std::string& name : chain_->joint_names()) {
      const int j = model_.find_joint(name);
      ASSERT_GT(j, 0) << "KDL joint '" << name << "' is not a sinew joint";
      ASSERT_EQ(model_.joints[j].nv, 1) << name;
      kdl_to_sinew_q_.push_back(model_.joints[j].idx_q);
      kdl_to_sinew_v_.push_back(model_.joints[j].idx_v);
    }
    base_frame_ = body_frame(model_, c.base);
    ASSERT_GE(base_frame_, 0) << "no sinew body frame '" << c.base << "'";
    // every chain segment ends at a URDF link: a sinew body frame of the same name
    const auto segs = chain_->segment_names();
    ASSERT_EQ(static_cast<int>(segs.size()), chain_->num_segments());
    for (const std::string& s : segs) {
      const int f = body_frame(model_, s);
      ASSERT_GE(f, 0) << "KDL segment '" << s << "' has no sinew body frame";
      segment_frames_.push_back(f);
    }
    ASSERT_EQ(segs.back(), c.tip);
    // With a base fixed in the world every sinew column is compared (columns of joints outside the
    // chain, e.g. the Panda fingers for panda_hand, must then be zero in sinew too). With a moving
    // base KDL's Jacobian is relative to it, and only the chain's own columns are comparable.
    if (model_.frames[base_frame_].parent_joint == 0) {
      for (int k = 0; k < model_.nv; ++k) columns_.push_back(k);
    } else {
      columns_ = kdl_to_sinew_v_;
    }
  }

  /// Max |A - B| over the compared columns.
  double jac_diff(const Matrix6X& A, const Matrix6X& B) const {
    double e = 0;
    for (int k : columns_) e = std::max(e, (A.col(k) - B.col(k)).cwiseAbs().maxCoeff());
    return e;
  }

  std::vector<double> kdl_q(const VectorX& q) const {
    std::vector<double> out;
    for (int i : kdl_to_sinew_q_) out.push_back(q[i]);
    return out;
  }
  /// KDL's 6 x n row-major Jacobian scattered into sinew's nv columns (zero elsewhere).
  Matrix6X kdl_jacobian(const std::vector<double>& q, int segments) const {
    const std::vector<double> Jk = chain_->jacobian(q, segments);
    const int n = chain_->num_joints();
    Matrix6X J = Matrix6X::Zero(6, model_.nv);
    for (int r = 0; r < 6; ++r)
      for (int k = 0; k < n; ++k) J(r, kdl_to_sinew_v_[k]) = Jk[r * n + k];
    return J;
  }

  Model model_;
  std::unique_ptr<reference::KdlChain> chain_;
  std::vector<int> kdl_to_sinew_q_, kdl_to_sinew_v_, segment_frames_, columns_;
  int base_frame_ = -1;
};

Matrix6X rotate_rows(const Matrix3& R, const Matrix6X& J) {
  Matrix6X out(6, J.cols());
  out.topRows<3>() = R * J.topRows<3>();
  out.bottomRows<3>() = R * J.bottomRows<3>();
  return out;
}

// End-effector and every intermediate segment frame: pose and LOCAL_WORLD_ALIGNED Jacobian.
TEST_P(KdlOracle, ForwardKinematicsAndJacobiansMatchKdl) {
  const KdlCase& c = GetParam();
  Data data(model_);
  Data data_one(model_);  // for compute_frame_jacobian, which only updates one chain
  Matrix6X J(6, model_.nv), J1(6, model_.nv);
  MaxError e_pose_tip{"tip pose (R and p entries)"}, e_jac_tip{"tip Jacobian LWA"},
      e_pose_seg{"intermediate segment poses"}, e_jac_seg{"intermediate segment Jacobians LWA"},
      e_jac_local{"tip Jacobian LOCAL (from KDL J, R)"}, e_jac_world{"tip Jacobian WORLD (from KDL J, p)"},
      e_one{"compute_frame_jacobian vs KDL"};
  std::uint64_t seed = c.seed;
  VectorX q(model_.nq);
  const int nseg = chain_->num_segments();
  const int tip = segment_frames_.back();
  for (int s = 0; s < kSamples; ++s) {
    random_configuration(model_, seed, q);
    const std::vector<double> qk = kdl_q(q);
    compute_joint_jacobians(model_, data, q);
    update_frame_placements(model_, data);
    const SE3& oMb = data.oMf[base_frame_];
    const Matrix3 Rbt = oMb.rotation.transpose();

    for (int k = 1; k <= nseg; ++k) {
      const int f = segment_frames_[k - 1];
      const SE3 bMf = oMb.actInv(data.oMf[f]);
      const SE3 ref = pose_from12(chain_->fk(qk, k));
      const double ep = std::max(max_abs_diff(bMf.rotation, ref.rotation), max_abs_diff(bMf.translation, ref.translation));
      frame_jacobian(model_, data, f, ReferenceFrame::LocalWorldAligned, J);
      const Matrix6X Jref = kdl_jacobian(qk, k);
      const double ej = jac_diff(rotate_rows(Rbt, J), Jref);
      (f == tip ? e_pose_tip : e_pose_seg).update(ep);
      (f == tip ? e_jac_tip : e_jac_seg).update(ej);
      ASSERT_LE(ep, kTol) << "pose of '" << model_.frames[f].name << "' at sample " << s << "\nq = " << q.transpose();
      ASSERT_LE(ej, kTol) << "LWA Jacobian of '" << model_.frames[f].name << "' at sample " << s << "\nsinew (base axes)\n"
                          << rotate_rows(Rbt, J) << "\nKDL\n" << Jref;
    }

    // LOCAL and WORLD, built from KDL's own tip pose and Jacobian (moved to the world by the base pose oMb).
    const SE3 bMt = pose_from12(chain_->fk(qk));
    const Matrix6X Jb = kdl_jacobian(qk, -1);  // tip origin, base axes
    // LOCAL: axes of the tip
    frame_jacobian(model_, data, tip, ReferenceFrame::Local, J);
    const double el = jac_diff(J, rotate_rows(bMt.rotation.transpose(), Jb));
    e_jac_local.update(el);
    ASSERT_LE(el, kTol) << "LOCAL Jacobian at sample " << s;
    // WORLD: spatial velocity at the world origin, world axes: [v + p x w; w] with p the tip in the world
    Matrix6X Jw = rotate_rows(oMb.rotation, Jb);
    const Vector3 p = oMb.act(bMt.translation);
    for (int k = 0; k < model_.nv; ++k) Jw.col(k).head<3>() += p.cross(Vector3(Jw.col(k).tail<3>()));
    frame_jacobian(model_, data, tip, ReferenceFrame::World, J);
    const double ew = jac_diff(J, Jw);
    e_jac_world.update(ew);
    ASSERT_LE(ew, kTol) << "WORLD Jacobian at sample " << s;
    // single-chain path
    compute_frame_jacobian(model_, data_one, q, tip, ReferenceFrame::LocalWorldAligned, J1);
    const double e1 = std::max(jac_diff(rotate_rows(Rbt, J1), Jb),
                               max_abs_diff(oMb.actInv(data_one.oMf[tip]).translation, bMt.translation));
    e_one.update(e1);
    ASSERT_LE(e1, kTol) << "compute_frame_jacobian at sample " << s;
  }
  const std::string label = c.model + " " + c.base + "->" + c.tip;
  for (const MaxError* e : {&e_pose_tip, &e_jac_tip, &e_pose_seg, &e_jac_seg, &e_jac_local, &e_jac_world, &e_one})
    e->print(label);
}

// The chain must really move: a sanity check that the comparison above is not between two constants.
TEST_P(KdlOracle, ChainIsNotDegenerate) {
  std::uint64_t seed = GetParam().seed;
  VectorX q0(model_.nq), q1(model_.nq);
  random_configuration(model_, seed, q0);
  random_configuration(model_, seed, q1);
  const SE3 a = pose_from12(chain_->fk(kdl_q(q0))), b = pose_from12(chain_->fk(kdl_q(q1)));
  EXPECT_GT((a.translation - b.translation).norm(), 1e-3);
  const Matrix6X J = kdl_jacobian(kdl_q(q0), -1);
  for (size_t k = 0; k < kdl_to_sinew_v_.size(); ++k) EXPECT_GT(J.col(kdl_to_sinew_v_[k]).norm(), 1e-6) << k;
}

INSTANTIATE_TEST_SUITE_P(oracle_kdl, KdlOracle,
                         testing::Values(KdlCase{"ur5_robot", "world", "ee_link", 6, 1001},
                                         KdlCase{"ur5_robot", "base_link", "ee_link", 6, 1002},
                                         KdlCase{"ur5_robot", "shoulder_link", "wrist_3_link", 5, 1003},
                                         KdlCase{"panda", "panda_link0", "panda_hand", 7, 2001},
                                         KdlCase{"panda", "panda_link2", "panda_hand_tcp", 5, 2002},
                                         KdlCase{"panda", "panda_link0", "panda_leftfinger", 8, 2003}),
                         kdl_case_name);

}  // namespace
}  // namespace sinew::oracle
