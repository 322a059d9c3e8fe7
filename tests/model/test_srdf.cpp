// SPDX-License-Identifier: BSD-3-Clause
// SRDF group states as configurations (model/srdf.hpp): TALOS's half_sitting against the values
// in the file, the free flyer's seven coordinates, unnamed joints at neutral, and clear errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "sinew/error.hpp"
#include "sinew/model/configuration.hpp"
#include "sinew/model/srdf.hpp"
#include "sinew/model/urdf.hpp"

namespace sinew {
namespace {

const std::string kModels = SINEW_MODELS_DIR;

Model talos() {
  UrdfOptions o;
  o.free_flyer = true;
  return load_urdf(kModels + "/talos_reduced.urdf", o);
}

TEST(Srdf, HalfSittingOfTalos) {
  const Model m = talos();
  const VectorX q = srdf_configuration(m, kModels + "/talos_reduced.srdf", "half_sitting");
  ASSERT_EQ(q.size(), m.nq);
  EXPECT_DOUBLE_EQ(q[2], 1.01927);
  EXPECT_DOUBLE_EQ(q[6], 1.0);  // qw of the free flyer
  auto at = [&](const char* joint) { return q[m.joints[static_cast<std::size_t>(m.joint_id(joint))].idx_q]; };
  EXPECT_DOUBLE_EQ(at("leg_left_4_joint"), 0.859395);
  EXPECT_DOUBLE_EQ(at("leg_right_3_joint"), -0.411354);
  EXPECT_DOUBLE_EQ(at("arm_left_2_joint"), 0.173046);
  EXPECT_DOUBLE_EQ(at("torso_2_joint"), 0.006761);
  EXPECT_TRUE(is_normalized(m, q));
}

TEST(Srdf, JointsTheModelDoesNotHaveAreSkippedAndListed) {
  const Model m = talos();
  const std::string path = testing::TempDir() + "/skip.srdf";
  std::ofstream(path) << R"(<robot name="t"><group_state name="s" group="all">
      <joint name="leg_left_4_joint" value="0.5"/><joint name="not_a_joint" value="1"/></group_state></robot>)";
  const std::vector<NamedConfiguration> all = load_srdf_configurations(m, path);
  ASSERT_EQ(all.size(), 1u);
  EXPECT_EQ(all[0].skipped, std::vector<std::string>{"not_a_joint"});
  const VectorX n = neutral(m);
  int changed = 0;
  for (Eigen::Index i = 0; i < n.size(); ++i) changed += all[0].q[i] != n[i];
  EXPECT_EQ(changed, 1);
}

TEST(Srdf, BadValuesAndNamesAreClearErrors) {
  const Model m = talos();
  const std::string path = testing::TempDir() + "/bad.srdf";
  std::ofstream(path) << R"(<robot name="t"><group_state name="s" group="all">
      <joint name="root_joint" value="0 0 1"/></group_state></robot>)";
  try {
    load_srdf_configurations(m, path);
    FAIL() << "no error";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("root_joint"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("7 numbers"), std::string::npos) << e.what();
  }
  std::ofstream(path) << R"(<robot name="t"><group_state name="s" group="all">
      <joint name="leg_left_4_joint" value="abc"/></group_state></robot>)";
  EXPECT_THROW(load_srdf_configurations(m, path), ModelError);
  try {
    srdf_configuration(m, kModels + "/talos_reduced.srdf", "lying");
    FAIL() << "no error";
  } catch (const ArgumentError& e) {
    EXPECT_NE(std::string(e.what()).find("half_sitting"), std::string::npos) << e.what();
  }
  EXPECT_THROW(load_srdf_configurations(m, "/no/such/file.srdf"), ModelError);
}

}  // namespace
}  // namespace sinew
