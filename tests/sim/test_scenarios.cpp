// SPDX-License-Identifier: BSD-3-Clause
// Scenario tests of scenarios 1-4 of docs/testing.md on the whole simulator (MJCF file -> Scene ->
// Simulator: collision, assembly, solver, Euler), one test per contact solver where the scenario
// applies, with the suggested pass thresholds and the measured quantities defined as there.
// MuJoCo runs the same file with the same protocol in the same test: its figure must be the
// table's to 1 % (so the protocol and the measurement are the table's), then sinew's is judged
// against the threshold.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <fstream>
#include <functional>

#include "sinew/sim/mjcf.hpp"
#include "sinew/sim/simulator.hpp"

namespace sinew::sim {
namespace {

const std::string kScenes = std::string(SINEW_MODELS_DIR) + "/scenes/";
using contact::SolverType;

// Least-squares slope of y(x).
double slope(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) sx += x[i], sy += y[i], sxx += x[i] * x[i], sxy += x[i] * y[i];
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

// State of one free body, from sinew or MuJoCo.
struct BodySample {
  Vector3 p, v;
  Matrix3 R;
};

// A scenario run: `sample(body)` after every step.
struct Runner {
  virtual ~Runner() = default;
  virtual bool step() = 0;  // false: the run stopped
  virtual BodySample body(int b) = 0;
  virtual void set_linear_velocity(int b, const Vector3& v) = 0;
  virtual double dt() const = 0;
};

struct SinewRunner : Runner {
  Simulator sim;
  explicit SinewRunner(Scene s) : sim(std::move(s)) {}
  bool step() override {
    const StepStatus st = sim.step();
    EXPECT_EQ(st, StepStatus::Running) << sim.status_message();
    return st == StepStatus::Running;
  }
  BodySample body(int b) override {
    BodySample s;
    SE3 X;
    Vector3 w;
    sim.body_state(b, X, s.v, w);
    s.p = X.translation, s.R = X.rotation;
    return s;
  }
  void set_linear_velocity(int b, const Vector3& v) override {
    // keep the angular velocity, replace the linear one (world frame)
    SE3 X;
    Vector3 lin, ang;
    sim.body_state(b, X, lin, ang);
    Scene s = sim.scene();
    s.q0 = sim.q(), s.v0 = sim.v();
    s.set_body_velocity(s.body_names[static_cast<std::size_t>(b)], v, ang);
    sim.set_state(sim.q(), s.v0, sim.time());
  }
  double dt() const override { return sim.options().dt; }
};

struct MujocoRunner : Runner {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  explicit MujocoRunner(const std::string& path, const std::function<void(mjModel*)>& edit = {}) {
    char err[1000] = "";
    m = mj_loadXML(path.c_str(), nullptr, err, sizeof(err));
    EXPECT_TRUE(m) << err;
    if (edit) edit(m);
    d = mj_makeData(m);
  }
  ~MujocoRunner() override {
    mj_deleteData(d);
    mj_deleteModel(m);
  }
  bool step() override {
    mj_step(m, d);
    return true;
  }
  BodySample body(int b) override {
    BodySample s;
    const int mb = b + 1, dof = m->body_dofadr[mb];
    mj_kinematics(m, d);
    s.p = Vector3(d->xpos[3 * mb], d->xpos[3 * mb + 1], d->xpos[3 * mb + 2]);
    s.R = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->xmat + 9 * mb);
    s.v = Vector3(d->qvel[dof], d->qvel[dof + 1], d->qvel[dof + 2]);  // free joint: world linear velocity
    return s;
  }
  void set_linear_velocity(int b, const Vector3& v) override {
    const int dof = m->body_dofadr[b + 1];
    for (int c = 0; c < 3; ++c) d->qvel[dof + c] = v[c];
  }
  double dt() const override { return m->opt.timestep; }
};

Scene scene_for(const std::string& file, SolverType type) {
  Scene s = load_mjcf(kScenes + file);
  s.options.solver.type = type;
  if (type == SolverType::Lemke) s.options.solver.cone = contact::ConeType::Pyramid4;
  return s;
}

std::string solver_name(const testing::TestParamInfo<SolverType>& info) { return contact::solver_type_name(info.param); }
const auto kAllSolvers = testing::Values(SolverType::Convex, SolverType::PGS, SolverType::Lemke);

double tilt(const Matrix3& R) { return std::acos(std::clamp(R(2, 2), -1.0, 1.0)); }

// ---- 1. sliding box --------------------------------------------------------------------------

struct Slide {
  double decel = 0, t_stop01 = -1, t_stop001 = -1, d_stop = -1, d_end = 0, drift = 0, pitch = 0, settle_pen = 0;
};

Slide slide(Runner& r) {
  Slide s;
  for (int k = 0; k < 500; ++k) r.step();  // settle 0.5 s
  const BodySample b0 = r.body(0);
  s.settle_pen = 0.05 - b0.p.z();
  r.set_linear_velocity(0, Vector3(2.0, b0.v.y(), b0.v.z()));
  std::vector<double> ts, vs;
  double v_prev = 2.0, x_prev = 0.0;
  const double dt = r.dt();
  for (int k = 1; k <= 2000; ++k) {
    if (!r.step()) break;
    const BodySample b = r.body(0);
    const double t = k * dt, vx = b.v.x(), x = b.p.x() - b0.p.x();
    if (vx >= 0.2 && vx <= 1.8) ts.push_back(t), vs.push_back(vx);
    if (s.t_stop01 < 0 && vx < 0.01) s.t_stop01 = t - dt * (0.01 - vx) / (v_prev - vx);
    if (s.t_stop001 < 0 && vx < 1e-3) {
      const double u = (v_prev - 1e-3) / (v_prev - vx);  // fraction of the step at which v = 1e-3
      s.t_stop001 = t - dt + u * dt;
      s.d_stop = x_prev + u * (x - x_prev);
    }
    s.drift = std::max(s.drift, std::abs(b.p.y() - b0.p.y()));
    s.pitch = std::max(s.pitch, tilt(b.R));
    v_prev = vx, x_prev = x, s.d_end = x;
  }
  s.decel = -slope(ts, vs);
  return s;
}

TEST(SlidingBoxMujoco, MatchesTheTable) {
  MujocoRunner mj(kScenes + "sliding_box.xml");
  const Slide s = slide(mj);
  std::printf("[ mujoco ] decel %.4f t(0.01) %.5f t(1e-3) %.5f d_stop %.5f pitch %.2e\n", s.decel, s.t_stop01, s.t_stop001,
              s.d_stop, s.pitch);
  EXPECT_NEAR(s.decel, 4.8977, 0.01 * 4.8977);
  EXPECT_NEAR(s.t_stop01, 0.41422, 0.01 * 0.41422);
  EXPECT_NEAR(s.d_stop, 0.40710, 0.01 * 0.40710);
}

class SlidingBox : public testing::TestWithParam<SolverType> {};
TEST_P(SlidingBox, Thresholds) {
  SinewRunner r(scene_for("sliding_box.xml", GetParam()));
  const Slide s = slide(r);
  std::printf("[ %s ] decel %.5f t(0.01) %.5f t(1e-3) %.5f d_stop %.5f d(2 s) %.5f drift %.1e pitch %.2e settle pen %.2e\n",
              contact::solver_type_name(GetParam()), s.decel, s.t_stop01, s.t_stop001, s.d_stop, s.d_end, s.drift,
              s.pitch, s.settle_pen);
  EXPECT_NEAR(s.decel, 4.905, 0.01 * 4.905);
  EXPECT_NEAR(s.d_stop, 0.4077, 0.01 * 0.4077);
  EXPECT_NEAR(s.t_stop01, 0.4057, 0.03 * 0.4057);
  EXPECT_LT(s.drift, 1e-6);
  EXPECT_LT(s.pitch, 0.03);
}
INSTANTIATE_TEST_SUITE_P(Solvers, SlidingBox, kAllSolvers, solver_name);

// ---- 2. incline stick / slip -----------------------------------------------------------------

struct Incline {
  double s5 = 0, s1 = 0, v_end = 0, accel = 0;
};

Incline incline(Runner& r, double theta) {
  const Vector3 u(std::cos(theta), 0, -std::sin(theta));
  const Vector3 p0 = r.body(0).p;
  Incline in;
  std::vector<double> ts, vs;
  for (int k = 1; k <= 5000; ++k) {
    if (!r.step()) break;
    const BodySample b = r.body(0);
    const double t = k * r.dt(), s = (b.p - p0).dot(u), vs_ = b.v.dot(u);
    if (t >= 0.5 - 1e-9 && t <= 3.0 + 1e-9) ts.push_back(t), vs.push_back(vs_);
    if (k == 1000) in.s1 = s;
    in.s5 = s, in.v_end = vs_;
  }
  in.accel = slope(ts, vs);
  return in;
}

constexpr double kDeg = M_PI / 180.0;

TEST(InclineMujoco, MatchesTheTable) {
  MujocoRunner mj25(kScenes + "incline_25.xml"), mj30(kScenes + "incline_30.xml");
  const Incline a = incline(mj25, 25 * kDeg), b = incline(mj30, 30 * kDeg);
  std::printf("[ mujoco ] 25 deg drift %.3e creep %.2e m/s; 30 deg a %.5f s(5) %.4f\n", a.s5, (a.s5 - a.s1) / 4, b.accel, b.s5);
  EXPECT_NEAR(a.s5, 2.51e-2, 0.01 * 2.51e-2);
  EXPECT_NEAR(b.accel, 0.65794, 0.01 * 0.65794);
  EXPECT_NEAR(b.s5, 8.2173, 0.01 * 8.2173);
}

class Incline25 : public testing::TestWithParam<SolverType> {};
TEST_P(Incline25, Sticks) {
  SinewRunner r(scene_for("incline_25.xml", GetParam()));
  const Incline in = incline(r, 25 * kDeg);
  std::printf("[ %s ] 25 deg: drift %.3e m, creep 1-5 s %.3e m/s, v(5 s) %.2e\n", contact::solver_type_name(GetParam()),
              in.s5, (in.s5 - in.s1) / 4, in.v_end);
  EXPECT_LE(std::abs(in.s5), 1e-3);
  EXPECT_LE(std::abs(in.s5 - in.s1) / 4, 1e-4);
}
INSTANTIATE_TEST_SUITE_P(Solvers, Incline25, kAllSolvers, solver_name);

class Incline30 : public testing::TestWithParam<SolverType> {};
TEST_P(Incline30, SlipsAtTheCoulombAcceleration) {
  SinewRunner r(scene_for("incline_30.xml", GetParam()));
  const Incline in = incline(r, 30 * kDeg);
  std::printf("[ %s ] 30 deg: a %.5f m/s^2, s(5 s) %.4f m\n", contact::solver_type_name(GetParam()), in.accel, in.s5);
  EXPECT_NEAR(in.accel, 0.65715, 0.02 * 0.65715);
  EXPECT_NEAR(in.s5, 8.2143, 0.01 * 8.2143);
}
INSTANTIATE_TEST_SUITE_P(Solvers, Incline30, kAllSolvers, solver_name);

// ---- 3. bouncing ball ------------------------------------------------------------------------

// Rebound heights h_n: the sampled apex of z - r after bounce n.
std::vector<double> bounces(Runner& r, int n_max = 3) {
  std::vector<double> h;
  double z_prev = 1.0, vz_prev = 0.0;
  bool hit = false;
  for (int k = 1; k <= 6000 && static_cast<int>(h.size()) < n_max; ++k) {
    if (!r.step()) break;
    const BodySample b = r.body(0);
    const double z = b.p.z() - 0.05, vz = b.v.z();
    if (z < 0.01) hit = true;
    if (hit && vz_prev > 0 && vz <= 0) {
      h.push_back(std::max(z, z_prev));
      hit = false;
    }
    z_prev = z, vz_prev = vz;
  }
  return h;
}

void expect_no_energy_gain(const std::vector<double>& h) {
  double prev = 1.0;
  for (double x : h) {
    EXPECT_LE(x, 1.01 * prev);
    prev = x;
  }
}

// Convex solver: MuJoCo-style solref. e1 within 0.03 of MuJoCo's on the same file and solref.
class BouncingBallSolref : public testing::TestWithParam<std::pair<double, double>> {};
TEST_P(BouncingBallSolref, MatchesMujocosRestitution) {
  const auto [tc, zeta] = GetParam();
  MujocoRunner mj(kScenes + "bouncing_ball.xml", [&](mjModel* m) {
    for (int g = 0; g < m->ngeom; ++g) m->geom_solref[2 * g] = tc, m->geom_solref[2 * g + 1] = zeta;
  });
  Scene s = scene_for("bouncing_ball.xml", SolverType::Convex);
  for (auto& g : s.geoms) g.material.softness.time_constant = tc, g.material.softness.damping_ratio = zeta;
  SinewRunner r(s);
  const std::vector<double> hm = bounces(mj), hs = bounces(r);
  ASSERT_GE(hm.size(), 1u);
  ASSERT_GE(hs.size(), 1u);
  const double e1m = std::sqrt(hm[0] / 1.0), e1s = std::sqrt(hs[0] / 1.0);
  std::printf("[ solref (%g, %g) ] MuJoCo h1 %.4f e1 %.3f; sinew h1 %.4f e1 %.3f%s\n", tc, zeta, hm[0], e1m, hs[0], e1s,
              hs.size() > 1 ? (" h2 " + std::to_string(hs[1])).c_str() : "");
  EXPECT_NEAR(e1s, e1m, 0.03);
  expect_no_energy_gain(hs);
}
INSTANTIATE_TEST_SUITE_P(Solref, BouncingBallSolref,
                         testing::Values(std::make_pair(0.02, 0.2), std::make_pair(0.02, 0.1), std::make_pair(-1e5, -63.25)),
                         [](const auto& info) { return "row" + std::to_string(info.index); });

TEST(BouncingBallMujoco, MatchesTheTable) {
  MujocoRunner mj(kScenes + "bouncing_ball.xml", [](mjModel* m) {
    for (int g = 0; g < m->ngeom; ++g) m->geom_solref[2 * g] = 0.02, m->geom_solref[2 * g + 1] = 0.1;
  });
  const std::vector<double> h = bounces(mj);
  ASSERT_GE(h.size(), 2u);
  EXPECT_NEAR(h[0], 0.6365, 0.01 * 0.6365);
  EXPECT_NEAR(h[1], 0.3395, 0.01 * 0.3395);
}

// LCP solvers: Newton restitution e on the ball.
class BouncingBallRestitution : public testing::TestWithParam<std::tuple<SolverType, double>> {};
TEST_P(BouncingBallRestitution, ReboundsWithE) {
  const auto [type, e] = GetParam();
  Scene s = scene_for("bouncing_ball.xml", type);
  s.geoms[static_cast<std::size_t>(s.find_geom("ball"))].material.restitution = e;
  SinewRunner r(s);
  const std::vector<double> h = bounces(r);
  std::printf("[ %s e = %.1f ] h:", contact::solver_type_name(type), e);
  for (double x : h) std::printf(" %.4f", x);
  std::printf("\n");
  if (e == 0.0) {
    EXPECT_TRUE(h.empty() || h[0] < 1e-3);
    return;
  }
  ASSERT_GE(h.size(), 2u);
  EXPECT_NEAR(std::sqrt(h[0] / 1.0), e, 0.02);
  EXPECT_NEAR(std::sqrt(h[1] / h[0]), e, 0.02);
  expect_no_energy_gain(h);
}
INSTANTIATE_TEST_SUITE_P(Lcp, BouncingBallRestitution,
                         testing::Combine(testing::Values(SolverType::PGS, SolverType::Lemke), testing::Values(0.0, 0.5, 0.8)),
                         [](const auto& info) {
                           return std::string(contact::solver_type_name(std::get<0>(info.param))) + "_e" +
                                  std::to_string(static_cast<int>(10 * std::get<1>(info.param)));
                         });

// ---- 4. resting box and stack ----------------------------------------------------------------

// MuJoCo's own figures of the table on the same files (pyramidal, its defaults), to 1 %.
TEST(RestingMujoco, MatchesTheTable) {
  MujocoRunner box(kScenes + "resting_box.xml"), stack(kScenes + "stack5.xml");
  const double top0 = stack.body(4).p.z();
  for (int k = 0; k < 10000; ++k) box.step(), stack.step();
  const double pen = 0.05 - box.body(0).p.z(), bottom = 0.05 - stack.body(0).p.z(), drop = top0 - stack.body(4).p.z();
  std::printf("[ mujoco ] resting penetration %.4e; stack bottom %.3e, top drop %.3e\n", pen, bottom, drop);
  EXPECT_NEAR(pen, 1.707e-5, 0.01 * 1.707e-5);
  EXPECT_NEAR(bottom, 8.46e-5, 0.01 * 8.46e-5);
  EXPECT_NEAR(drop, 7.58e-4, 0.01 * 7.58e-4);
}

class RestingBox : public testing::TestWithParam<SolverType> {};
TEST_P(RestingBox, StaysPut) {
  SinewRunner r(scene_for("resting_box.xml", GetParam()));
  const Vector3 p0 = r.body(0).p;
  double lo = 1, hi = -1, drift = 0, tilt_max = 0;
  for (int k = 1; k <= 10000; ++k) {
    if (!r.step()) break;
    const BodySample b = r.body(0);
    if (k > 9000) lo = std::min(lo, 0.05 - b.p.z()), hi = std::max(hi, 0.05 - b.p.z());
    drift = std::max(drift, (b.p - p0).head<2>().norm());
    tilt_max = std::max(tilt_max, tilt(b.R));
  }
  const double pen = 0.05 - r.body(0).p.z();
  std::printf("[ %s ] penetration %.3e (range %.1e), drift %.1e, tilt %.1e\n", contact::solver_type_name(GetParam()), pen,
              hi - lo, drift, tilt_max);
  EXPECT_LE(std::abs(pen), 2e-4);
  EXPECT_LE(hi - lo, 1e-6);
  EXPECT_LE(drift, 1e-6);
  EXPECT_LE(tilt_max, 1e-4);
}
INSTANTIATE_TEST_SUITE_P(Solvers, RestingBox, kAllSolvers, solver_name);

// MuJoCo's margin and gap: a contact is reported within `margin` and acts at a gap of
// margin - gap (its impedance and reference use distance - margin). The resting box with a 2 mm
// margin floats about 2 mm above the floor, as in MuJoCo on the same file (the convex solver to
// 2e-5 m of MuJoCo's height; the hard solvers at margin within their 1e-5 slop); with gap = margin
// it rests on the floor again.
class RestingMargin : public testing::TestWithParam<SolverType> {};
TEST_P(RestingMargin, FloatsAtTheMargin) {
  for (const double gap : {0.0, 2e-3}) {
    const double margin = 2e-3;
    Scene s = scene_for("resting_box.xml", GetParam());
    for (contact::Geom& g : s.geoms) g.margin = margin, g.gap = gap;
    SinewRunner r(std::move(s));
    MujocoRunner mj(kScenes + "resting_box.xml", [&](mjModel* m) {
      for (int g = 0; g < m->ngeom; ++g) m->geom_margin[g] = margin, m->geom_gap[g] = gap;
    });
    for (int k = 0; k < 3000; ++k) r.step(), mj.step();
    const double z = r.body(0).p.z(), z_mj = mj.body(0).p.z();
    std::printf("[ %s ] margin %.0e gap %.0e: box z - 0.05 = %.4e (MuJoCo %.4e)\n", contact::solver_type_name(GetParam()),
                margin, gap, z - 0.05, z_mj - 0.05);
    const double lift = margin - gap;  // the contact surface's offset
    if (GetParam() == SolverType::Convex) {
      EXPECT_NEAR(z, z_mj, 2e-5) << "gap " << gap;
    } else {
      EXPECT_NEAR(z - 0.05, lift, 2e-5) << "gap " << gap;
    }
    EXPECT_NEAR(z_mj - 0.05, lift, 5e-5);
  }
}
INSTANTIATE_TEST_SUITE_P(Solvers, RestingMargin, kAllSolvers, solver_name);

class Stack5 : public testing::TestWithParam<SolverType> {};
TEST_P(Stack5, Holds) {
  SinewRunner r(scene_for("stack5.xml", GetParam()));
  std::vector<Vector3> p0;
  for (int b = 0; b < 5; ++b) p0.push_back(r.body(b).p);
  double drift = 0, tilt_max = 0;
  for (int k = 1; k <= 10000; ++k) {
    if (!r.step()) break;
    if (k % 10) continue;
    for (int b = 0; b < 5; ++b) {
      const BodySample s = r.body(b);
      drift = std::max(drift, (s.p - p0[static_cast<std::size_t>(b)]).head<2>().norm());
      tilt_max = std::max(tilt_max, tilt(s.R));
    }
  }
  const double bottom = 0.05 - r.body(0).p.z(), drop = p0[4].z() - r.body(4).p.z();
  std::printf("[ %s ] bottom penetration %.2e, top drop %.2e, drift %.1e, tilt %.1e, max |v| %.1e\n",
              contact::solver_type_name(GetParam()), bottom, drop, drift, tilt_max,
              static_cast<SinewRunner&>(r).sim.v().cwiseAbs().maxCoeff());
  EXPECT_LE(drift, 1e-4);
  EXPECT_LE(tilt_max, 1e-3);
  EXPECT_LE(std::abs(drop), 1e-3);
  for (int b = 0; b < 5; ++b) EXPECT_NEAR(r.body(b).p.z(), p0[static_cast<std::size_t>(b)].z(), 2e-3) << "box " << b;
}
INSTANTIATE_TEST_SUITE_P(Solvers, Stack5, kAllSolvers, solver_name);

}  // namespace
}  // namespace sinew::sim

namespace sinew::sim {
namespace {

// scenario 5c of docs/testing.md as a behaviour test: the Go2 under PD (kp 100, kd 1) to `home` stands on its four
// feet for 3 s (MuJoCo: base z = 0.258 in the table, its soft feet (solimp 0.015) sink about 1 cm;
// the hard-contact solvers do not sink, so the band is wide and the figures are printed).
class Go2Standing : public testing::TestWithParam<SolverType> {};
TEST_P(Go2Standing, StandsOnFourFeet) {
  // The convex solver once swayed here at |v| 0.1-0.5 m/s (a 5 Hz limit cycle): the feet are very
  // soft (solimp 0.015 1 0.031) and the rest stabilisation switched them between the soft sink and
  // the hard equilibrium; it now leaves contacts that soft to MuJoCo's model
  // (SolverOptions::rest_min_impedance). This asserts it stands as still as MuJoCo does.
  Scene s = scene_for("go2_collision.xml", GetParam());
  const VectorX home = s.apply_keyframe("home");
  for (Actuator& a : s.actuators) {
    a.type = Actuator::Type::Position, a.kp = 100, a.kd = 1;
    a.force_min = a.ctrl_min, a.force_max = a.ctrl_max;
    a.ctrl_min = -std::numeric_limits<double>::infinity(), a.ctrl_max = std::numeric_limits<double>::infinity();
  }
  Simulator sim(s);
  sim.controls() = home;
  EXPECT_EQ(sim.run(3.0), StepStatus::Running) << sim.status_message();
  // MuJoCo on the same file with the same PD harness (torque clamped to ctrlrange)
  MujocoRunner mj(kScenes + "go2_collision.xml");
  mjModel* m = mj.m;
  mjData* d = mj.d;
  mj_resetDataKeyframe(m, d, mj_name2id(m, mjOBJ_KEY, "home"));
  for (int k = 0; k < 1500; ++k) {
    for (int u = 0; u < m->nu; ++u) {
      const int j = m->actuator_trnid[2 * u];
      const double tau = 100 * (m->key_ctrl[u] - d->qpos[m->jnt_qposadr[j]]) - d->qvel[m->jnt_dofadr[j]];
      d->ctrl[u] = std::clamp(tau, m->actuator_ctrlrange[2 * u], m->actuator_ctrlrange[2 * u + 1]);
    }
    mj_step(m, d);
  }
  const double mj_speed = Eigen::Map<const VectorX>(d->qvel, m->nv).norm();
  std::printf("[ %s ] Go2 base z %.4f, %d contacts, |v| %.1e; MuJoCo z %.4f, %d contacts, |qvel| %.1e\n",
              contact::solver_type_name(GetParam()), sim.q()[2], sim.ncontacts(), sim.v().norm(), d->qpos[2], d->ncon, mj_speed);
  EXPECT_NEAR(d->qpos[2], 0.258, 0.01 * 0.258);  // the table's figure
  EXPECT_EQ(sim.ncontacts(), 4);
  EXPECT_GT(sim.q()[2], 0.25);
  EXPECT_LT(sim.q()[2], 0.29);
  EXPECT_LT(sim.v().norm(), std::max(1e-2, 3 * mj_speed));  // at rest as much as MuJoCo is
}
INSTANTIATE_TEST_SUITE_P(Solvers, Go2Standing, kAllSolvers, solver_name);

}  // namespace
}  // namespace sinew::sim

namespace sinew::sim {
namespace {

// Joint dry friction (MJCF frictionloss) with the convex solver is MuJoCo's friction-loss
// constraint: a 1 kg pendulum (l = 0.5 m, frictionloss 0.5 Nm) released at 0.6 rad swings down
// and sticks where gravity's torque falls below the friction. With MuJoCo's model exactly
// (rest_velocity = 0) the angle follows MuJoCo's to 1e-6 rad over 3 s; at the defaults (rest
// stabilisation) the stuck joint holds still, where MuJoCo's soft friction creeps and the LCP
// solvers' smoothed law tanh(v / v_s) creeps faster.
TEST(JointFriction, ConvexIsMujocosFrictionLoss) {
  const std::string path = testing::TempDir() + "sinew_frictionloss.xml";
  std::ofstream(path) << R"(<mujoco model="frictionloss">
  <option timestep="0.001"/>
  <worldbody>
    <body name="arm">
      <joint name="hinge" type="hinge" axis="0 1 0" frictionloss="0.5"/>
      <geom type="sphere" size="0.05" pos="0 0 -0.5" mass="1" contype="0" conaffinity="0"/>
    </body>
  </worldbody>
  <keyframe><key name="start" qpos="0.6"/></keyframe>
</mujoco>)";
  MujocoRunner mj(path);
  mj_resetDataKeyframe(mj.m, mj.d, 0);
  const auto run = [&](SolverType type, double rest_velocity, std::vector<double>& q) {
    Scene s = load_mjcf(path);
    s.apply_keyframe("start");
    s.options.solver.type = type;
    s.options.solver.rest_velocity = rest_velocity;
    Simulator sim(s);
    for (int k = 0; k < 3000; ++k) {
      EXPECT_EQ(sim.step(), StepStatus::Running);
      q.push_back(sim.q()[0]);
    }
    return std::abs(sim.v()[0]);
  };
  std::vector<double> q_exact, q_rest, q_pgs, q_mj;
  run(SolverType::Convex, 0.0, q_exact);
  const double v_rest = run(SolverType::Convex, 1e-2, q_rest), v_pgs = run(SolverType::PGS, 1e-2, q_pgs);
  double err = 0.0;
  for (int k = 0; k < 3000; ++k) {
    mj.step();
    q_mj.push_back(mj.d->qpos[0]);
    err = std::max(err, std::abs(q_exact[static_cast<std::size_t>(k)] - q_mj.back()));
  }
  const double creep_mj = std::abs(mj.d->qvel[0]);
  std::printf("[ frictionloss ] stuck at %.4f rad (MuJoCo %.4f), max |q - q_mujoco| %.1e; end |v|: convex %.1e, "
              "MuJoCo %.1e, PGS (tanh law) %.1e\n", q_rest.back(), q_mj.back(), err, v_rest, creep_mj, v_pgs);
  EXPECT_LT(err, 1e-6);
  EXPECT_GT(std::abs(q_mj.front() - q_mj.back()), 0.1);     // it swung
  EXPECT_LT(4.905 * std::abs(std::sin(q_rest.back())), 0.5);  // stuck where gravity is below the friction
  EXPECT_LT(v_rest, 1e-9);
  EXPECT_GT(v_pgs, 10 * v_rest);
}

}  // namespace
}  // namespace sinew::sim
