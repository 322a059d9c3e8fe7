// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Periodic gaits of a legged robot and their scheduler.
//
// A gait is a period T and, per leg i, a phase offset o_i and a duty factor d_i (both fractions of
// T). With the gait phase phi in [0, 1), leg i's own phase is  s_i = (phi - o_i) mod 1;  it is in
// stance while s_i < d_i (stance progress s_i / d_i) and in swing otherwise (swing progress
// (s_i - d_i) / (1 - d_i)). Leg order: front left, front right, rear left, rear right.
//
//   gait    offsets (FL FR RL RR)     duty    period
//   stand   0    0    0    0          1       -
//   trot    0    0.5  0.5  0          0.5     0.30 s    diagonal pairs
//   pace    0    0.5  0    0.5        0.5     0.30 s    lateral pairs
//   bound   0    0    0.5  0.5        0.5     0.30 s    front pair, then rear pair
//   pronk   0    0    0    0          0.5     0.30 s    all four together
//   walk    0    0.5  0.75 0.25       0.75    0.60 s    one leg at a time (FL RR FR RL)
//
// These are the gaits of the MIT Cheetah controllers (Di Carlo et al., IROS 2018, Table I), with
// the lateral-sequence walk of Hildebrand (1965) for the four-beat gait.
//
// Switching (GaitScheduler::request): the new gait starts at the next wrap of the gait phase to
// 0, so every pattern starts from its own beginning; a leg whose swing ends at the wrap and whose
// new phase is again a swing keeps swinging (its next touch-down is the new gait's). A switch to
// `stand` puts every leg in stance at its next touch-down (legs in stance stay there).
//
// No allocation after construction.
#include <array>
#include <cstdint>
#include <string>

namespace sinew::locomotion {

inline constexpr int kLegs = 4;

struct Gait {
  std::string name;
  double period = 0.3;                      ///< s
  std::array<double, kLegs> offset{};       ///< fraction of the period at which each leg's stance begins
  std::array<double, kLegs> duty{};         ///< fraction of the period each leg is in stance (1: always)
  bool standing() const noexcept;           ///< every duty factor is 1
};

/// The gaits of the table above: stand, trot, pace, bound, pronk, walk. Throws ArgumentError
/// naming the unknown gait and the known ones.
Gait gait_by_name(const std::string& name);
/// "stand, trot, pace, bound, pronk, walk".
const char* gait_names() noexcept;
/// Throws ArgumentError naming the field when the period is not in (0, 10] s, an offset is not in
/// [0, 1) or a duty factor not in (0, 1].
void check(const Gait& g);

class GaitScheduler {
 public:
  explicit GaitScheduler(const Gait& gait);
  /// Advances the gait phase by dt seconds (dt >= 0); a requested gait starts at the next wrap.
  void advance(double dt) noexcept;
  /// Switch to `gait` at the next wrap of the phase (at once when the current gait is stand).
  /// Checked (throws ArgumentError); allocates the name: call it between ticks, not in one.
  void request(const Gait& gait);
  bool switch_pending() const noexcept { return pending_; }

  const Gait& gait() const noexcept { return gait_; }
  double phase() const noexcept { return phase_; }
  /// Leg i in stance now.
  bool stance(int leg) const noexcept;
  /// Stance (or swing) progress of leg i in [0, 1).
  double progress(int leg) const noexcept;
  /// Whether leg i is scheduled in stance at `t` seconds from now, following the current gait
  /// and, after the next wrap, the requested one.
  bool stance_at(int leg, double t) const noexcept;
  /// Durations of a stance and of a swing of leg i in the current gait (s).
  double stance_time(int leg) const noexcept;
  double swing_time(int leg) const noexcept;
  /// Time until leg i's current phase (stance or swing) ends (s); infinite while standing.
  double time_left(int leg) const noexcept;

 private:
  static bool stance_in(const Gait& g, int leg, double phi) noexcept;
  Gait gait_, next_;
  bool pending_ = false;
  double phase_ = 0.0;
};

}  // namespace sinew::locomotion
