// SPDX-License-Identifier: BSD-3-Clause
// Every input of the simulator checked where it enters: run() durations, set_state, the deep
// penetration stop, non-finite numbers in MJCF files and scene materials, binary log headers,
// per-joint limit softness (warned, not converted) and <size nconmax>.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "sinew/error.hpp"
#include "sinew/sim/log.hpp"
#include "sinew/sim/mjcf.hpp"
#include "sinew/sim/simulator.hpp"

namespace sinew::sim {
namespace {

const std::string kScenes = std::string(SINEW_MODELS_DIR) + "/scenes/";
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// The message of the exception `f` throws as E; a test failure when it throws nothing.
template <class E, class F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  ADD_FAILURE() << "no exception";
  return "";
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// ---- run(duration) ------------------------------------------------------------------------------

class RunRefuses : public testing::TestWithParam<double> {};

TEST_P(RunRefuses, ABadDurationBeforeAnyStep) {
  Simulator sim(load_mjcf(kScenes + "bouncing_ball.xml"));
  const std::string msg = message_of<ArgumentError>([&] { sim.run(GetParam()); });
  EXPECT_TRUE(has(msg, "Simulator::run: duration")) << msg;
  EXPECT_EQ(sim.steps(), 0);
  EXPECT_EQ(sim.status(), StepStatus::Running);
}
INSTANTIATE_TEST_SUITE_P(Durations, RunRefuses, testing::Values(-1.0, -1e-9, kNaN, kInf, -kInf, 1e30, 2e6));

TEST(Run, RoundsToWholeStepsAndAcceptsZero) {
  Simulator sim(load_mjcf(kScenes + "bouncing_ball.xml"));
  EXPECT_EQ(sim.run(0.0), StepStatus::Running);
  EXPECT_EQ(sim.steps(), 0);
  EXPECT_EQ(sim.run(0.0104), StepStatus::Running);
  EXPECT_EQ(sim.steps(), 10);
}

TEST(Run, RefusesMoreThanTheStepBound) {
  Scene s = load_mjcf(kScenes + "bouncing_ball.xml");
  s.options.dt = 1e-300;
  Simulator sim(s);
  const std::string msg = message_of<ArgumentError>([&] { sim.run(1e-6); });
  EXPECT_TRUE(has(msg, "kMaxRunSteps")) << msg;
  EXPECT_EQ(sim.steps(), 0);
}

TEST(Scene, RefusesANonPositiveOrNonFiniteStep) {
  for (double dt : {0.0, -1e-3, kNaN, kInf}) {
    Scene s = load_mjcf(kScenes + "bouncing_ball.xml");
    s.options.dt = dt;
    EXPECT_THROW(Simulator{s}, ModelError) << dt;
  }
}

// ---- set_state ----------------------------------------------------------------------------------

TEST(SetState, RefusesNonFiniteEntriesNamingThem) {
  Simulator sim(load_mjcf(kScenes + "bouncing_ball.xml"));  // free joint 'ball': q = p, x y z w
  VectorX q = sim.q(), v = sim.v();
  q[1] = kNaN;
  std::string msg = message_of<ArgumentError>([&] { sim.set_state(q, v); });
  EXPECT_TRUE(has(msg, "q[1] is nan (joint 'ball')")) << msg;
  q = sim.q();
  v[4] = -kInf;
  msg = message_of<ArgumentError>([&] { sim.set_state(q, v); });
  EXPECT_TRUE(has(msg, "v[4] is -inf (joint 'ball')")) << msg;
  v.setZero();
  msg = message_of<ArgumentError>([&] { sim.set_state(q, v, kNaN); });
  EXPECT_TRUE(has(msg, "t is nan")) << msg;
  EXPECT_EQ(sim.q(), load_mjcf(kScenes + "bouncing_ball.xml").q0);  // untouched by the refusals
}

TEST(SetState, RefusesAZeroOrNonUnitQuaternion) {
  Simulator sim(load_mjcf(kScenes + "bouncing_ball.xml"));
  VectorX q = sim.q();
  const VectorX v = sim.v();
  q.segment<4>(3).setZero();
  std::string msg = message_of<ArgumentError>([&] { sim.set_state(q, v); });
  EXPECT_TRUE(has(msg, "q[3..6], the quaternion of joint 'ball', has norm 0")) << msg;
  q.segment<4>(3) << 0, 0, 0, 1.01;
  msg = message_of<ArgumentError>([&] { sim.set_state(q, v); });
  EXPECT_TRUE(has(msg, "has norm 1.01")) << msg;
}

TEST(SetState, NormalisesANearlyUnitQuaternion) {
  Simulator sim(load_mjcf(kScenes + "bouncing_ball.xml"));
  VectorX q = sim.q();
  q.segment<4>(3) << 0, 0, 0.6 * (1 + 5e-7), 0.8 * (1 + 5e-7);
  sim.set_state(q, sim.v());
  EXPECT_NEAR(sim.q().segment<4>(3).norm(), 1.0, 1e-15);
  EXPECT_NEAR(sim.q()[5], 0.6, 1e-15);
  EXPECT_EQ(sim.step(), StepStatus::Running);
}

// ---- deep penetration ---------------------------------------------------------------------------

TEST(DeepPenetration, GeomSizes) {
  Simulator ball(load_mjcf(kScenes + "bouncing_ball.xml"));
  EXPECT_EQ(ball.geom_size(ball.scene().find_geom("floor")), kInf);
  EXPECT_EQ(ball.geom_size(ball.scene().find_geom("ball")), 0.05);
  EXPECT_EQ(ball.penetration_bound(0, 1), 0.1);  // the ball's diameter
  Simulator box(load_mjcf_string(R"(<mujoco><worldbody><body><freejoint/>
      <geom name="b" type="box" size="0.3 0.02 0.1"/><geom name="c" type="cylinder" size="0.2 0.05"/>
      <geom name="k" type="capsule" size="0.04 0.5"/></body></worldbody></mujoco>)"));
  EXPECT_EQ(box.geom_size(box.scene().find_geom("b")), 0.02);
  EXPECT_EQ(box.geom_size(box.scene().find_geom("c")), 0.05);
  EXPECT_EQ(box.geom_size(box.scene().find_geom("k")), 0.04);
}

TEST(DeepPenetration, ABallAtALongStepStopsNamingTheGeoms) {
  Scene s = load_mjcf(kScenes + "bouncing_ball.xml");
  s.options.dt = 1.0;  // the first step falls 9.8 m, 7 m under the floor
  Simulator sim(s);
  EXPECT_EQ(sim.run(3.0), StepStatus::DeepPenetration);
  EXPECT_EQ(sim.steps(), 1);
  const std::string msg = sim.status_message();
  EXPECT_TRUE(has(msg, "deep penetration at step 2")) << msg;
  EXPECT_TRUE(has(msg, "geoms 'floor' and 'ball' overlap by 8.8")) << msg;
  EXPECT_TRUE(has(msg, "bound 0.1 m")) << msg;
  EXPECT_EQ(sim.step(), StepStatus::DeepPenetration);  // stays stopped
}

TEST(DeepPenetration, AFastBoxStops) {
  Scene s = load_mjcf(kScenes + "resting_box.xml");
  s.set_body_velocity("box", Vector3(0, 0, -1e6), Vector3::Zero());
  Simulator sim(s);
  EXPECT_EQ(sim.run(0.01), StepStatus::DeepPenetration) << sim.status_message();
  EXPECT_TRUE(has(sim.status_message(), "'box'")) << sim.status_message();
}

TEST(DeepPenetration, TheRatioIsConfigurableAndZeroDisablesIt) {
  Scene s = load_mjcf(kScenes + "bouncing_ball.xml");
  s.options.dt = 1.0;
  s.options.max_penetration_ratio = 0.0;
  Simulator off(s);
  EXPECT_EQ(off.run(3.0), StepStatus::Running);
  EXPECT_GT(off.max_penetration(), 1.0);
  s.options.dt = 1e-3, s.options.max_penetration_ratio = 1e-6;  // 50 nm on the ball
  Simulator strict(s);
  EXPECT_EQ(strict.run(1.0), StepStatus::DeepPenetration);
}

// Every bundled scene at its own settings, through its first impacts: no DeepPenetration.
TEST(DeepPenetration, NoBundledSceneTripsIt) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(kScenes)) {
    if (e.path().extension() != ".xml") continue;
    Simulator sim(load_mjcf(e.path().string()));
    sim.run(3.0);
    EXPECT_EQ(sim.status(), StepStatus::Running) << e.path() << ": " << sim.status_message();
    ++n;
  }
  EXPECT_GE(n, 9);
}

// Half the smaller geom would be too strict a default: soft contacts go deeper in bundled scenes.
TEST(DeepPenetration, HalfTheSizeWouldStopTheBouncingBallsSoftImpact) {
  Scene s = load_mjcf(kScenes + "bouncing_ball.xml");
  s.options.max_penetration_ratio = 0.5;
  Simulator sim(s);
  EXPECT_EQ(sim.run(1.0), StepStatus::DeepPenetration);
  Simulator dflt(load_mjcf(kScenes + "bouncing_ball.xml"));
  EXPECT_EQ(dflt.run(1.0), StepStatus::Running);
  EXPECT_GT(dflt.max_penetration(), 0.5 * 0.05);
  EXPECT_LT(dflt.max_penetration(), 0.7 * 0.05);
}

// ---- non-finite numbers -------------------------------------------------------------------------

const char* kBall = R"(<mujoco><worldbody><geom name="floor" type="plane" size="0 0 1"/>
  <body name="ball" pos="%s"><freejoint/><geom name="ball" type="sphere" size="%s"/></body></worldbody></mujoco>)";

std::string ball_xml(const char* pos, const char* size = "0.05") {
  char buf[400];
  std::snprintf(buf, sizeof(buf), kBall, pos, size);
  return buf;
}

TEST(MjcfNumbers, RefusesNonFiniteNamingElementAttributeAndValue) {
  std::string msg = message_of<ModelError>([] { load_mjcf_string(ball_xml("nan 0 0")); });
  EXPECT_TRUE(has(msg, "<body> 'ball' (line 2): pos=\"nan 0 0\": 'nan' is not a finite number")) << msg;
  msg = message_of<ModelError>([] { load_mjcf_string(ball_xml("0 0 1", "1e999")); });
  EXPECT_TRUE(has(msg, "<geom> 'ball' (line 2): size=\"1e999\": '1e999' is not a finite number")) << msg;
  msg = message_of<ModelError>([] { load_mjcf_string(ball_xml("0 -inf 1")); });
  EXPECT_TRUE(has(msg, "'-inf' is not a finite number")) << msg;
}

TEST(MjcfNumbers, NamesThatReadAsNumbersAreNotRefused) {
  const std::string xml = R"(<mujoco model="inf"><worldbody><body name="nan" pos="0 0 1"><freejoint/>
    <geom name="inf" type="sphere" size="0.05"/></body></worldbody></mujoco>)";
  EXPECT_EQ(load_mjcf_string(xml).geoms.at(0).name, "inf");
}

TEST(SceneValidate, RefusesNonFiniteMaterials) {
  const Scene good = load_mjcf(kScenes + "sliding_box.xml");
  Scene s = good;
  s.geoms[1].material.mu_static = s.geoms[1].material.mu_kinetic = kNaN;
  std::string msg = message_of<ModelError>([&] { Simulator{s}; });
  EXPECT_TRUE(has(msg, "geom 'box': friction must be a finite number >= 0")) << msg;
  s = good;
  s.geoms[1].material.restitution = kNaN;
  msg = message_of<ModelError>([&] { Simulator{s}; });
  EXPECT_TRUE(has(msg, "restitution")) << msg;
  s = good;
  s.geoms[1].material.softness.time_constant = kInf;
  msg = message_of<ModelError>([&] { Simulator{s}; });
  EXPECT_TRUE(has(msg, "solref is not finite")) << msg;
}

// ---- logs ---------------------------------------------------------------------------------------

class LogHeader : public testing::Test {
 protected:
  void SetUp() override {
    Simulator sim(load_mjcf(kScenes + "bouncing_ball.xml"));
    TrajectoryLog log(sim, 2);
    for (int k = 0; k < 3; ++k) sim.step(), log.record(sim);
    path_ = testing::TempDir() + "/sinew_log_header.bin";
    log.write_binary(path_);
    std::ifstream in(path_, std::ios::binary);
    bytes_.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  void TearDown() override { std::filesystem::remove(path_); }
  std::string with_u32(std::size_t offset, std::uint32_t x) {
    std::string b = bytes_;
    std::memcpy(b.data() + offset, &x, 4);
    std::ofstream(path_, std::ios::binary) << b;
    return path_;
  }
  std::string path_, bytes_;
};

TEST_F(LogHeader, TheWrittenFileReadsBack) {
  const LogFile f = read_binary_log(path_);
  EXPECT_EQ(f.nq, 7u);
  EXPECT_EQ(f.size(), 3u);
}

TEST_F(LogHeader, RefusesSizesThatContradictTheRecordSize) {
  // nq 7, nv 6, 1 body, 2 contacts: 8 (1 + 7 + 6 + 7 + 1 + 18) = 320 bytes per record
  std::string msg = message_of<Error>([&] { read_binary_log(with_u32(16, 10)); });  // nq
  EXPECT_TRUE(has(msg, "header field record_size = 320 contradicts nq = 10")) << msg;
  msg = message_of<Error>([&] { read_binary_log(with_u32(20, 1u << 31)); });  // nv, no overflow
  EXPECT_TRUE(has(msg, "header field record_size = 320 contradicts")) << msg;
  msg = message_of<Error>([&] { read_binary_log(with_u32(28, 0)); });  // max_contacts
  EXPECT_TRUE(has(msg, "max_contacts = 0")) << msg;
  msg = message_of<Error>([&] { read_binary_log(with_u32(12, 8)); });  // header_size inside the names
  EXPECT_TRUE(has(msg, "header field header_size = 8")) << msg;
  msg = message_of<Error>([&] { read_binary_log(with_u32(12, 1u << 20)); });
  EXPECT_TRUE(has(msg, "header field header_size = 1048576 exceeds the file size")) << msg;
}

// ---- limit softness, nconmax --------------------------------------------------------------------

std::string limited_hinge(const std::string& attrs) {
  return R"(<mujoco><option><flag contact="disable"/></option><worldbody><body name="arm">
    <joint name="j" type="hinge" axis="0 1 0" limited="true" range="-0.1 0.1" )" + attrs + R"(/>
    <geom type="capsule" fromto="0 0 0 0.5 0 0" size="0.02" mass="1"/></body></worldbody></mujoco>)";
}

TEST(MjcfLimits, ANonDefaultSolreflimitIsWarnedOnStderrOncePerJoint) {
  testing::internal::CaptureStderr();
  const Scene s = load_mjcf_string(limited_hinge(R"(solreflimit="0.002 1")"));
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_TRUE(has(err, "joint 'j' of body 'arm': solreflimit is not supported and is ignored (solreflimit 0.002 1)")) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  int n = 0;
  for (const auto& w : s.warnings) n += has(w, "solreflimit");
  EXPECT_EQ(n, 1);
  testing::internal::CaptureStderr();
  const Scene d = load_mjcf_string(limited_hinge(""));
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  for (const auto& w : d.warnings) EXPECT_FALSE(has(w, "solreflimit")) << w;
}

TEST(MjcfLimits, ANonDefaultSolimplimitIsWarnedToo) {
  testing::internal::CaptureStderr();
  const Scene s = load_mjcf_string(limited_hinge(R"(solimplimit="0.5 0.9 0.01 0.5 2")"));
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_TRUE(has(err, "solimplimit is not supported and is ignored on 1 joint, the first joint 'j' of body 'arm' "
                       "(solimplimit 0.5 0.9 0.01 0.5 2)"))
      << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;  // not solreflimit's warning as well
  int n = 0;
  for (const auto& w : s.warnings) n += has(w, "solimplimit");
  EXPECT_EQ(n, 1);
  // a default class for every joint: one warning for all of them
  testing::internal::CaptureStderr();
  const Scene h = load_mjcf("/usr/share/mujoco/model/humanoid/humanoid.xml");
  const std::string herr = testing::internal::GetCapturedStderr();
  int lines = 0;
  for (const auto& w : h.warnings) lines += has(w, "solimplimit");
  EXPECT_EQ(lines, 1) << herr;
  EXPECT_TRUE(has(herr, "solimplimit is not supported and is ignored on 21 joints")) << herr;
  // MuJoCo's default written out is no warning
  testing::internal::CaptureStderr();
  load_mjcf_string(limited_hinge(R"(solimplimit="0.9 0.95 0.001 0.5 2")"));
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

TEST(MjcfString, AnUnwritableTemporaryDirectoryIsNamed) {
  const char* old = std::getenv("TMPDIR");
  const std::string saved = old ? old : "";
  auto restore = [&] {
    if (old) ::setenv("TMPDIR", saved.c_str(), 1);
    else ::unsetenv("TMPDIR");
  };
  ::setenv("TMPDIR", "/nonexistent-sinew-tmp", 1);
  std::string msg = message_of<Error>([&] { load_mjcf_string(limited_hinge("")); });
  EXPECT_TRUE(has(msg, "no temporary directory")) << msg;
  EXPECT_TRUE(has(msg, "TMPDIR")) << msg;
  ::setenv("TMPDIR", "/proc", 1);  // a directory nobody can create files in, root included
  msg = message_of<Error>([&] { load_mjcf_string(limited_hinge("")); });
  EXPECT_TRUE(has(msg, "cannot write the temporary file /proc/sinew_mjcf_")) << msg;
  restore();
  EXPECT_NO_THROW(load_mjcf_string(limited_hinge("")));
}

std::string box_stack(int n, const std::string& size) {
  std::string xml = "<mujoco>" + size + R"(<worldbody><geom name="floor" type="plane" size="0 0 1"/>)";
  for (int k = 0; k < n; ++k)
    xml += "<body name=\"b" + std::to_string(k) + "\" pos=\"0 0 " + std::to_string(0.05 + 0.1 * k) +
           "\"><freejoint/><geom type=\"box\" size=\"0.05 0.05 0.05\" mass=\"1\"/></body>";
  return xml + "</worldbody></mujoco>";
}

TEST(MjcfSize, NconmaxRaisesTheContactCapacity) {
  Scene capped = load_mjcf_string(box_stack(30, ""));
  EXPECT_EQ(capped.options.max_contacts, 64);
  Simulator a(capped);
  EXPECT_EQ(a.run(0.02), StepStatus::TooManyContacts);
  Scene raised = load_mjcf_string(box_stack(30, R"(<size nconmax="200"/>)"));
  EXPECT_EQ(raised.options.max_contacts, 200);
  Simulator b(raised);
  EXPECT_EQ(b.run(0.02), StepStatus::Running) << b.status_message();
  EXPECT_GT(b.ncontacts(), 64);
  EXPECT_EQ(load_mjcf_string(box_stack(1, R"(<size nconmax="10"/>)")).options.max_contacts, 64);  // never lowered
}

}  // namespace
}  // namespace sinew::sim
