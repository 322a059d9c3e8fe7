// SPDX-License-Identifier: BSD-3-Clause
// Kinematics against finite differences through integrate(), on every bundled model (free-flyer
// variants included): Jacobians in all three conventions, their time derivative, velocities,
// accelerations, centre of mass and its Jacobian.
#include <gtest/gtest.h>

#include "sinew/kinematics/center_of_mass.hpp"
#include "sinew/kinematics/forward.hpp"
#include "sinew/kinematics/jacobian.hpp"
#include "sinew/model/urdf.hpp"
#include "sinew/spatial/se3_lie.hpp"

using namespace sinew;

namespace {
struct Case {
  std::string file;
  bool free_flyer;
};
std::vector<Case> cases() {
  std::vector<Case> out;
  for (const char* f : {"ur5_robot.urdf", "panda.urdf", "solo12.urdf", "go2.urdf", "talos_reduced.urdf",
                        "double_pendulum_simple.urdf", "simple_humanoid_classical.urdf"})
    for (bool ff : {false, true}) out.push_back({f, ff});
  return out;
}
Model load(const Case& c) { return load_urdf(std::string(SINEW_MODELS_DIR) + "/" + c.file, {.free_flyer = c.free_flyer}); }
VectorX random_v(int n, std::uint64_t seed) {
  VectorX v(n);
  for (int i = 0; i < n; ++i) v[i] = 2 * uniform01(seed) - 1;
  return v;
}
SE3 frame_pose(const Model& m, Data& d, const VectorX& q, int f) {
  forward_kinematics(m, d, q);
  return update_frame_placement(m, d, f);
}
// The three conventions of a frame velocity from its pose derivative (LOCAL twist = log of the increment).
Vector6 convert_local(const SE3& oMf, const Vector6& local, ReferenceFrame rf) {
  if (rf == ReferenceFrame::Local) return local;
  const Motion l(local);
  if (rf == ReferenceFrame::LocalWorldAligned) {
    Vector6 out;
    out << oMf.rotation * l.linear, oMf.rotation * l.angular;
    return out;
  }
  return oMf.act(l).vector();
}
// Frames spread over the model: every 5th one and the last.
std::vector<int> some_frames(const Model& m) {
  std::vector<int> fs;
  for (int f = 1; f < m.nframes(); f += 5) fs.push_back(f);
  fs.push_back(m.nframes() - 1);
  return fs;
}
}  // namespace

class KinematicsOnModel : public ::testing::TestWithParam<Case> {};

TEST_P(KinematicsOnModel, FrameJacobiansMatchFiniteDifferences) {
  const Model m = load(GetParam());
  Data d(m), dfd(m);
  const double h = 1e-6;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const VectorX q = random_configuration(m, seed);
    compute_joint_jacobians(m, d, q);
    update_frame_placements(m, d);
    for (int f : some_frames(m)) {
      for (ReferenceFrame rf : {ReferenceFrame::Local, ReferenceFrame::World, ReferenceFrame::LocalWorldAligned}) {
        MatrixX J(6, m.nv), Jfd(6, m.nv), Jc(6, m.nv);
        frame_jacobian(m, d, f, rf, J);
        const SE3 M0 = d.oMf[f];
        for (int k = 0; k < m.nv; ++k) {
          const VectorX e = h * VectorX::Unit(m.nv, k);
          const SE3 Mp = frame_pose(m, dfd, integrate(m, q, e), f);
          const SE3 Mm = frame_pose(m, dfd, integrate(m, q, -e), f);
          const Vector6 local = (log6(M0.actInv(Mp)).vector() - log6(M0.actInv(Mm)).vector()) / (2 * h);
          Jfd.col(k) = convert_local(M0, local, rf);
        }
        EXPECT_LT((J - Jfd).norm(), 1e-6 * (1 + J.norm())) << GetParam().file << " frame " << m.frames[f].name;
        Data dc(m);
        compute_frame_jacobian(m, dc, q, f, rf, Jc);
        EXPECT_LT((Jc - J).norm(), 1e-13);
        EXPECT_TRUE(dc.oMf[f].isApprox(M0, 1e-14));
      }
    }
  }
}

TEST_P(KinematicsOnModel, VelocitiesAndAccelerationsMatchJacobians) {
  const Model m = load(GetParam());
  Data d(m);
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const VectorX q = random_configuration(m, seed);
    const VectorX v = random_v(m.nv, seed + 100), a = random_v(m.nv, seed + 200);
    compute_joint_jacobians_time_variation(m, d, q, v);
    Data da(m);
    forward_kinematics(m, da, q, v, a);
    for (int f : some_frames(m)) {
      for (ReferenceFrame rf : {ReferenceFrame::Local, ReferenceFrame::World, ReferenceFrame::LocalWorldAligned}) {
        MatrixX J(6, m.nv), dJ(6, m.nv);
        frame_jacobian(m, d, f, rf, J);
        frame_jacobian_time_variation(m, d, f, rf, dJ);
        EXPECT_LT((frame_velocity(m, d, f, rf).vector() - J * v).norm(), 1e-12 * (1 + (J * v).norm()));
        // spatial acceleration in the same convention: d/dt (J v) = J a + dJ v.  For WORLD and LOCAL this is
        // the spatial acceleration; for LOCAL_WORLD_ALIGNED the derivative of the world-aligned twist is the
        // classical (point) linear acceleration and the angular acceleration.
        Vector6 expected = J * a + dJ * v;
        Vector6 got = rf == ReferenceFrame::LocalWorldAligned ? frame_classical_acceleration(m, da, f, rf).vector()
                                                              : frame_acceleration(m, da, f, rf).vector();
        EXPECT_LT((got - expected).norm(), 1e-11 * (1 + expected.norm())) << m.frames[f].name;
      }
    }
  }
}

TEST_P(KinematicsOnModel, JacobianTimeVariationMatchesFiniteDifferences) {
  const Model m = load(GetParam());
  Data d(m), dp(m), dm(m);
  const double h = 1e-6;
  const VectorX q = random_configuration(m, 9), v = random_v(m.nv, 9);
  compute_joint_jacobians_time_variation(m, d, q, v);
  compute_joint_jacobians(m, dp, integrate(m, q, h * v));
  compute_joint_jacobians(m, dm, integrate(m, q, -h * v));
  for (int f : some_frames(m)) {
    for (ReferenceFrame rf : {ReferenceFrame::Local, ReferenceFrame::World, ReferenceFrame::LocalWorldAligned}) {
      MatrixX dJ(6, m.nv), Jp(6, m.nv), Jm(6, m.nv);
      frame_jacobian_time_variation(m, d, f, rf, dJ);
      frame_jacobian(m, dp, f, rf, Jp);
      frame_jacobian(m, dm, f, rf, Jm);
      const MatrixX fd = (Jp - Jm) / (2 * h);
      EXPECT_LT((dJ - fd).norm(), 1e-6 * (1 + fd.norm())) << m.frames[f].name;
    }
  }
}

TEST_P(KinematicsOnModel, CenterOfMassAndItsJacobian) {
  const Model m = load(GetParam());
  Data d(m), dfd(m);
  const double h = 1e-6;
  const VectorX q = random_configuration(m, 4), v = random_v(m.nv, 4);
  const Vector3 c = center_of_mass(m, d, q, v);
  // direct weighted sum over bodies
  Vector3 sum = Vector3::Zero();
  for (int i = 0; i < m.njoints(); ++i) sum += m.inertias[i].mass * d.oMi[i].act(m.inertias[i].lever);
  EXPECT_LT((c - sum / m.total_mass()).norm(), 1e-13);
  const Vector3 vc = d.vcom;
  const Matrix3X Jc = jacobian_center_of_mass(m, d, q);
  EXPECT_LT((Jc * v - vc).norm(), 1e-12 * (1 + vc.norm()));
  for (int k = 0; k < m.nv; ++k) {
    const VectorX e = h * VectorX::Unit(m.nv, k);
    const Vector3 cp = center_of_mass(m, dfd, integrate(m, q, e));  // copies: the call returns a view into Data
    const Vector3 cm = center_of_mass(m, dfd, integrate(m, q, -e));
    const Vector3 fd = (cp - cm) / (2 * h);
    EXPECT_LT((Jc.col(k) - fd).norm(), 1e-8) << k;
  }
}

TEST_P(KinematicsOnModel, JointJacobianColumnsAreWorldMotions) {
  const Model m = load(GetParam());
  Data d(m);
  const VectorX q = random_configuration(m, 2);
  compute_joint_jacobians(m, d, q);
  const Matrix6X J1 = d.J;
  forward_kinematics(m, d, q);
  compute_joint_jacobians(m, d);  // from placements only
  EXPECT_LT((d.J - J1).norm(), 1e-15);
  // the last joint's WORLD Jacobian equals data.J on its supports
  const int last = m.njoints() - 1;
  MatrixX J(6, m.nv);
  joint_jacobian(m, d, last, ReferenceFrame::World, J);
  for (int s : m.supports[last])
    for (int k = m.joints[s].idx_v; k < m.joints[s].idx_v + m.joints[s].nv; ++k) EXPECT_EQ(J.col(k), J1.col(k));
}

INSTANTIATE_TEST_SUITE_P(AllModels, KinematicsOnModel, ::testing::ValuesIn(cases()),
                         [](const auto& info) {
                           std::string n = info.param.file.substr(0, info.param.file.find('.'));
                           return n + (info.param.free_flyer ? "_ff" : "");
                         });
