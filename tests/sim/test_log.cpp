// SPDX-License-Identifier: BSD-3-Clause
// Trajectory logs: the binary file reads back exactly what was recorded (header of
// log_format.md, records bit for bit), the CSV has the documented columns, and a resting box's
// logged contact forces carry its weight.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "sinew/error.hpp"
#include "sinew/sim/log.hpp"
#include "sinew/sim/mjcf.hpp"

namespace sinew::sim {
namespace {

TEST(Log, BinaryRoundTripAndContactForces) {
  Scene s = load_mjcf(std::string(SINEW_MODELS_DIR) + "/scenes/resting_box.xml");
  s.options.solver.type = contact::SolverType::PGS;
  Simulator sim(s);
  TrajectoryLog log(sim, 8);
  for (int k = 0; k < 200; ++k) {
    sim.step();
    log.record(sim);
  }
  ASSERT_EQ(log.size(), 200u);
  EXPECT_EQ(log.record_doubles(), static_cast<std::size_t>(1 + 7 + 6 + 7 * 1 + 1 + 9 * 8));
  const std::string path = testing::TempDir() + "/sinew_log.bin";
  log.write_binary(path);
  const LogFile f = read_binary_log(path);
  EXPECT_EQ(std::filesystem::file_size(path) % 8, 0u);
  std::filesystem::remove(path);
  EXPECT_EQ(f.version, 1u);
  EXPECT_EQ(f.nq, 7u);
  EXPECT_EQ(f.nv, 6u);
  EXPECT_EQ(f.scene, "resting_box");
  ASSERT_EQ(f.bodies.size(), 1u);
  EXPECT_EQ(f.bodies[0], "box");
  EXPECT_DOUBLE_EQ(f.dt, 1e-3);
  ASSERT_EQ(f.size(), 200u);
  EXPECT_EQ(std::memcmp(f.records.data(), log.record_data(0), 8 * f.records.size()), 0);
  // last record: t = 0.2, four contacts whose forces sum to the weight m g (at rest)
  const double* r = f.records.data() + 199 * f.record_doubles;
  EXPECT_NEAR(r[0], 0.2, 1e-12);
  const double* c = r + 1 + 7 + 6 + 7;
  ASSERT_EQ(static_cast<int>(c[0]), 4);
  Vector3 total = Vector3::Zero();
  for (int k = 0; k < 4; ++k) {
    const double* slot = c + 1 + 9 * k;
    EXPECT_NEAR(slot[5], 1.0, 1e-12);  // normal +z: from the floor (a) to the box (b)
    total += Vector3(slot[6], slot[7], slot[8]);
  }
  EXPECT_NEAR(total.z(), 9.81, 1e-6);
  EXPECT_NEAR(total.head<2>().norm(), 0.0, 1e-9);
  // the body pose equals q for a free body at its joint
  EXPECT_EQ(std::memcmp(r + 1, r + 1 + 7 + 6, 3 * 8), 0);
}

TEST(Log, CsvColumnsAndBadFiles) {
  Simulator sim(load_mjcf(std::string(SINEW_MODELS_DIR) + "/scenes/double_pendulum.xml"));
  TrajectoryLog log(sim, 0);
  for (int k = 0; k < 3; ++k) sim.step(), log.record(sim);
  const std::string path = testing::TempDir() + "/sinew_log.csv";
  log.write_csv(path);
  std::ifstream in(path);
  std::string header, line;
  std::getline(in, header);
  int lines = 0;
  while (std::getline(in, line)) ++lines;
  std::filesystem::remove(path);
  EXPECT_EQ(header, "t,q0,q1,v0,v1,link1_px,link1_py,link1_pz,link1_qx,link1_qy,link1_qz,link1_qw,link2_px,link2_py,"
                    "link2_pz,link2_qx,link2_qy,link2_qz,link2_qw,ncontacts");
  EXPECT_EQ(lines, 3);
  EXPECT_THROW(log.write_csv("/nonexistent/dir/x.csv"), Error);
  EXPECT_THROW(read_binary_log("/nonexistent/x.bin"), Error);
  const std::string bad = testing::TempDir() + "/sinew_bad.bin";
  std::ofstream(bad) << "NOTALOG.........................................";
  EXPECT_THROW(read_binary_log(bad), Error);
  std::filesystem::remove(bad);
}

}  // namespace
}  // namespace sinew::sim
