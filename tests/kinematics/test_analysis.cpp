// SPDX-License-Identifier: BSD-3-Clause
// Manipulability, condition number, ellipsoid against an SVD; singularity classes on the UR5.
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <numbers>

#include "sinew/error.hpp"
#include "sinew/kinematics/analysis.hpp"
#include "sinew/kinematics/jacobian.hpp"
#include "sinew/model/builder.hpp"
#include "sinew/model/urdf.hpp"

using namespace sinew;
constexpr double pi = std::numbers::pi;

namespace {
Model ur5() { return load_urdf(std::string(SINEW_MODELS_DIR) + "/ur5_robot.urdf"); }
SingularityReport classify(const Model& m, const VectorX& q) {
  Data d(m);
  compute_joint_jacobians(m, d, q);
  return classify_singularity(m, d, m.frame_id("tool0"));
}
}  // namespace

TEST(Analysis, MatchesSvd) {
  const Model m = load_urdf(std::string(SINEW_MODELS_DIR) + "/panda.urdf");
  Data d(m);
  for (std::uint64_t s = 0; s < 20; ++s) {
    const VectorX q = random_configuration(m, s);
    compute_joint_jacobians(m, d, q);
    MatrixX J(6, m.nv);
    frame_jacobian(m, d, m.frame_id("panda_hand"), ReferenceFrame::LocalWorldAligned, J);
    const Eigen::JacobiSVD<MatrixX> svd(J, Eigen::ComputeThinU);
    const VectorX sv = svd.singularValues();
    EXPECT_NEAR(manipulability(J), sv.prod(), 1e-10 * sv.prod());
    EXPECT_NEAR(manipulability(J), std::sqrt((J * J.transpose()).determinant()), 1e-9 * sv.prod());
    EXPECT_NEAR(condition_number(J), sv[0] / sv[5], 1e-6 * sv[0] / sv[5]);
    const Ellipsoid e = manipulability_ellipsoid(J);
    EXPECT_EQ(e.dim, 6);
    for (int i = 0; i < 6; ++i) {
      EXPECT_NEAR(e.lengths[i], sv[i], 1e-8);
      // axis i is the i-th left singular vector, up to sign, where singular values are distinct
      EXPECT_NEAR(std::abs(e.axes.col(i).dot(svd.matrixU().col(i))), 1.0, 1e-6);
    }
    // position part only (3 x n) works too
    EXPECT_NEAR(manipulability(J.topRows<3>()), Eigen::JacobiSVD<MatrixX>(J.topRows<3>()).singularValues().prod(), 1e-10);
  }
}

TEST(Analysis, UR5RegularConfiguration) {
  const VectorX q = (VectorX(6) << 0.3, -1.2, 1.4, -0.8, 1.1, 0.4).finished();
  const SingularityReport r = classify(ur5(), q);
  EXPECT_EQ(r.type, SingularityType::Regular);
  EXPECT_GT(r.sigma_min, 1e-3 * r.sigma_max);
}

TEST(Analysis, UR5ElbowStretchedIsBoundary) {
  // elbow straight (q3 = 0) with the wrist bent away from the other singularities
  const VectorX q = (VectorX(6) << 0.3, -0.7, 0.0, -0.9, 1.2, 0.4).finished();
  const SingularityReport r = classify(ur5(), q);
  EXPECT_EQ(r.type, SingularityType::Boundary) << singularity_type_name(r.type);
  EXPECT_LT(r.sigma_min, 1e-9);
}

TEST(Analysis, UR5WristAlignedAxes) {
  // q5 = 0 puts the axes of joints 4 and 6 parallel; with the UR wrist geometry they are on one line
  // only when... the classification must at least detect the rank loss and report the lost direction.
  const VectorX q = (VectorX(6) << 0.3, -1.2, 1.4, -0.8, 0.0, 0.4).finished();
  const SingularityReport r = classify(ur5(), q);
  EXPECT_NE(r.type, SingularityType::Regular);
  EXPECT_LT(r.sigma_min, 1e-9);
  EXPECT_NEAR(r.lost_direction.norm(), 1.0, 1e-12);
}

TEST(Analysis, CollinearAxesAreAlignedAxes) {
  // a planar 3R arm folded so that joint 3's axis passes through joint 1's: parallel identical columns
  ModelBuilder b("planar3");
  int f = b.add_joint(0, JointType::Revolute, "j1", SE3::Identity(), Vector3::UnitZ());
  f = b.add_joint(f, JointType::Revolute, "j2", SE3(Matrix3::Identity(), Vector3(1, 0, 0)), Vector3::UnitZ());
  f = b.add_joint(f, JointType::Revolute, "j3", SE3(Matrix3::Identity(), Vector3(1, 0, 0)), Vector3::UnitZ());
  b.add_frame(f, FrameType::Operational, "tip", SE3(Matrix3::Identity(), Vector3(0.5, 0, 0)));
  const Model m = b.build();
  Data d(m);
  compute_joint_jacobians(m, d, (VectorX(3) << 0.2, pi, 0.7).finished());
  const SingularityReport r = classify_singularity(m, d, m.frame_id("tip"));
  EXPECT_EQ(r.type, SingularityType::AlignedAxes);
  EXPECT_EQ(r.joint_a, 1);
  EXPECT_EQ(r.joint_b, 3);
}

TEST(SingularityPath, ElbowStretchingEndsAtTheBoundary) {
  const Model m = load_urdf(std::string(SINEW_MODELS_DIR) + "/ur5_robot.urdf");
  const int tool = m.frame_id("tool0");
  VectorX q0(6), q1(6);
  q0 << 0.0, -1.2, 1.4, -0.5, 1.2, 0.2;
  q1 = q0;
  q1[2] = 0.0;  // elbow straight: the arm stretched, upper arm and forearm on one line
  const auto path = singularity_report_along(m, tool, q0, q1, 20);
  ASSERT_EQ(path.size(), 21u);
  EXPECT_EQ(path.front().report.type, SingularityType::Regular);
  EXPECT_EQ(path.back().report.type, SingularityType::Boundary);
  EXPECT_LT(path.back().report.manipulability, 1e-6 * path.front().report.manipulability + 1e-12);
  EXPECT_GT(path.back().condition_number, 1e6);
  // the elbow opening monotonically lowers the manipulability over the last part of the path
  for (size_t k = 15; k + 1 < path.size(); ++k)
    EXPECT_GT(path[k].report.manipulability, path[k + 1].report.manipulability) << k;
  EXPECT_DOUBLE_EQ(path[10].s, 0.5);
  EXPECT_THROW(singularity_report_along(m, tool, q0, q1, 0), ArgumentError);
}
