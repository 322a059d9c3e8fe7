// SPDX-License-Identifier: BSD-3-Clause
// Variable impedance: phase schedule, phase detection and hand guiding; see
// include/sinew/control/variable_impedance.hpp.
#include "sinew/control/variable_impedance.hpp"

#include <algorithm>
#include <cmath>

#include "sinew/error.hpp"

namespace sinew::control {
namespace {

constexpr double kTimeEps = 1e-9;  // sums of dt reach a duration up to rounding

bool valid(const Impedance& g) {
  return g.K.allFinite() && g.D.allFinite() && (g.K.array() >= 0).all() && (g.D.array() >= 0).all() && g.zeta >= 0;
}

Vector6 axes(double lin, double rot) { return (Vector6() << lin, lin, lin, rot, rot, rot).finished(); }

}  // namespace

const char* task_phase_name(TaskPhase p) {
  switch (p) {
    case TaskPhase::FreeApproach: return "free_approach";
    case TaskPhase::NearSurface: return "near_surface";
    case TaskPhase::MakingContact: return "making_contact";
    case TaskPhase::SteadyContact: return "steady_contact";
    case TaskPhase::Leaving: return "leaving";
  }
  return "?";
}

// ---- schedule ---------------------------------------------------------------------------

ImpedanceSchedule::ImpedanceSchedule(const std::array<Impedance, 5>& gains, double blend_time)
    : gains_(gains), blend_(blend_time) {
  for (const Impedance& g : gains)
    if (!valid(g)) throw ArgumentError("impedance schedule: gains must be finite and >= 0");
  if (!(blend_time >= 0) || !std::isfinite(blend_time)) throw ArgumentError("impedance schedule: blend time must be >= 0");
  reset();
}

ImpedanceSchedule ImpedanceSchedule::peg_in_hole(double blend_time) {
  Impedance free, near, touch, insert;
  free.K = axes(2000.0, 100.0);
  free.critical = true;
  near.K = axes(500.0, 30.0);
  near.critical = true;
  // making contact (and searching along the surface): the insertion axis already soft, the
  // rotations still stiff so a peg half over the hole does not tip into it and wedge
  touch.K << 1500.0, 1500.0, 30.0, 50.0, 50.0, 50.0;
  touch.D << 30.0, 30.0, 50.0, 2.0, 2.0, 2.0;
  // steady contact (inserting): the peg-in-hole example's gains, compliant in rotation so the
  // walls align the peg
  insert.K << 1500.0, 1500.0, 30.0, 5.0, 5.0, 5.0;
  insert.D << 30.0, 30.0, 50.0, 1.0, 1.0, 1.0;
  return ImpedanceSchedule({free, near, touch, insert, near}, blend_time);
}

void ImpedanceSchedule::reset(TaskPhase phase) noexcept {
  phase_ = phase;
  t_ = 0.0;
  now_ = from_ = gains(phase);
}

void ImpedanceSchedule::set_phase(TaskPhase phase) noexcept {
  if (phase == phase_) return;
  from_ = now_;
  phase_ = phase;
  t_ = 0.0;
}

const Impedance& ImpedanceSchedule::tick(double dt) noexcept {
  t_ += dt;
  const Impedance& to = gains(phase_);
  const double s = blend_ <= 0 ? 1.0 : std::min(1.0, t_ / blend_);
  now_.K = from_.K + s * (to.K - from_.K);
  now_.D = from_.D + s * (to.D - from_.D);
  now_.zeta = from_.zeta + s * (to.zeta - from_.zeta);
  now_.critical = to.critical;
  return now_;
}

// ---- phase detection --------------------------------------------------------------------

PhaseDetector::PhaseDetector(const PhaseDetectorParams& params) : p_(params) {
  if (!(params.near_distance >= 0) || !(params.contact_force > 0) || !(params.steady_speed >= 0) || !(params.steady_time >= 0))
    throw ArgumentError("phase detector: thresholds must be >= 0 (contact force > 0)");
}

void PhaseDetector::reset() noexcept {
  phase_ = TaskPhase::FreeApproach;
  steady_ = 0.0;
}

void PhaseDetector::leave() noexcept { phase_ = TaskPhase::Leaving; }

TaskPhase PhaseDetector::tick(double distance, double force, double speed, double dt) noexcept {
  const bool touching = force > p_.contact_force;
  switch (phase_) {
    case TaskPhase::FreeApproach:
      if (touching) phase_ = TaskPhase::MakingContact;
      else if (distance < p_.near_distance) phase_ = TaskPhase::NearSurface;
      break;
    case TaskPhase::NearSurface:
      if (touching) phase_ = TaskPhase::MakingContact;
      else if (distance > 2.0 * p_.near_distance) phase_ = TaskPhase::FreeApproach;  // hysteresis
      break;
    case TaskPhase::MakingContact:
      steady_ = touching && speed < p_.steady_speed ? steady_ + dt : 0.0;
      if (steady_ >= p_.steady_time - kTimeEps) phase_ = TaskPhase::SteadyContact;
      break;
    case TaskPhase::SteadyContact:
      break;
    case TaskPhase::Leaving:
      if (!touching && distance > p_.near_distance) phase_ = TaskPhase::FreeApproach;
      break;
  }
  if (phase_ != TaskPhase::MakingContact) steady_ = 0.0;
  return phase_;
}

// ---- hand guiding -----------------------------------------------------------------------

const char* hand_guiding_state_name(HandGuiding::State s) {
  switch (s) {
    case HandGuiding::State::Holding: return "holding";
    case HandGuiding::State::Guiding: return "guiding";
    case HandGuiding::State::Returning: return "returning";
  }
  return "?";
}

HandGuiding::HandGuiding(const HandGuidingParams& params) : p_(params) {
  const HandGuidingParams& p = params;
  if (!(p.enter_force > p.exit_force) || !(p.exit_force >= 0) || !(p.exit_time >= 0) || !(p.ramp_time >= 0) ||
      !(p.stiffness >= 0) || !(p.rot_stiffness >= 0) || !(p.damping >= 0) || !(p.rot_damping >= 0))
    throw ArgumentError("hand guiding: need enter_force > exit_force >= 0 and non-negative times and gains");
  reset();
}

void HandGuiding::reset() noexcept {
  state_ = State::Holding;
  timer_ = 0.0;
  reanchor_ = false;
  gains_.D = axes(p_.damping, p_.rot_damping);
  gains_.critical = false;
  set_stiffness(1.0);
}

void HandGuiding::set_stiffness(double fraction) noexcept { gains_.K = fraction * axes(p_.stiffness, p_.rot_stiffness); }

const Impedance& HandGuiding::tick(double force, double dt) noexcept {
  reanchor_ = false;
  switch (state_) {
    case State::Holding:
      if (force > p_.enter_force) {
        state_ = State::Guiding;
        timer_ = 0.0;
        set_stiffness(0.0);
      }
      break;
    case State::Guiding:
      timer_ = force < p_.exit_force ? timer_ + dt : 0.0;
      if (timer_ >= p_.exit_time - kTimeEps) {
        state_ = State::Returning;
        timer_ = 0.0;
        reanchor_ = true;
      }
      break;
    case State::Returning: {
      if (force > p_.enter_force) {
        state_ = State::Guiding;
        timer_ = 0.0;
        set_stiffness(0.0);
        break;
      }
      timer_ += dt;
      const double s = p_.ramp_time <= 0 ? 1.0 : std::min(1.0, timer_ / p_.ramp_time);
      set_stiffness(timer_ >= p_.ramp_time - kTimeEps ? 1.0 : s);
      if (timer_ >= p_.ramp_time - kTimeEps) state_ = State::Holding;
      break;
    }
  }
  return gains_;
}

}  // namespace sinew::control
