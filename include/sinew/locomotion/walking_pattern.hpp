// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A biped's walking pattern: the gait schedule of a footstep plan, the swing trajectories and
// the ZMP / DCM reference (locomotion/dcm.hpp), sampled at any time without allocation.
//
// Schedule, from t = 0:
//   [0, hold)                         both feet, ZMP held at the start point p_start
//   [hold, t_0)                       both feet, ZMP moving to the first stance foot
//                                     (initial_transfer long; t_0 = hold + initial_transfer)
//   step k: [t_k, t_k + single)       single support on the stance foot, the other one swinging
//                                     to footstep k (t_k = t_0 + k (single + double))
//           [t_k + single, t_{k+1})   double support, the ZMP moving to the landed foot
//   after the last step               double support, the ZMP moving to the middle of the feet
//                                     over final_transfer, then held
// In single support the ZMP is at the stance sole's centre. The foot that lifts at t_k is
// unloading during the double support before it (`unloading`), the foot that lands at
// t_k + single is loading during the one after it: a whole-body controller ramps the contact
// forces over those phases (wbc::Controller::release_contact / activate_contact).
//
// Step adjustment: a footstep not yet landed can be moved (adjust_step), or moved with all the
// later ones (shift_steps), and a swinging step can land earlier or later (retime_step, which
// moves every later phase by the same time); its swing and the DCM reference after it are
// re-planned at once. A swing changed in flight continues from the reference it had at that
// instant (position, velocity and acceleration), by quintics to the new target: horizontally
// and in yaw straight to it, vertically through the apex at the middle of the (new) swing if
// that is still ahead, else straight down to the ground.
#include <vector>

#include "sinew/locomotion/dcm.hpp"
#include "sinew/locomotion/footsteps.hpp"
#include "sinew/locomotion/swing.hpp"

namespace sinew::locomotion {

struct WalkTiming {
  double single_support = 0.6;    ///< s
  double double_support = 0.1;    ///< s, between two steps
  double hold = 0.5;              ///< s at the start with the ZMP held
  double initial_transfer = 0.8;  ///< s, the ZMP moving to the first stance foot
  double final_transfer = 0.8;    ///< s, the ZMP moving back between the feet after the last step
  double period() const noexcept { return single_support + double_support; }
};

/// What the pattern asks for at one instant.
struct WalkSample {
  double t = 0;
  int step = 0;                 ///< the step swinging now, or the next one (steps() when all landed)
  bool contact[2] = {true, true};   ///< planned contact of the left and right sole
  bool unloading[2] = {false, false};  ///< the sole's load is moving to the other one
  bool loading[2] = {false, false};    ///< the sole landed and takes its load
  double phase_start = 0, phase_end = 0;  ///< of the current phase (s)
  bool swinging = false;
  Side swing_side = Side::Left;
  SE3 swing_pose;               ///< the swing sole's reference (while swinging)
  Vector6 swing_velocity = Vector6::Zero(), swing_acceleration = Vector6::Zero();
  SE3 foot[2];                  ///< planned placement of each sole (the swing one: its target)
  DcmPlanner::Sample ref;       ///< ZMP, DCM and DCM velocity references
};

class WalkingPattern {
 public:
  /// The feet start at `left`, `right` (sole placements, flat ground at their height); the ZMP
  /// at p_start (usually the CoM's ground projection). Checks the plan against `limits` and the
  /// timing (positive single support longer than 0.1 s, non-negative phases), throwing
  /// ArgumentError naming the parameter.
  WalkingPattern(const SE3& left, const SE3& right, const Vector2& p_start, std::vector<Footstep> steps,
                 const WalkTiming& timing, double omega, const SwingOptions& swing = {},
                 const FootstepLimits& limits = {});

  WalkSample sample(double t) const noexcept;
  /// Moves footstep k (not landed at time `now`: false otherwise, or if the new place leaves the
  /// limits) to `pose` and re-plans the swing and the DCM reference. No allocation.
  bool adjust_step(int k, const Vector3& pose, double now) noexcept;
  /// Moves footstep k (not landed at time `now`) and every later one by `shift` (x, y), keeping
  /// their offsets to one another: only step k's offset from its stance foot changes, and it must
  /// stay within the limits (false otherwise). Re-plans the swing and the DCM reference. No
  /// allocation.
  bool shift_steps(int k, const Vector2& shift, double now) noexcept;
  /// Step k, swinging at `now`, lands at `touch` instead (no earlier than `now` + 0.02 s and
  /// than its lift-off + 0.1 s); every later phase moves by the same time. False otherwise.
  bool retime_step(int k, double touch, double now) noexcept;
  const FootstepLimits& limits() const noexcept { return limits_; }
  /// End of the last transfer: the robot is then at rest on the final stance.
  double end_time() const noexcept;
  double lift_time(int k) const noexcept { return lift_[static_cast<std::size_t>(k)]; }
  double touch_time(int k) const noexcept { return touch_[static_cast<std::size_t>(k)]; }
  int steps() const noexcept { return static_cast<int>(steps_.size()); }
  const Footstep& step(int k) const noexcept { return steps_[static_cast<std::size_t>(k)]; }
  const WalkTiming& timing() const noexcept { return timing_; }
  const DcmPlanner& dcm() const noexcept { return dcm_; }
  /// Placement of the sole `side` once footsteps [0, k) have landed.
  SE3 foot_after(Side side, int k) const noexcept;
  double ground() const noexcept { return z_; }

 private:
  void replan() noexcept;
  // A swing changed in flight: the reference state it continues from.
  struct SwingStart {
    bool active = false;
    double t = 0;
    Vector3 p = Vector3::Zero(), v = Vector3::Zero(), a = Vector3::Zero();
    double yaw = 0, wyaw = 0, ayaw = 0;
  };
  void capture_swing(int k, double now) noexcept;  // before step k's target or timing changes
  void swing_reference(int k, double t, SE3& pose, Vector6& v, Vector6& a) const noexcept;
  std::vector<double> lift_, touch_;
  std::vector<SwingStart> swing_start_;
  SE3 start_[2];
  double z_ = 0;
  Vector2 p_start_;
  std::vector<Footstep> steps_;
  WalkTiming timing_;
  SwingOptions swing_;
  FootstepLimits limits_;
  double t0_ = 0;
  DcmPlanner dcm_;
};

}  // namespace sinew::locomotion
