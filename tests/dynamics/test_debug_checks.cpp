// Debug builds check sizes on the control path and abort with a message naming the function
// (DESIGN.md "Errors"). Release builds (CI's) skip this test: there the bindings and the CLI check.
#include <gtest/gtest.h>

#include "dyn_cases.hpp"
#include "sinew/dynamics/aba.hpp"
#include "sinew/dynamics/crba.hpp"
#include "sinew/dynamics/rnea.hpp"
#include "sinew/error.hpp"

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
