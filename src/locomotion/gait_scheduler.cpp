// SPDX-License-Identifier: BSD-3-Clause
// Periodic gaits and their scheduler (locomotion/gait.hpp).
#include <cmath>
#include <limits>

#include "sinew/error.hpp"
#include "sinew/locomotion/gait.hpp"

namespace sinew::locomotion {
namespace {

double wrap01(double x) noexcept { return x - std::floor(x); }

Gait make(const char* name, double period, std::array<double, kLegs> offset, double duty) {
  Gait g;
  g.name = name, g.period = period, g.offset = offset;
  g.duty.fill(duty);
  return g;
}

}  // namespace

bool Gait::standing() const noexcept {
  for (double d : duty)
    if (d < 1.0) return false;
  return true;
}

const char* gait_names() noexcept { return "stand, trot, pace, bound, pronk, walk"; }

Gait gait_by_name(const std::string& name) {
  if (name == "stand") return make("stand", 0.3, {0, 0, 0, 0}, 1.0);
  if (name == "trot") return make("trot", 0.3, {0, 0.5, 0.5, 0}, 0.5);
  if (name == "pace") return make("pace", 0.3, {0, 0.5, 0, 0.5}, 0.5);
  if (name == "bound") return make("bound", 0.3, {0, 0, 0.5, 0.5}, 0.5);
  if (name == "pronk") return make("pronk", 0.3, {0, 0, 0, 0}, 0.5);
  if (name == "walk") return make("walk", 0.6, {0, 0.5, 0.75, 0.25}, 0.75);
  throw ArgumentError("gait '" + name + "' is unknown; the gaits are " + gait_names());
}

void check(const Gait& g) {
  if (!(g.period > 0.0 && g.period <= 10.0))
    throw ArgumentError("gait " + g.name + ": period " + std::to_string(g.period) + " s is outside (0, 10]");
  for (int i = 0; i < kLegs; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (!(g.offset[k] >= 0.0 && g.offset[k] < 1.0))
      throw ArgumentError("gait " + g.name + ": offset[" + std::to_string(i) + "] = " + std::to_string(g.offset[k]) +
                          " is outside [0, 1)");
    if (!(g.duty[k] > 0.0 && g.duty[k] <= 1.0))
      throw ArgumentError("gait " + g.name + ": duty[" + std::to_string(i) + "] = " + std::to_string(g.duty[k]) +
                          " is outside (0, 1]");
  }
}

GaitScheduler::GaitScheduler(const Gait& gait) : gait_(gait), next_(gait) {
  check(gait);
  next_.name.reserve(16);
  gait_.name.reserve(16);
}

void GaitScheduler::request(const Gait& gait) {
  check(gait);
  if (gait_.standing()) {  // from a stand every pattern may start at once, from its beginning
    gait_ = gait, phase_ = 0.0, pending_ = false;
    return;
  }
  next_ = gait, pending_ = true;
}

bool GaitScheduler::stance_in(const Gait& g, int leg, double phi) noexcept {
  const auto k = static_cast<std::size_t>(leg);
  if (g.duty[k] >= 1.0) return true;
  return wrap01(phi - g.offset[k]) < g.duty[k];
}

void GaitScheduler::advance(double dt) noexcept {
  if (!(dt > 0.0)) return;
  const double p = phase_ + dt / gait_.period;
  if (p < 1.0) {
    phase_ = p;
    return;
  }
  if (pending_) {  // the requested gait starts at the wrap, with the time left over
    const double rest = (p - 1.0) * gait_.period;
    gait_ = next_, pending_ = false;
    phase_ = wrap01(rest / gait_.period);
    return;
  }
  phase_ = wrap01(p);
}

bool GaitScheduler::stance(int leg) const noexcept { return stance_in(gait_, leg, phase_); }

double GaitScheduler::progress(int leg) const noexcept {
  const auto k = static_cast<std::size_t>(leg);
  const double d = gait_.duty[k];
  if (d >= 1.0) return 0.0;
  const double s = wrap01(phase_ - gait_.offset[k]);
  return s < d ? s / d : (s - d) / (1.0 - d);
}

bool GaitScheduler::stance_at(int leg, double t) const noexcept {
  const double p = phase_ + t / gait_.period;
  if (p < 1.0 || !pending_) return stance_in(gait_, leg, p);
  return stance_in(next_, leg, (p - 1.0) * gait_.period / next_.period);
}

double GaitScheduler::stance_time(int leg) const noexcept { return gait_.duty[static_cast<std::size_t>(leg)] * gait_.period; }

double GaitScheduler::swing_time(int leg) const noexcept {
  return (1.0 - gait_.duty[static_cast<std::size_t>(leg)]) * gait_.period;
}

double GaitScheduler::time_left(int leg) const noexcept {
  const auto k = static_cast<std::size_t>(leg);
  const double d = gait_.duty[k];
  if (d >= 1.0) return std::numeric_limits<double>::infinity();
  const double s = wrap01(phase_ - gait_.offset[k]);
  return (s < d ? d - s : 1.0 - s) * gait_.period;
}

}  // namespace sinew::locomotion
