// SPDX-License-Identifier: BSD-3-Clause
// Replay pages: frames decimated to at most max_rate per second of recorded time (first and last
// kept), poses stored as x y z qx qy qz qw float32 in body order, shapes checked, the robot helper
// draws every joint and link of a UR5 with poses that are data.oMi, and the sample run writes both
// pages with a settled step response.
#include "sinew/report/replay.hpp"

#include <filesystem>

#include "page_util.hpp"
#include "sinew/error.hpp"
#include "sinew/kinematics/forward.hpp"
#include "sinew/model/urdf.hpp"
#include "tools/report_example.hpp"

namespace sinew::report {
namespace {

using test::decode;
using test::page_data;
using ReplayPage = test::FakeWebDir;

const std::string kUr5 = std::string(SINEW_MODELS_DIR) + "/ur5_robot.urdf";

TEST_F(ReplayPage, DecimatesToMaxRateAndKeepsTheLastFrame) {
  Replay r("decimation", 60.0);
  const int b = r.add_body("ball");
  r.add_shape(Shape::sphere(0.1, b));
  for (int k = 0; k <= 2000; ++k) {  // 2 s at 1 kHz
    VectorX pose(7);
    pose << 0.001 * k, 0, 0, 0, 0, 0, 1;
    r.add_frame(0.001 * k, pose);
  }
  EXPECT_LE(r.nframes(), 2 * 60 + 2);
  EXPECT_GE(r.nframes(), 2 * 50);
  const nlohmann::json d = page_data(r.html());
  const std::vector<double> t = decode<double>(d["t"]);
  const std::vector<float> p = decode<float>(d["poses"]);
  ASSERT_EQ(static_cast<int>(t.size()), r.nframes());
  ASSERT_EQ(p.size(), 7 * t.size());
  EXPECT_DOUBLE_EQ(t.front(), 0.0);
  EXPECT_DOUBLE_EQ(t.back(), 2.0);
  for (std::size_t k = 1; k + 1 < t.size(); ++k) EXPECT_GE(t[k] - t[k - 1], 1.0 / 60.0 - 1e-9) << k;
  for (std::size_t k = 0; k < t.size(); ++k) EXPECT_NEAR(p[7 * k], t[k], 1e-6) << "x of frame " << k;
}

TEST_F(ReplayPage, ShapesAndPosesInThePage) {
  Replay r("scene");
  const int a = r.add_body("a"), b = r.add_body("b");
  const SE3 X(Eigen::AngleAxisd(0.5, Vector3::UnitX()).toRotationMatrix(), Vector3(1, 2, 3));
  r.add_shape(Shape::box({0.1, 0.2, 0.3}, a, X, "#ff0000"));
  r.add_shape(Shape::cylinder(0.05, 0.4, b));
  r.add_shape(Shape::capsule(0.05, 0.0, b));
  r.add_shape(Shape::plane(1.0, 2.0));  // static
  const std::vector<SE3> poses = {X, SE3::Identity()};
  r.add_frame(0.0, poses);
  r.add_phase("contact", 0.5, 1.5);
  EXPECT_THROW(r.add_phase("backwards", 1.0, 0.5), ArgumentError);
  const nlohmann::json d = page_data(r.html());
  EXPECT_EQ(d["phases"], nlohmann::json::parse(R"([{"name": "contact", "t_start": 0.5, "t_end": 1.5}])"));
  EXPECT_EQ(d["bodies"], nlohmann::json::array({"a", "b"}));
  ASSERT_EQ(d["shapes"].size(), 4u);
  const auto& box = d["shapes"][0];
  EXPECT_EQ(box["type"], "box");
  EXPECT_EQ(box["body"], a);
  EXPECT_EQ(box["color"], "#ff0000");
  EXPECT_EQ(box["size"], nlohmann::json::array({0.1, 0.2, 0.3}));
  EXPECT_EQ(box["position"], nlohmann::json::array({1.0, 2.0, 3.0}));
  EXPECT_NEAR(box["quaternion"][0], std::sin(0.25), 1e-12);  // (x, y, z, w)
  EXPECT_NEAR(box["quaternion"][3], std::cos(0.25), 1e-12);
  EXPECT_EQ(d["shapes"][3]["body"], -1);
  EXPECT_EQ(d["shapes"][3]["type"], "plane");
  const std::vector<float> p = decode<float>(d["poses"]);
  ASSERT_EQ(p.size(), 14u);
  EXPECT_FLOAT_EQ(p[2], 3.0f);
  EXPECT_NEAR(p[3], std::sin(0.25), 1e-6);
  EXPECT_NEAR(p[6], std::cos(0.25), 1e-6);
  EXPECT_FLOAT_EQ(p[13], 1.0f) << "identity of body b";
}

TEST_F(ReplayPage, RefusesBadShapesAndFrames) {
  Replay r("bad");
  const int b = r.add_body("b");
  EXPECT_THROW(r.add_shape(Shape::sphere(0.1, 1)), ArgumentError) << "no body 1";
  EXPECT_THROW(r.add_shape(Shape::sphere(0.0, b)), ArgumentError);
  EXPECT_THROW(r.add_shape(Shape::box({0.1, -0.1, 0.1}, b)), ArgumentError);
  EXPECT_THROW(r.add_shape(Shape::sphere(0.1, b, SE3(), "red")), ArgumentError);
  Shape s = Shape::sphere(0.1, b);
  s.opacity = 0.0;
  EXPECT_THROW(r.add_shape(s), ArgumentError);
  EXPECT_THROW(r.add_frame(0.0, VectorX::Zero(6)), ArgumentError);
  const std::vector<SE3> two(2);
  EXPECT_THROW(r.add_frame(0.0, two), ArgumentError);
  const std::vector<SE3> one(1);
  r.add_frame(1.0, one);
  EXPECT_THROW(r.add_frame(0.5, one), ArgumentError) << "time going back";
  EXPECT_THROW(r.add_body("late"), ArgumentError) << "a body after the first frame";
  EXPECT_THROW(Replay("x", 0.0), ArgumentError);
}

TEST_F(ReplayPage, RobotHelperDrawsEveryJointAndLinkOfTheUr5) {
  const Model m = load_urdf(kUr5);
  Replay r("ur5");
  const int first = add_robot(r, m);
  EXPECT_EQ(first, 0);
  ASSERT_EQ(r.nbodies(), m.njoints());
  Data data(m);
  VectorX q(6);
  q << 0.1, -1.0, 1.2, -0.4, 1.0, 0.3;
  forward_kinematics(m, data, q);
  r.add_frame(0.0, data.oMi);
  const nlohmann::json d = page_data(r.html());
  int spheres = 0, cylinders = 0;
  for (const auto& s : d["shapes"]) {
    spheres += s["type"] == "sphere";
    cylinders += s["type"] == "cylinder";
    EXPECT_GE(s["body"].get<int>(), 0);
    EXPECT_LT(s["body"].get<int>(), m.njoints());
  }
  EXPECT_EQ(spheres, m.njoints() - 1) << "one per joint";
  // links between consecutive joints that are apart, plus one to the flange (tool0)
  int apart = 0;
  for (int i = 1; i < m.njoints(); ++i) apart += m.joints[static_cast<std::size_t>(i)].placement.translation.norm() > 1e-6;
  EXPECT_GE(cylinders, apart + 1);
  const std::vector<float> p = decode<float>(d["poses"]);
  for (int i = 0; i < m.njoints(); ++i)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(p[static_cast<std::size_t>(7 * i + c)], data.oMi[i].translation[c], 1e-6);
}

// Visual primitives are drawn (box full extents become half-extents), meshes are not, and collision
// primitives only stand in when there is no visual one.
TEST_F(ReplayPage, RobotHelperDrawsTheModelsPrimitiveGeometries) {
  const std::string link = R"(<inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>)";
  const std::string urdf = R"(<robot name="r"><link name="base">)" + link +
                           R"(<visual><geometry><box size="0.2 0.4 0.6"/></geometry></visual>
      <collision><geometry><sphere radius="0.5"/></geometry></collision></link>
    <link name="arm">)" + link + R"(<visual><origin xyz="0 0 0.25"/><geometry><cylinder radius="0.05" length="0.5"/></geometry></visual>
      <visual><geometry><mesh filename="arm.stl"/></geometry></visual></link>
    <joint name="j" type="revolute"><parent link="base"/><child link="arm"/><origin xyz="0 0 0.3"/><axis xyz="0 1 0"/>
      <limit lower="-1" upper="1" effort="10" velocity="1"/></joint></robot>)";
  const Model m = load_urdf_string(urdf);
  Replay r("geometries");
  add_robot(r, m);
  const nlohmann::json d = page_data(r.html());
  std::vector<nlohmann::json> grey;
  for (const auto& s : d["shapes"])
    if (s["color"] == RobotStyle().geometry_color) grey.push_back(s);
  ASSERT_EQ(grey.size(), 2u) << "the box and the cylinder; not the mesh, not the collision sphere";
  EXPECT_EQ(grey[0]["type"], "box");
  EXPECT_EQ(grey[0]["size"], nlohmann::json::array({0.1, 0.2, 0.3}));
  EXPECT_EQ(grey[1]["type"], "cylinder");
  EXPECT_EQ(grey[1]["size"][0], 0.05);
  EXPECT_EQ(grey[1]["size"][1], 0.5);
  EXPECT_DOUBLE_EQ(grey[1]["position"][2], 0.25);

  Replay none("no geometries");
  RobotStyle plain;
  plain.geometries = false;
  add_robot(none, m, plain);
  const nlohmann::json data = page_data(none.html());  // the loop below must not outlive it
  for (const auto& s : data["shapes"]) EXPECT_NE(s["color"], plain.geometry_color);
}

TEST_F(ReplayPage, SampleRunWritesBothPagesWithASettledStep) {
  const std::string out = (dir_ / "out").string();
  const ExampleResult res = write_example(kUr5, out);
  EXPECT_TRUE(std::filesystem::exists(res.report_path));
  EXPECT_TRUE(std::filesystem::exists(res.replay_path));
  EXPECT_LT(res.final_joint_error, 1e-3);  // 1.5 s after the step of up to 0.5 rad
  EXPECT_LT(res.final_tool_error, 1e-3);
  EXPECT_GT(res.peak_torque, 1.0);
  EXPECT_LE(res.replay_frames, 2 * 60 + 2);
  EXPECT_THROW(write_example(kUr5, out, -1.0), ArgumentError);
}

}  // namespace
}  // namespace sinew::report
