// SPDX-License-Identifier: BSD-3-Clause
// The peg-in-hole task's phases and references (include/tools/peg_in_hole.hpp).
//   approach: p(t) = p0 + s(t) (p1 - p0), R(t) = R0 exp3(s(t) log3(R0^T R1)), s a rest-to-rest
//             quintic over T_approach
//   search:   Archimedean spiral r = b theta, b = pitch / (2 pi), swept at constant speed v:
//             arc length s = b theta^2 / 2 (for r >> b), so theta(t) = sqrt(2 v t / b)
#include <algorithm>
#include <cmath>

#include "sinew/control/trajectory.hpp"
#include "tools/peg_in_hole.hpp"
#include "sinew/spatial/so3.hpp"

namespace sinew::demo {

namespace {
constexpr double kApproachTime = 2.0, kSettleTime = 0.3, kAbove = 0.015, kReach = 0.005;
constexpr double kDescentSpeed = 0.01, kContactForce = 2.0, kDescentDepth = 0.04;
constexpr double kPitch = 0.35e-3, kSearchSpeed = 0.008, kPush = 4.0, kDropped = 0.0015;
constexpr double kInsertTime = 4.0, kHoldTime = 0.5, kInsertSpeed = 0.02, kInsertPush = 1.0;
constexpr double kStill = 0.002;       // m/s
constexpr double kSearchBelow = 0.01;  // m: the search reference below the contact point
constexpr double kFrictionShare = 0.9;  // of the expected friction fed forward (an over-estimate would lead the spiral)
const double kPi = std::acos(-1.0);

control::TaskPhase schedule_phase(PegInHoleTask::Phase p) {
  using P = PegInHoleTask::Phase;
  switch (p) {
    case P::Approach: return control::TaskPhase::FreeApproach;
    case P::Descend: return control::TaskPhase::NearSurface;
    case P::Search: return control::TaskPhase::MakingContact;
    default: return control::TaskPhase::SteadyContact;
  }
}
}  // namespace

const char* PegInHoleTask::phase_name(Phase p) {
  switch (p) {
    case Phase::Approach: return "approach";
    case Phase::Descend: return "descend";
    case Phase::Search: return "search";
    case Phase::Insert: return "insert";
    case Phase::Hold: return "hold";
    case Phase::Done: return "done";
    case Phase::Failed: return "failed";
  }
  return "?";
}

PegInHoleTask::PegInHoleTask(const PegInHoleConfig& config, const SE3& start)
    : c_(config), start_(start), top_(config.block_height), schedule_(control::ImpedanceSchedule::peg_in_hole(0.2)),
      approach_(control::Polynomial::quintic(0, 0, 0, 1, 0, 0, kApproachTime)) {
  above_.rotation = Vector3(1, -1, -1).asDiagonal();  // peg axis down, square to the block
  above_.translation = Vector3(c_.hole.x(), c_.hole.y(), top_ + kAbove);
  search_center_ = above_.translation;
  ref_.pose = start;
  schedule_.reset(control::TaskPhase::FreeApproach);
}

void PegInHoleTask::enter(Phase p, double t) noexcept {
  phase_ = p;
  t_phase_ = t;
  schedule_.set_phase(schedule_phase(p));
}

void PegInHoleTask::fail(const char* why, double t) noexcept {
  message_ = why;
  phase_ = Phase::Failed;
  t_phase_ = t;
}

const control::TaskReference& PegInHoleTask::tick(double t, const SE3& tip, double speed, const Vector3& force) noexcept {
  schedule_.tick(t - t_last_);
  t_last_ = t;
  const double tau = t - t_phase_;
  ref_.velocity.setZero();
  ref_.acceleration.setZero();
  switch (phase_) {
    case Phase::Approach: {
      const control::TrajectoryPoint p = approach_.sample(tau);
      const Vector3 dp = above_.translation - start_.translation;
      const Vector3 w = log3(start_.rotation.transpose() * above_.rotation);
      ref_.pose.translation = start_.translation + p.q * dp;
      ref_.pose.rotation = start_.rotation * exp3(p.q * w);
      ref_.velocity << p.v * dp, p.v * (start_.rotation * w);
      ref_.acceleration << p.a * dp, p.a * (start_.rotation * w);
      if (tau >= kApproachTime + kSettleTime) {
        if ((tip.translation - above_.translation).norm() > kReach) fail("the approach pose is out of reach", t);
        else enter(Phase::Descend, t);
      }
      break;
    }
    case Phase::Descend:
      ref_.pose = above_;
      ref_.pose.translation.z() -= kDescentSpeed * tau;
      ref_.velocity[2] = -kDescentSpeed;
      if (depth(tip) > kDropped) {  // straight in: the estimate was good enough
        hold_xy_ = tip.translation;
        enter(Phase::Insert, t);
      } else if (force.norm() > kContactForce) {
        search_center_ = above_.translation;
        search_center_.z() = tip.translation.z() - kSearchBelow;  // no step in the z reference
        enter(Phase::Search, t);
      } else if (tau * kDescentSpeed > kDescentDepth) {
        fail("no surface below the hole estimate", t);
      }
      break;
    case Phase::Search: {
      const double b = kPitch / (2 * kPi), theta = std::sqrt(2 * kSearchSpeed * tau / b) + 1e-9;
      const double r = b * theta, thetad = kSearchSpeed / (b * theta);
      ref_.pose = above_;
      ref_.pose.translation = search_center_ + r * Vector3(std::cos(theta), std::sin(theta), 0);
      ref_.velocity.head<2>() = b * thetad * Eigen::Vector2d(std::cos(theta), std::sin(theta)) +
                                r * thetad * Eigen::Vector2d(-std::sin(theta), std::cos(theta));
      if (depth(tip) > kDropped) {
        hold_xy_ = tip.translation;
        enter(Phase::Insert, t);
      } else if (r > c_.max_search_radius) {
        fail("hole not found within the search radius", t);
      }
      break;
    }
    case Phase::Insert:
      // down at a set speed (the damping governs it), gently pressed, the lateral reference where
      // the peg dropped in: the walls guide it
      ref_.pose = above_;
      ref_.pose.translation.head<2>() = hold_xy_.head<2>();
      ref_.pose.translation.z() = std::max(hold_xy_.z() - kInsertSpeed * tau, top_ - c_.block_height);
      ref_.velocity[2] = -kInsertSpeed;
      if (depth(tip) >= c_.required_depth) {
        hold_xy_ = tip.translation;
        enter(Phase::Hold, t);
      } else if (tau > kInsertTime) {
        fail("the insertion stalled", t);
      }
      break;
    case Phase::Hold:
      ref_.pose = above_;
      ref_.pose.translation = hold_xy_;
      if (tau >= kHoldTime && speed < kStill) phase_ = Phase::Done, message_ = "inserted";
      else if (tau > kInsertTime) fail("the peg does not come to rest in the hole", t);
      break;
    case Phase::Done:
    case Phase::Failed:
      break;
  }
  ref_.wrench.setZero();
  if (phase_ == Phase::Search) {
    ref_.wrench[2] = -kPush;
    // friction feed-forward along the sweep: Coulomb friction mu F_n against the motion would hold
    // the peg mu F_n / K (about 1 mm) behind the spiral, which then never passes within the
    // clearance of a hole near its centre
    const Eigen::Vector2d v = ref_.velocity.head<2>();
    if (v.norm() > 1e-9) ref_.wrench.head<2>() = kFrictionShare * c_.friction_estimate * std::max(0.0, force.z()) * v.normalized();
  }
  if (phase_ == Phase::Insert) ref_.wrench[2] = -kInsertPush;
  return ref_;
}

}  // namespace sinew::demo
