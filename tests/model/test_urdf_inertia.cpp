// SPDX-License-Identifier: BSD-3-Clause
// Inertias that real robot descriptions carry: zero up to rounding (loads as zero), slightly
// indefinite (repaired with a warning, refused under strict loading), and plainly indefinite
// (refused), against their eigenvalues computed here.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <string>

#include "sinew/error.hpp"
#include "sinew/model/urdf.hpp"

namespace sinew {
namespace {

std::string one_link(const std::string& inertia) {
  return "<robot name=\"r\"><link name=\"base\"/><link name=\"b\"><inertial><mass value=\"0.1\"/>" + inertia +
         "</inertial></link><joint name=\"j\" type=\"revolute\"><parent link=\"base\"/><child link=\"b\"/>"
         "<axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint></robot>";
}

Matrix3 link_inertia(const Model& m) { return m.inertias.back().inertia; }

TEST(UrdfInertia, ZeroUpToRoundingLoadsSilently) {
  // principal moments -1.4e-20, 0, 1.4e-20
  const Model m = load_urdf_string(one_link("<inertia ixx=\"0\" ixy=\"1.4e-20\" ixz=\"0\" iyy=\"0\" iyz=\"0\" izz=\"0\"/>"));
  EXPECT_TRUE(m.warnings.empty());
  EXPECT_GE(Eigen::SelfAdjointEigenSolver<Matrix3>(link_inertia(m)).eigenvalues().minCoeff(), 0.0);
}

TEST(UrdfInertia, SlightlyIndefiniteIsRepairedWithAWarningAndRefusedWhenStrict) {
  // moments -3.5e-8, 3.5e-8, 9.1e-8 (a rotated diag): ixx = iyy = 0 with ixy = 3.5e-8, izz = 9.1e-8
  const std::string xml = one_link("<inertia ixx=\"0\" ixy=\"3.5e-8\" ixz=\"0\" iyy=\"0\" iyz=\"0\" izz=\"9.1e-8\"/>");
  const Model m = load_urdf_string(xml);
  ASSERT_FALSE(m.warnings.empty());
  EXPECT_NE(m.warnings.front().find("negative moments set to 0"), std::string::npos) << m.warnings.front();
  const Vector3 e = Eigen::SelfAdjointEigenSolver<Matrix3>(link_inertia(m)).eigenvalues();
  EXPECT_NEAR(e[0], 0.0, 1e-20);
  EXPECT_NEAR(e[1], 3.5e-8, 1e-20);
  EXPECT_NEAR(e[2], 9.1e-8, 1e-20);
  UrdfOptions strict;
  strict.strict = true;
  try {
    load_urdf_string(xml, strict);
    FAIL() << "strict loading accepted it";
  } catch (const ModelError& err) {
    EXPECT_NE(std::string(err.what()).find("not positive semi-definite"), std::string::npos) << err.what();
  }
}

TEST(UrdfInertia, DominantNegativeMomentIsRefused) {
  EXPECT_THROW(load_urdf_string(one_link("<inertia ixx=\"-1\" ixy=\"0\" ixz=\"0\" iyy=\"0.5\" iyz=\"0\" izz=\"0.5\"/>")), ModelError);
}

}  // namespace
}  // namespace sinew
