// SPDX-License-Identifier: BSD-3-Clause
// Raibert's hopper: the controller alone (state machine, thrust energy law against a 1-D
// integration, foot placement, attitude servo and its friction limit, no allocation, bad options),
// the simulated machine against closed forms (the passive bounce's stance time, ballistic flight),
// and the scenarios of issue 17 (60 s in place, speed steps, variants of speed, height and
// segment, the lowest trackable speed). Under the sanitizers (the Debug job, some 25 times
// slower) the scenarios are shorter: that job looks for memory and undefined-behaviour errors on the
// same code paths; the Release job checks the figures in full.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "alloc_counter.hpp"
#include "sinew/error.hpp"
#include "sinew/kinematics/center_of_mass.hpp"
#include "sinew/locomotion/raibert_hopper.hpp"
#include "sinew/sim/mjcf.hpp"
#include "sinew/sim/simulator.hpp"
#include "tools/hop.hpp"

namespace sinew::locomotion {
namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif

const std::string kScene = std::string(SINEW_MODELS_DIR) + "/scenes/hopper.xml";

// ---- the controller alone ----

TEST(RaibertHopper, StanceTimeClosedFormMatchesAnIntegration) {
  // M x'' = M g - k x from x = 0, x' = v, to the return to x = 0, by RK4 at 1 us
  for (const double v : {0.5, 1.7, 3.0}) {
    const double M = 10.0, k = 1000.0, g = 9.81, h = 1e-6;
    double x = 0.0, xd = v, t = 0.0;
    auto acc = [&](double p) { return g - k / M * p; };
    do {
      const double k1x = xd, k1v = acc(x), k2x = xd + 0.5 * h * k1v, k2v = acc(x + 0.5 * h * k1x);
      const double k3x = xd + 0.5 * h * k2v, k3v = acc(x + 0.5 * h * k2x), k4x = xd + h * k3v, k4v = acc(x + h * k3x);
      x += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x), xd += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v), t += h;
    } while (x > 0.0);
    EXPECT_NEAR(spring_mass_stance_time(M, k, g, v), t, 2e-6) << v;
  }
  // without gravity, half the spring's period
  EXPECT_NEAR(spring_mass_stance_time(10.0, 1000.0, 1e-12, 1.0), std::numbers::pi * std::sqrt(10.0 / 1000.0), 1e-9);
}

HopperState flying(double z, double zdot) {
  HopperState s;
  s.z = z, s.zdot = zdot, s.leg_length = 1.0;
  return s;
}

TEST(RaibertHopper, StateMachineFollowsTheLegAndTheContact) {
  RaibertHopper h;
  HopperState s = flying(1.2, -1.0);
  s.t = 0.0;
  h.update(s);
  EXPECT_EQ(h.phase(), HopperPhase::Flight);
  s.t = 0.1, s.z = 1.03, s.contact = true;  // touch-down
  h.update(s);
  EXPECT_EQ(h.phase(), HopperPhase::Compression);
  EXPECT_EQ(h.touchdowns(), 1);
  EXPECT_DOUBLE_EQ(h.touchdown_height(), 1.03);
  s.t = 0.2, s.z = 0.9, s.leg_length = 0.87, s.leg_rate = -0.3, s.zdot = -0.3;  // still shortening
  h.update(s);
  EXPECT_EQ(h.phase(), HopperPhase::Compression);
  s.t = 0.25, s.z = 0.88, s.leg_length = 0.85, s.leg_rate = 0.0, s.zdot = 0.0;  // the bottom
  const HopperCommand u = h.update(s);
  EXPECT_EQ(h.phase(), HopperPhase::Thrust);
  EXPECT_GT(h.thrust(), 0.0);
  EXPECT_DOUBLE_EQ(u.leg_force, h.thrust());
  s.t = 0.4, s.z = 1.03, s.leg_length = 0.999, s.leg_rate = 1.5, s.zdot = 1.5;  // back at the rest length
  const HopperCommand f = h.update(s);
  EXPECT_EQ(h.phase(), HopperPhase::Flight);
  EXPECT_EQ(f.leg_force, 0.0);
  // the foot is still on the ground: no leg servo yet, the stance time not yet measured
  s.hip = 0.1;
  EXPECT_EQ(f.hip_torque, 0.0);
  EXPECT_EQ(h.update(s).hip_torque, 0.0);
  s.t = 0.42, s.contact = false, s.leg_rate = 0.0;  // the foot leaves the ground
  EXPECT_NE(h.update(s).hip_torque, 0.0);
  EXPECT_NEAR(h.stance_time(), 0.32, 1e-12);  // touch-down at 0.1, lift-off at 0.42
  // a contact right after the lift-off (within min_flight) is no touch-down
  s.t = 0.43, s.contact = true;
  h.update(s);
  EXPECT_EQ(h.phase(), HopperPhase::Flight);
  s.t = 0.6;
  h.update(s);
  EXPECT_EQ(h.phase(), HopperPhase::Compression);
  EXPECT_EQ(h.touchdowns(), 2);
}

// The thrust chosen at the bottom, applied to the 1-D vertical machine (the foot fixed, the body on
// the spring plus F, then the leg jerked off the ground with momentum conserved), rises the body to
// the commanded height above its touch-down height: an integration, not the law's algebra.
TEST(RaibertHopper, ThrustEnergyLawGivesTheApexWanted) {
  for (const double height : {0.08, 0.15, 0.3})
    for (const double delta : {0.06, 0.12, 0.2}) {
      HopperOptions o;
      o.height = height, o.height_adaptation = 0.0;
      RaibertHopper h(o);
      const double z_td = 1.03;
      HopperState s = flying(z_td + 0.1, -1.0);
      s.t = 0.0;
      h.update(s);
      s.t = 0.1, s.z = z_td, s.contact = true;
      h.update(s);
      s.t = 0.3, s.z = z_td - delta, s.leg_length = 1.0 - delta, s.leg_rate = 0.0, s.zdot = 0.0;
      h.update(s);
      ASSERT_EQ(h.phase(), HopperPhase::Thrust);
      const double F = h.thrust(), M = o.body_mass, m = o.leg_mass, k = o.spring_stiffness, g = o.gravity;
      double z = s.z, v = 0.0;
      const double dt = 1e-6;
      while (z < z_td) {  // the leg's length is z - (z_td - L0): back at L0 when z = z_td
        const double a = (k * (z_td - z) + F) / M - g;
        v += a * dt, z += v * dt;
      }
      const double v_after = M * v / (M + m);
      EXPECT_NEAR(z + v_after * v_after / (2 * g) - z_td, height, 2e-3) << "height " << height << ", compression " << delta;
    }
}

TEST(RaibertHopper, FootPlacementIsTheNeutralPointPlusTheSpeedCorrection) {
  HopperOptions o;
  o.speed = 0.5, o.speed_gain = 0.08, o.stance_time = 0.3, o.leg_mass = 0.0;  // no leg mass: the CoM moves with the body
  RaibertHopper h(o);
  HopperState s = flying(1.2, 0.5);
  s.xdot = 0.8;
  const HopperCommand u = h.update(s);
  const double x_f = 0.8 * 0.3 / 2 + 0.08 * (0.8 - 0.5);
  EXPECT_NEAR(h.foot_placement(), x_f, 1e-12);
  EXPECT_NEAR(h.leg_angle_target(), std::asin(x_f / 1.0), 1e-12);
  // the leg is vertical, the target ahead: the torque turns the leg forward (theta = -(pitch + hip) grows)
  EXPECT_LT(u.hip_torque, 0.0);
  EXPECT_NEAR(u.hip_torque, -o.leg_kp * std::asin(x_f), 1e-9);
  // at the target, at rest: no torque
  s.hip = -std::asin(x_f);
  EXPECT_NEAR(h.update(s).hip_torque, 0.0, 1e-9);
  // the leg's own swing counts in the centre of mass's speed (a 1 kg leg of an 11 kg hopper)
  RaibertHopper with_leg;
  s.hip = 0.0, s.hip_rate = -1.0;  // theta_dot = +1: the leg's centre of mass, 0.5 m down, moves forward at 0.5 m/s
  with_leg.update(s);
  EXPECT_NEAR(with_leg.forward_speed(), 0.8 + 1.0 / 11.0 * 0.5, 1e-12);
  // and the placement clamps at the largest leg angle
  HopperOptions fast = o;
  fast.max_leg_angle = 0.2;
  RaibertHopper c(fast);
  s.xdot = 5.0, s.hip_rate = 0.0;
  c.update(s);
  EXPECT_NEAR(c.leg_angle_target(), 0.2, 1e-12);
}

TEST(RaibertHopper, AttitudeServoInStanceWithinTheFrictionLimit) {
  RaibertHopper h;
  const HopperOptions& o = h.options();
  HopperState s = flying(1.2, -1.0);
  h.update(s);
  s.t = 0.1, s.contact = true;
  h.update(s);
  ASSERT_EQ(h.phase(), HopperPhase::Compression);
  // nose down (pitch > 0): a positive torque on the leg, whose reaction (-tau) pitches the body back
  s.t = 0.15, s.leg_length = 0.9, s.leg_rate = -0.5, s.pitch = 0.02, s.pitch_rate = 0.1;
  const double tau = o.attitude_kp * 0.02 + o.attitude_kd * 0.1;
  EXPECT_NEAR(h.update(s).hip_torque, tau, 1e-9);
  // a pitch the foot's friction cannot hold: mu L k delta
  s.pitch = 0.5;
  EXPECT_NEAR(h.update(s).hip_torque, o.friction * 0.9 * o.spring_stiffness * 0.1, 1e-9);
  s.pitch = -0.5;
  EXPECT_NEAR(h.update(s).hip_torque, -o.friction * 0.9 * o.spring_stiffness * 0.1, 1e-9);
}

TEST(RaibertHopper, UpdateDoesNotAllocate) {
  RaibertHopper h;
  HopperState s = flying(1.2, -1.0);
  test::Counter counter;
  for (int i = 0; i < 2000; ++i) {
    s.t = 1e-3 * i;
    s.contact = (i / 300) % 2 == 1;
    s.leg_length = s.contact ? 0.9 : 1.0, s.leg_rate = (i % 300) < 150 ? -0.5 : 0.5;
    h.update(s);
    h.set_speed(0.3);
  }
  EXPECT_EQ(counter.count(), 0);
}

TEST(RaibertHopper, RefusesBadOptionsAndCommands) {
  auto message = [](const HopperOptions& o) {
    try {
      RaibertHopper h(o);
    } catch (const ArgumentError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  HopperOptions o;
  o.body_mass = -1.0;
  EXPECT_NE(message(o).find("HopperOptions::body_mass must be in ["), std::string::npos) << message(o);
  o = {}, o.height = NAN;
  EXPECT_NE(message(o).find("HopperOptions::height"), std::string::npos);
  o = {}, o.leg_com = 2.0;
  EXPECT_NE(message(o).find("leg_com"), std::string::npos);
  o = {}, o.stance_time = 0.0;
  EXPECT_NE(message(o).find("stance_time"), std::string::npos);
  RaibertHopper h;
  EXPECT_FALSE(h.set_speed(NAN));
  EXPECT_FALSE(h.set_speed(11.0));
  EXPECT_FALSE(h.set_height(0.0));
  EXPECT_TRUE(h.set_speed(-0.4));
  EXPECT_EQ(h.options().speed, -0.4);
}

// ---- the simulated machine against closed forms ----

struct Machine {
  sim::Scene scene = sim::load_mjcf(kScene);
  Model& m = scene.model;
  int qz, ql, qh, vl;
  int foot;
  Machine() {
    qz = m.joints[static_cast<std::size_t>(m.joint_id("z"))].idx_q;
    qh = m.joints[static_cast<std::size_t>(m.joint_id("hip"))].idx_q;
    ql = m.joints[static_cast<std::size_t>(m.joint_id("leg"))].idx_q;
    vl = m.joints[static_cast<std::size_t>(m.joint_id("leg"))].idx_v;
    foot = scene.find_geom("foot");
  }
  double foot_force(const sim::Simulator& s) const {
    double f = 0.0;
    for (int i = 0; i < s.ncontacts(); ++i)
      if (s.contacts()[static_cast<std::size_t>(i)].geom_b == foot) f += s.contact_force(i).z();
      else if (s.contacts()[static_cast<std::size_t>(i)].geom_a == foot) f -= s.contact_force(i).z();
    return f;
  }
};

TEST(HopperSim, SceneIsRaibertsMachine) {
  Machine h;
  EXPECT_EQ(h.m.nq, 5);
  EXPECT_NEAR(h.m.total_mass(), 11.0, 1e-12);
  EXPECT_NEAR(h.m.inertias[static_cast<std::size_t>(h.m.joint_id("pitch"))].mass, 10.0, 1e-12);
  EXPECT_NEAR(h.m.inertias[static_cast<std::size_t>(h.m.joint_id("leg"))].mass, 1.0, 1e-12);
  EXPECT_NEAR(h.scene.stiffness[h.vl], 1000.0, 1e-12);
  EXPECT_NEAR(h.scene.options.dt, 1e-3, 1e-15);
  EXPECT_EQ(h.scene.actuators.size(), 2u);
}

// No control, the leg vertical, dropped from a height: the stance (the spring compressed) lasts the
// closed form of the 10 kg body on the 1000 N/m spring landing at sqrt(2 g h) (the 1 kg leg below
// the spring stops at the touch-down), within the soft contact's few milliseconds.
TEST(HopperSim, PassiveBounceStanceTimeIsTheSpringMassClosedForm) {
  Machine h;
  for (const double drop : {0.05, 0.15, 0.3}) {
    sim::Simulator s(h.scene);
    VectorX q = VectorX::Zero(h.m.nq), v = VectorX::Zero(h.m.nv);
    q[h.qz] = 1.0 + 0.03 + drop;  // the foot's bottom `drop` above the floor
    s.set_state(q, v);
    // the stance of the spring-mass: the spring compressed (the leg shorter than its rest length)
    double t_on = -1, t_off = -1, v_td = 0;
    for (int k = 0; k < 3000 && t_off < 0; ++k) {
      const double vz = s.v()[h.m.joints[static_cast<std::size_t>(h.m.joint_id("z"))].idx_v];
      ASSERT_EQ(s.step(), sim::StepStatus::Running);
      const bool compressed = s.q()[h.ql] < -1e-6;
      if (compressed && t_on < 0) t_on = s.time() - 1e-3, v_td = -vz;
      if (!compressed && t_on >= 0) t_off = s.time() - 1e-3;
    }
    ASSERT_GT(t_off, 0.0) << drop;
    EXPECT_NEAR(v_td, std::sqrt(2 * 9.81 * drop), 0.01 * std::sqrt(2 * 9.81 * drop) + 0.01) << drop;
    const double closed = spring_mass_stance_time(10.0, 1000.0, 9.81, v_td);
    EXPECT_NEAR(t_off - t_on, closed, 0.03 * closed) << "drop " << drop;
  }
}

// Hopping under the controller: in each flight the whole hopper's centre of mass moves as a
// projectile (x linear, z a parabola of -g), whatever the hip torque does inside it.
TEST(HopperSim, FlightIsBallistic) {
  Machine h;
  sim::Simulator s(h.scene);
  VectorX q = VectorX::Zero(h.m.nq), v = VectorX::Zero(h.m.nv);
  q[h.qz] = 1.0 + 0.03 + 0.15;
  s.set_state(q, v);
  HopperOptions o;
  o.speed = 0.5;
  RaibertHopper c(o);
  Data d(h.m);
  auto joint_q = [&](const char* n) { return h.m.joints[static_cast<std::size_t>(h.m.joint_id(n))].idx_q; };
  auto joint_v = [&](const char* n) { return h.m.joints[static_cast<std::size_t>(h.m.joint_id(n))].idx_v; };
  bool contact = false;
  int flights = 0;
  std::vector<std::pair<double, Vector3>> flight;  // (t, CoM) of the current flight
  double worst_z = 0, worst_x = 0;
  for (int k = 0; k < 4000; ++k) {
    HopperState st;
    st.t = s.time();
    st.x = s.q()[joint_q("x")], st.z = s.q()[joint_q("z")], st.pitch = s.q()[joint_q("pitch")], st.hip = s.q()[joint_q("hip")];
    st.leg_length = 1.0 + s.q()[joint_q("leg")];
    st.xdot = s.v()[joint_v("x")], st.zdot = s.v()[joint_v("z")], st.pitch_rate = s.v()[joint_v("pitch")];
    st.hip_rate = s.v()[joint_v("hip")], st.leg_rate = s.v()[joint_v("leg")];
    st.contact = contact;
    const HopperCommand u = c.update(st);
    s.controls() << u.hip_torque, u.leg_force;
    ASSERT_EQ(s.step(), sim::StepStatus::Running);
    contact = h.foot_force(s) > 1.0;
    const bool airborne = s.ncontacts() == 0;
    if (airborne && c.touchdowns() > 0) {
      flight.emplace_back(s.time(), center_of_mass(h.m, d, s.q()));
    } else if (!flight.empty()) {
      if (flight.size() > 100) {  // a flight: from its first two samples, the projectile through them
        ++flights;
        const double t0 = flight[0].first, dt = flight[1].first - t0;
        const Vector3 c0 = flight[0].second, v0 = (flight[1].second - c0) / dt + Vector3(0, 0, 0.5 * 9.81 * dt);
        for (const auto& [t, p] : flight) {
          // semi-implicit Euler puts a projectile's positions on the parabola exactly (v0: the first
          // step's velocity plus g dt / 2); the hopper's joints make the centre of mass's steps nonlinear
          const double tau = t - t0;
          worst_z = std::max(worst_z, std::abs(p.z() - (c0.z() + tau * v0.z() - 0.5 * 9.81 * tau * tau)));
          worst_x = std::max(worst_x, std::abs(p.x() - (c0.x() + tau * v0.x())));
        }
      }
      flight.clear();
    }
  }
  EXPECT_GE(flights, 3);
  EXPECT_LT(worst_z, 1e-3);  // a 1 % error of g would be 6 mm over a 0.35 s flight
  EXPECT_LT(worst_x, 1e-3);
}

// ---- the scenarios ----

tools::HopConfig scenario(std::vector<double> speeds, double segment, double height) {
  tools::HopConfig c;
  c.speeds = std::move(speeds), c.segment = kSanitized ? std::min(segment, 3.0) : segment, c.height = height;
  c.sweep = false, c.record = false;
  return c;
}

void expect_accepted(const tools::HopResult& r, const tools::HopConfig& c, const std::string& what) {
  EXPECT_TRUE(r.stable) << what << ": " << r.message;
  if (kSanitized) return;  // a few hops: the figures are the Release job's
  EXPECT_TRUE(r.success) << what << ": " << r.message;
  for (const tools::HopSegmentResult& s : r.segments) {
    EXPECT_TRUE(s.tracked) << what << ": " << s.speed_command << " m/s tracked from hop " << s.hops_to_track;
    EXPECT_LE(s.hops_to_track, 10) << what;
    EXPECT_NEAR(s.speed_mean, s.speed_command, c.tolerance) << what;
  }
  EXPECT_LE(r.pitch_max, 0.1) << what;
  EXPECT_LE(r.height_error, 0.1) << what << " (mean height " << r.height_mean << ")";
  EXPECT_TRUE(r.acceptance) << what;
}

TEST(HopperScenario, HopsInPlaceForSixtySeconds) {
  const tools::HopConfig c = scenario({0.0}, 60.0, 0.15);
  const tools::HopResult r = tools::run_hop(c);
  expect_accepted(r, c, "in place");
  EXPECT_NEAR(r.duration, c.segment, 2e-3);
  // hop period: the spring-mass stance landing at sqrt(2 g h) and a flight of 2 sqrt(2 h / g)
  const double period = spring_mass_stance_time(10.0, 1000.0, 9.81, std::sqrt(2 * 9.81 * 0.15)) + 2 * std::sqrt(2 * 0.15 / 9.81);
  ASSERT_GE(r.hops, 2);
  const double mean = (r.hop_list.back().t_next - r.hop_list.front().t_touchdown) / r.hops;
  EXPECT_NEAR(mean, period, 0.05 * period);
  EXPECT_GE(r.hops, static_cast<int>(c.segment / period) - 2);
  if (!kSanitized) {
    EXPECT_NEAR(r.height_mean, 0.15, 0.015);
    EXPECT_LT(r.max_slip, 0.01);
  }
}

TEST(HopperScenario, SpeedStepsZeroHalfOne) {
  const tools::HopConfig c = scenario({0.0, 0.5, 1.0}, 10.0, 0.15);
  const tools::HopResult r = tools::run_hop(c);
  expect_accepted(r, c, "0 -> 0.5 -> 1.0");
  ASSERT_EQ(r.segments.size(), 3u);
  // the hops' travel adds up to the body's (hop speeds times their durations)
  double travel = 0.0;
  for (const tools::Hop& h : r.hop_list) travel += h.speed * (h.t_next - h.t_touchdown);
  if (!kSanitized) {
    EXPECT_NEAR(travel, 0.5 * 10 + 1.0 * 10, 2.0);
  }
}

TEST(HopperScenario, OtherSpeedsHeightsAndSegments) {
  struct Case {
    std::vector<double> speeds;
    double segment, height;
  };
  const Case cases[] = {
      {{0.3, 0.8}, 8.0, 0.1},
      {{0.0, 0.7, 0.2}, 9.0, 0.25},
      {{1.2, 0.4}, 10.0, 0.2},
      {{0.6}, 6.0, 0.35},
  };
  for (const Case& k : cases) {
    if (kSanitized && &k != &cases[0]) continue;
    const tools::HopConfig c = scenario(k.speeds, k.segment, k.height);
    char what[160];
    std::snprintf(what, sizeof what, "height %g, %zu speeds from %g, segment %g s", k.height, k.speeds.size(), k.speeds.front(), k.segment);
    expect_accepted(tools::run_hop(c), c, what);
  }
}

TEST(HopperScenario, LowestTrackableSpeedIsTheSweepsTrackedTail) {
  tools::HopConfig c = scenario({0.0}, 8.0, 0.15);
  c.sweep = true;
  if (kSanitized) c.sweep_max = 0.1;
  const tools::HopResult r = tools::run_hop(c);
  ASSERT_FALSE(r.sweep.empty());
  if (kSanitized) return;
  ASSERT_TRUE(std::isfinite(r.lowest_trackable_speed));
  for (const tools::SweepPoint& p : r.sweep) {
    if (p.speed >= r.lowest_trackable_speed - 1e-9) {
      EXPECT_TRUE(p.tracked) << p.speed;
      EXPECT_NEAR(p.speed_mean, p.speed, std::max(c.sweep_abs, c.sweep_rel * p.speed)) << p.speed;
    }
  }
  // the swept speed below it was not tracked (else it would be the answer)
  const std::size_t lowest = static_cast<std::size_t>(std::lround(r.lowest_trackable_speed / c.sweep_step)) - 1;
  if (lowest > 0) {
    EXPECT_FALSE(r.sweep[lowest - 1].tracked);
  }
}

TEST(HopperScenario, RefusesBadInput) {
  auto message = [](const tools::HopConfig& c) {
    try {
      tools::run_hop(c);
    } catch (const ArgumentError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(scenario({-0.1}, 5, 0.15)).find("--speeds"), std::string::npos);
  EXPECT_NE(message(scenario({NAN}, 5, 0.15)).find("--speeds"), std::string::npos);
  EXPECT_NE(message(scenario({}, 5, 0.15)).find("--speeds"), std::string::npos);
  EXPECT_NE(message(scenario({0.3}, 0.0, 0.15)).find("--segment"), std::string::npos);
  EXPECT_NE(message(scenario({0.3}, 5, 0.01)).find("--height must be in [0.05, 0.4] m"), std::string::npos);
  tools::HopConfig c = scenario({0.3}, 5, 0.15);
  c.controller.speed_gain = -1.0;
  EXPECT_NE(message(c).find("speed_gain"), std::string::npos);
}

}  // namespace
}  // namespace sinew::locomotion
