// SPDX-License-Identifier: BSD-3-Clause
// Debug builds (and SINEW_DEBUG_CHECKS) check sizes and indices on the control path and abort with
// a message naming the function. A Release build skips this test (its bindings and CLI check
// before they call); the Debug + sanitizer job of scripts/test.sh runs it.
#include <gtest/gtest.h>

#include "dyn_cases.hpp"
#include "sinew/dynamics/aba.hpp"
#include "sinew/dynamics/crba.hpp"
#include "sinew/dynamics/rnea.hpp"
#include "sinew/error.hpp"
#include "sinew/kinematics/center_of_mass.hpp"
#include "sinew/kinematics/forward.hpp"
#include "sinew/kinematics/jacobian.hpp"
#include "sinew/model/configuration.hpp"

using namespace sinew;

TEST(DebugChecksDeathTest, WrongSizesAbortWithTheFunctionName) {
  if (!debug_checks_enabled()) GTEST_SKIP() << "library built with NDEBUG: no debug checks";
  const Model m = test::load_case({"panda.urdf", false});
  Data d(m);
  const VectorX q = neutral(m), v = VectorX::Zero(m.nv), short_v = VectorX::Zero(m.nv - 1);
  EXPECT_DEATH(rnea(m, d, q, short_v, v), "rnea: a velocity-sized argument");
  EXPECT_DEATH(aba(m, d, VectorX::Zero(m.nq + 1), v, v), "aba: q has");
  const Model other = test::load_case({"ur5_robot.urdf", false});
  Data d_other(other);
  EXPECT_DEATH(crba(m, d_other, q), "crba: Data of another model");
}

TEST(DebugChecksDeathTest, KinematicsAndConfigurationSpaceAreChecked) {
  if (!debug_checks_enabled()) GTEST_SKIP() << "library built with NDEBUG: no debug checks";
  const Model m = test::load_case({"ur5_robot.urdf", false});
  Data d(m);
  const VectorX q = neutral(m), v = VectorX::Zero(m.nv);
  EXPECT_DEATH(forward_kinematics(m, d, VectorX::Zero(m.nq + 2)), "forward_kinematics: q has");
  EXPECT_DEATH(forward_kinematics(m, d, q, VectorX::Zero(m.nv + 1)), "forward_kinematics: a velocity-sized");
  EXPECT_DEATH(center_of_mass(m, d, VectorX::Zero(1)), "center_of_mass: q has");
  EXPECT_DEATH(update_frame_placement(m, d, m.nframes()), "update_frame_placement: frame index");
  MatrixX J(6, m.nv + 1);
  compute_joint_jacobians(m, d, q);
  EXPECT_DEATH(frame_jacobian(m, d, 1, ReferenceFrame::World, J), "frame_jacobian: J must be 6 x nv");
  VectorX out(m.nq);
  EXPECT_DEATH(integrate(m, q, VectorX::Zero(m.nv + 3), out), "integrate: a velocity-sized");
  Model unfinalized = m;
  unfinalized.origin_inertias.clear();
  EXPECT_DEATH(rnea(unfinalized, d, q, v, v), "rnea: Model not finalized");
}
