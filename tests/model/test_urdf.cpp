// SPDX-License-Identifier: BSD-3-Clause
// URDF loading: every bundled model loads; bad input gives an error naming file, element, problem.
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>

#include "sinew/error.hpp"
#include "sinew/model/urdf.hpp"

using namespace sinew;

namespace {
std::string models(const std::string& f) { return std::string(SINEW_MODELS_DIR) + "/" + f; }

// A two-link arm with one fixed tool frame; pieces are replaced to make it bad.
const std::string kJoint1 = R"(<joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>
  <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="10" velocity="2"/>
  <dynamics damping="0.1" friction="0.2"/></joint>)";
const std::string kInertial = R"(<inertial><origin xyz="0 0 0.2" rpy="0.1 0.2 0.3"/><mass value="2"/>
  <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.05"/></inertial>)";

std::string arm(const std::string& joint1 = kJoint1, const std::string& inertial = kInertial) {
  return R"(<robot name="arm"><link name="base"/><link name="l1">)" + inertial + R"(</link>
  <link name="l2"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  <visual><origin xyz="0 0 0.1"/><geometry><box size="0.1 0.2 0.3"/></geometry></visual>
  <collision><geometry><mesh filename="package://arm/l2.stl" scale="1 1 2"/></geometry></collision></link>
  <link name="tool"/>)" + joint1 + R"(
  <joint name="j2" type="continuous"><parent link="l1"/><child link="l2"/><origin xyz="0 0 0.4"/><axis xyz="0 1 0"/></joint>
  <joint name="tool_joint" type="fixed"><parent link="l2"/><child link="tool"/><origin xyz="0 0 0.3"/></joint></robot>)";
}

void expect_error(const std::string& xml, const std::string& must_contain, UrdfOptions opt = {}) {
  try {
    load_urdf_string(xml, opt, "test.urdf");
    FAIL() << "no error; expected one containing '" << must_contain << "'";
  } catch (const ModelError& e) {
    const std::string msg = e.what();
    std::cout << "  message: " << msg << "\n";
    EXPECT_NE(msg.find("test.urdf"), std::string::npos) << msg;
    EXPECT_NE(msg.find(must_contain), std::string::npos) << msg;
  }
}
}  // namespace

TEST(Urdf, SmallArmStructure) {
  const Model m = load_urdf_string(arm());
  EXPECT_EQ(m.nq, 2);
  EXPECT_EQ(m.nv, 2);
  EXPECT_EQ(m.njoints(), 3);
  EXPECT_EQ(m.joints[1].type, JointType::RevoluteZ);
  EXPECT_EQ(m.joints[2].type, JointType::RevoluteY);
  EXPECT_TRUE(m.joints[2].unbounded);
  EXPECT_EQ(m.joints[2].parent, 1);
  EXPECT_DOUBLE_EQ(m.lower_position_limit[0], -1);
  EXPECT_TRUE(std::isinf(m.upper_position_limit[1]));
  EXPECT_DOUBLE_EQ(m.damping[0], 0.1);
  EXPECT_DOUBLE_EQ(m.friction[0], 0.2);
  EXPECT_DOUBLE_EQ(m.effort_limit[0], 10);
  EXPECT_DOUBLE_EQ(m.velocity_limit[0], 2);
  // the fixed tool is merged into l2's joint but kept as frames
  const int tool = m.frame_id("tool");
  EXPECT_EQ(m.frames[tool].parent_joint, 2);
  EXPECT_NEAR(m.frames[tool].placement.translation.z(), 0.3, 1e-15);
  EXPECT_EQ(m.frames[m.frame_id("tool_joint")].type, FrameType::FixedJoint);
  EXPECT_NEAR(m.total_mass(), 3.0, 1e-15);
  // inertial origin with rotation: the centre of mass lands at the origin's xyz
  EXPECT_LT((m.inertias[1].lever - Vector3(0, 0, 0.2)).norm(), 1e-15);
  EXPECT_NEAR(m.inertias[1].inertia.trace(), 0.25, 1e-14);  // trace is rotation invariant
  ASSERT_EQ(m.geometries.size(), 2u);
  EXPECT_EQ(m.geometries[0].shape, Geometry::Shape::Box);
  EXPECT_LT((m.geometries[0].size - Vector3(0.1, 0.2, 0.3)).norm(), 1e-15);
  EXPECT_EQ(m.geometries[1].mesh, "package://arm/l2.stl");
  EXPECT_TRUE(m.geometries[1].collision);
  EXPECT_DOUBLE_EQ(m.geometries[1].mesh_scale.z(), 2.0);
}

TEST(Urdf, EveryBundledModelLoads) {
  struct Expect {
    const char* file;
    int nq, nv;
  };
  for (const Expect& e : {Expect{"ur5_robot.urdf", 6, 6}, Expect{"panda.urdf", 9, 9}, Expect{"solo12.urdf", 12, 12},
                          Expect{"go2.urdf", 12, 12}, Expect{"talos_reduced.urdf", 32, 32},
                          Expect{"double_pendulum_simple.urdf", 2, 2}, Expect{"simple_humanoid_classical.urdf", 29, 29}}) {
    const Model m = load_urdf(models(e.file));
    EXPECT_EQ(m.nq, e.nq) << e.file;
    EXPECT_EQ(m.nv, e.nv) << e.file;
    const Model ff = load_urdf(models(e.file), {.free_flyer = true});
    EXPECT_EQ(ff.nq, e.nq + 7) << e.file;
    EXPECT_EQ(ff.nv, e.nv + 6) << e.file;
    EXPECT_EQ(ff.joints[1].type, JointType::FreeFlyer);
    EXPECT_NEAR(ff.total_mass(), m.total_mass(), 1e-12);
  }
}

TEST(Urdf, ReferenceMassesOfTheBenchmarkModels) {
  // Reference: mass of the moving bodies (the fixed base excluded) is 16.9939 kg for ur5
  const Model ur5 = load_urdf(models("ur5_robot.urdf"));
  EXPECT_NEAR(ur5.total_mass() - ur5.inertias[0].mass, 16.9939, 1e-4);
  const Model talos = load_urdf(models("talos_reduced.urdf"), {.free_flyer = true});
  EXPECT_NEAR(talos.total_mass(), 90.2722, 1e-4);
}

TEST(Urdf, PandaMimicIsKept) {
  const Model m = load_urdf(models("panda.urdf"));
  ASSERT_EQ(m.mimics.size(), 1u);
  EXPECT_EQ(m.joints[m.mimics[0].joint].name, "panda_finger_joint2");
  EXPECT_EQ(m.joints[m.mimics[0].mimicked].name, "panda_finger_joint1");
}

TEST(Urdf, TalosInertiaWarningAndStrict) {
  const Model m = load_urdf(models("talos_reduced.urdf"));
  bool found = false;
  for (const auto& w : m.warnings) found = found || w.find("gripper_left_motor_single_link") != std::string::npos;
  EXPECT_TRUE(found);
  EXPECT_THROW(load_urdf(models("talos_reduced.urdf"), {.strict = true}), ModelError);
}

TEST(UrdfErrors, MissingFile) {
  try {
    load_urdf("/nonexistent/robot.urdf");
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/robot.urdf"), std::string::npos);
  }
}

TEST(UrdfErrors, NotXml) { expect_error("this is not xml <robot", "<robot>"); }
TEST(UrdfErrors, Empty) { expect_error("", "<robot>"); }

TEST(UrdfErrors, MissingParentLink) {
  expect_error(arm(R"(<joint name="j1" type="revolute"><parent link="nowhere"/><child link="l1"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>)"),
               "nowhere");
}

TEST(UrdfErrors, DuplicateLinkNames) {
  std::string xml = arm();
  xml.replace(xml.find("<link name=\"tool\"/>"), 19, "<link name=\"l1\"/>");
  expect_error(xml, "l1");
}

TEST(UrdfErrors, UnknownJointType) {
  expect_error(arm(R"(<joint name="j1" type="hinge"><parent link="base"/><child link="l1"/></joint>)"), "j1");
}

TEST(UrdfErrors, ZeroLengthAxis) {
  expect_error(arm(R"(<joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>
    <axis xyz="0 0 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>)"),
               "joint 'j1'");
}

TEST(UrdfErrors, NaNAndInfinity) {
  expect_error(arm(R"(<joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>
    <origin xyz="0 nan 0"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>)"),
               "nan");  // urdfdom names the value it cannot read
  expect_error(arm(kJoint1, R"(<inertial><mass value="1"/><inertia ixx="inf" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>)"),
               "ixx");
}

TEST(UrdfErrors, NegativeMass) {
  expect_error(arm(kJoint1, R"(<inertial><mass value="-1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>)"),
               "link 'l1' <inertial>");
}

TEST(UrdfErrors, IndefiniteInertia) {
  expect_error(arm(kJoint1, R"(<inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="-1"/></inertial>)"),
               "positive semi-definite");
}

TEST(UrdfErrors, TriangleInequalityIsAWarningOrAnError) {
  const std::string bad = arm(kJoint1, R"(<inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="3"/></inertial>)");
  const Model m = load_urdf_string(bad);
  ASSERT_EQ(m.warnings.size(), 1u);
  EXPECT_NE(m.warnings[0].find("triangle inequality"), std::string::npos);
  expect_error(bad, "triangle inequality", {.strict = true});
}

TEST(UrdfErrors, Cycle) {
  // l1 -> l2 -> l1: no link is the root
  const std::string xml = R"(<robot name="c"><link name="l1"/><link name="l2"/>
    <joint name="a" type="fixed"><parent link="l1"/><child link="l2"/></joint>
    <joint name="b" type="fixed"><parent link="l2"/><child link="l1"/></joint></robot>)";
  expect_error(xml, "");
}

TEST(UrdfErrors, LimitsReversed) {
  expect_error(arm(R"(<joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>
    <axis xyz="0 0 1"/><limit lower="1" upper="-1" effort="1" velocity="1"/></joint>)"),
               "lower");
}

TEST(UrdfErrors, MimicOfMissingJoint) {
  expect_error(arm(R"(<joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/><mimic joint="ghost"/></joint>)"),
               "ghost");
}

TEST(UrdfErrors, DisconnectedLink) {
  std::string xml = arm();
  xml.replace(xml.find("<link name=\"tool\"/>"), 19, "<link name=\"tool\"/><link name=\"island\"/>");
  expect_error(xml, "");
}
