// SPDX-License-Identifier: BSD-3-Clause
// URDF robot on a ground plane (sim/urdf_scene.hpp): shape conversion and a bundled robot that
// falls onto the plane and comes to rest.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "sinew/sim/simulator.hpp"
#include "sinew/sim/urdf_scene.hpp"

namespace sinew::sim {
namespace {

TEST(UrdfScene, PrimitiveShapes) {
  const std::string path = testing::TempDir() + "/sinew_urdf_scene.urdf";
  std::FILE* f = std::fopen(path.c_str(), "w");
  ASSERT_TRUE(f);
  std::fputs(R"(<robot name="shapes"><link name="base">
      <inertial><mass value="2"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial>
      <collision name="b"><origin xyz="0 0 0.1"/><geometry><box size="0.2 0.4 0.6"/></geometry></collision>
      <collision name="c"><geometry><cylinder radius="0.05" length="0.3"/></geometry></collision>
      <collision name="s"><geometry><sphere radius="0.07"/></geometry></collision>
      <collision name="m"><geometry><mesh filename="missing.stl"/></geometry></collision>
    </link></robot>)", f);
  std::fclose(f);
  const Scene s = scene_from_urdf(path);
  std::filesystem::remove(path);
  ASSERT_EQ(s.geoms.size(), 5u);  // ground + 4
  EXPECT_EQ(s.geoms[0].shape, contact::Shape::Plane);
  EXPECT_EQ(s.geoms[1].shape, contact::Shape::Box);
  EXPECT_TRUE(s.geoms[1].size.isApprox(Vector3(0.1, 0.2, 0.3)));
  EXPECT_DOUBLE_EQ(s.geoms[1].placement.translation.z(), 0.1);
  EXPECT_EQ(s.geoms[2].shape, contact::Shape::Cylinder);
  EXPECT_TRUE(s.geoms[2].size.isApprox(Vector3(0.05, 0.15, 0)));
  EXPECT_EQ(s.geoms[3].shape, contact::Shape::Sphere);
  EXPECT_DOUBLE_EQ(s.geoms[3].size[0], 0.07);
  // the unreadable mesh: the link's equivalent-inertia box, a^2 = 6 (I2 + I3 - I1) / m = 0.3
  EXPECT_EQ(s.geoms[4].shape, contact::Shape::Box);
  EXPECT_NEAR(s.geoms[4].size[0], 0.5 * std::sqrt(0.3), 1e-12);
  EXPECT_FALSE(s.warnings.empty());
  EXPECT_EQ(s.model.joints[1].type, JointType::FreeFlyer);
  EXPECT_DOUBLE_EQ(s.q0[2], 0.5);
}

TEST(UrdfScene, BundledRobotFallsAndComesToRest) {
  Scene s = scene_from_urdf(std::string(SINEW_MODELS_DIR) + "/go2.urdf");
  s.options.solver.type = contact::SolverType::PGS;
  Simulator sim(s);
  EXPECT_EQ(sim.run(5.0), StepStatus::Running) << sim.status_message();
  std::printf("[ go2 urdf ] base z %.4f, |v| %.2e, %d contacts, max penetration %.2e\n", sim.q()[2], sim.v().norm(),
              sim.ncontacts(), sim.max_penetration());
  EXPECT_GT(sim.q()[2], 0.0);  // on the plane, not through it
  EXPECT_LT(sim.q()[2], 0.5);  // it fell
  EXPECT_LT(sim.v().norm(), 1e-6);
  EXPECT_GT(sim.ncontacts(), 0);
  EXPECT_LT(sim.max_penetration(), 5e-3);
}

}  // namespace
}  // namespace sinew::sim
