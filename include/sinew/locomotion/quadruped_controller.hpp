// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A quadruped's locomotion controller, as run on MIT Cheetah 3 and the Unitree robots (Di Carlo et
// al., IROS 2018; Kim et al., arXiv:1909.06586 2019): from a velocity command and the state, the
// joint torques of every 1 kHz tick.
//
//   gait scheduler (locomotion/gait.hpp): which legs are in stance, now and over the horizon
//   footholds (locomotion/foothold.hpp): Raibert's heuristic with a capture-point term, for each
//     swinging leg, recomputed every tick from the measured velocity
//   convex MPC (locomotion/convex_mpc.hpp), every `mpc_every` ticks: the ground reaction forces
//     of the single rigid body over the horizon, from the CoM and base state to the reference
//     of the command (position and yaw integrated from it, roll and pitch 0, CoM height fixed)
//   whole-body control (wbc/controller.hpp), every tick: one weighted QP over the joint
//     accelerations and the contact forces of the stance feet (Point contacts, friction pyramid),
//     tracking the CoM and the base orientation with the accelerations the MPC's forces give the
//     rigid body as feed-forward, the swing feet's trajectories, and the MPC's forces
//     themselves (force tasks); the torques follow from the dynamics.
//
// Weights, as in legged_control's weighted WBC: swing feet 100, CoM and base 1, forces 0.01
// per N^2 (a 10 N deviation costs what 1 m/s^2 does), posture 1e-3: the MPC's forces are a
// reference the WBC may leave where the full-body dynamics, the torque limits or the contact
// set differ from the rigid body's.
//
// Contacts: a leg lifts off when its scheduled stance ends (never early), unless a leg scheduled
// in stance has not landed yet: then it waits, up to `max_lift_delay` of a swing. A swinging leg touches
// down when its foot's sensed normal force exceeds `touch_force` of the weight once past
// `early_contact` of its swing (an early contact: the stance starts there), or at the end of the
// swing when the force is there. A foot not in contact at the end of its swing keeps descending
// at `touch_velocity` (a late contact) until it is; the MPC counts only the feet in contact.
// The sensed forces are what a robot's foot sensors (or a contact estimator) give; the controller
// never sees the simulator.
//
// Setup allocates and throws ArgumentError naming the option; compute() does neither.
#include <array>
#include <memory>
#include <string>

#include "sinew/locomotion/convex_mpc.hpp"
#include "sinew/locomotion/foothold.hpp"
#include "sinew/locomotion/gait.hpp"
#include "sinew/model/data.hpp"
#include "sinew/wbc/controller.hpp"

namespace sinew::locomotion {

struct QuadrupedOptions {
  std::array<std::string, kLegs> feet;  ///< foot frames, FL FR RL RR (the centre of a spherical foot)
  double foot_radius = 0.02;             ///< m; the contact point is this far below the foot frame
  double dt = 1e-3;                      ///< control period (s)
  int mpc_every = 10;                    ///< ticks between MPC solves
  ConvexMpcOptions mpc;                  ///< horizon, its step, weights, force bounds
  double mu = 0.6;                       ///< friction of the WBC's pyramids and of the MPC
  double swing_height = 0.08;            ///< apex of a swing above the ground (m)
  double touch_velocity = 0.3;           ///< m/s downwards at the end of a swing (and while late)
  double touch_force = 0.05;             ///< fraction of the weight on a foot that counts as contact
  double early_contact = 0.5;            ///< fraction of a swing after which a contact ends it
  double touch_depth = 0.01;             ///< m below the ground a swing ends (it lands before its end)
  double max_lift_delay = 0.3;           ///< fraction of a swing a lift-off waits for a late leg
  /// Largest joint acceleration the WBC may ask for (rad/s^2): a swing leg needs hundreds
  double joint_acceleration_limit = 1000.0;
  double max_foothold_offset = -1.0;     ///< m from the hip; < 0: 0.6 of the leg's horizontal reach
  // whole-body control
  double com_kp = 50.0, com_kd = 15.0, com_weight = 1.0;
  double base_kp = 150.0, base_kd = 25.0, base_weight = 1.0;
  double swing_kp = 600.0, swing_kd = 50.0, swing_weight = 100.0;
  double force_weight = 0.01;
  double posture_kp = 20.0, posture_kd = 5.0, posture_weight = 1e-3;
  bool use_mpc = true;                   ///< false: the WBC shares the load itself (no force reference)
  /// false: no WBC, each leg controlled alone as on MIT Cheetah 3 (Di Carlo 2018, Sec. IV):
  /// a stance leg applies the MPC's force, tau = -J^T f; a swing leg follows its trajectory with
  /// tau = J^T (Kp (p_ref - p) + Kd (v_ref - v)), Kp = leg_kp m, Kd = leg_kd m (m the robot's
  /// mass). The same law is the fallback of a tick whose WBC QP fails.
  bool use_wbc = true;
  double leg_kp = 20.0, leg_kd = 0.6;    ///< per kg of the robot (N/m/kg, N s/m/kg)
};

/// What one leg is doing.
enum class LegState : std::uint8_t { Stance, Swing, Late };
const char* to_string(LegState s) noexcept;

struct QuadrupedDiagnostics {
  wbc::Status wbc_status = wbc::Status::Stopped;
  MpcStatus mpc_status = MpcStatus::Optimal;
  bool mpc_solved = false;                 ///< an MPC solve ran this tick
  double mpc_us = 0.0, wbc_us = 0.0;       ///< this tick's (mpc_us 0 when none ran)
  long mpc_solves = 0, mpc_fallbacks = 0, horizon_shortened = 0, wbc_fallbacks = 0;
  long early_contacts = 0, late_contacts = 0, touchdowns = 0;
};

class QuadrupedController {
 public:
  /// `model` has a free-flyer root and outlives the controller; `q_stance` is the standing
  /// configuration the posture task holds (its base at the standing height, feet on the ground
  /// at `ground_z`); `gait` the starting gait.
  QuadrupedController(const Model& model, const VectorX& q_stance, double ground_z, const Gait& gait,
                      const QuadrupedOptions& options = {});
  ~QuadrupedController();
  QuadrupedController(const QuadrupedController&) = delete;
  QuadrupedController& operator=(const QuadrupedController&) = delete;

  /// (v_x, v_y) in m/s in the base's yaw frame, omega_z in rad/s; takes effect at the next tick.
  void set_command(const Vector3& command) noexcept { command_ = command; }
  const Vector3& command() const noexcept { return command_; }
  /// Switch gait at the next wrap of the gait phase (GaitScheduler::request; allocates).
  void request_gait(const Gait& gait) { gait_.request(gait); }

  /// One tick: the state and each foot's sensed normal force (N). Returns the WBC's status; the
  /// torques are tau() (nv - 6, the joints in v order).
  wbc::Status compute(ConstVectorRef q, ConstVectorRef v, const std::array<double, kLegs>& foot_force) noexcept;

  /// The joint torques of this tick: the WBC's, or the legs' own control's (use_wbc false, or
  /// the WBC's QP failed this tick: leg_control()).
  const VectorX& tau() const noexcept { return leg_control_ ? tau_direct_ : wbc_.tau(); }
  /// Whether this tick's torques are the legs' own control's.
  bool leg_control_active() const noexcept { return leg_control_; }
  LegState leg_state(int leg) const noexcept { return legs_[static_cast<std::size_t>(leg)].state; }
  /// The foothold a swinging leg is heading for (world x, y; z the ground); a stance leg's
  /// contact point.
  const Vector3& foothold(int leg) const noexcept { return legs_[static_cast<std::size_t>(leg)].target; }
  /// The MPC's force on leg i (world, the ground on the robot) of the last solve (0 for feet in the air).
  const Vector3& mpc_force(int leg) const noexcept { return legs_[static_cast<std::size_t>(leg)].f_mpc; }
  /// The WBC's contact force on leg i (world) this tick.
  Vector3 wbc_force(int leg) const noexcept;
  /// The reference the MPC tracks now: CoM position, yaw.
  const Vector3& com_reference() const noexcept { return com_des_; }
  double yaw_reference() const noexcept { return yaw_des_; }
  const GaitScheduler& gait() const noexcept { return gait_; }
  const QuadrupedDiagnostics& diagnostics() const noexcept { return diag_; }
  const wbc::Controller& wbc() const noexcept { return wbc_; }
  const ConvexMpc& mpc() const noexcept { return *mpc_; }
  double mass() const noexcept { return mass_; }
  /// Composite inertia about the CoM at the stance, base axes (the MPC's body inertia).
  const Matrix3& body_inertia() const noexcept { return inertia_; }
  /// The leg's horizontal reach at the standing height (m): the largest distance from the hip's
  /// projection a foot can be put at.
  double reach() const noexcept { return reach_; }
  /// The largest forward speed the gait's stance allows: the foot's travel over a stance,
  /// v T_st, must stay within 2 x 0.6 x reach().
  double max_speed(const Gait& g) const noexcept;

 private:
  struct Leg {
    int frame = -1, contact = -1, swing_task = -1, force_task = -1;
    LegState state = LegState::Stance;
    bool scheduled_stance = true;  // the scheduler's state last tick
    bool lift_due = false;         // its stance ended; waiting for a late leg to land
    double t0 = 0.0, duration = 0.1;
    Vector3 lift = Vector3::Zero(), target = Vector3::Zero(), foot = Vector3::Zero(), vfoot = Vector3::Zero();
    Vector3 hip_offset = Vector3::Zero();  // the stance foot's x, y relative to the CoM, base axes
    Vector3 f_mpc = Vector3::Zero();
  };
  void update_legs(const std::array<double, kLegs>& foot_force) noexcept;
  void swing_reference(Leg& leg, double t) noexcept;
  void run_mpc(const Vector3& rpy, const Vector3& omega) noexcept;
  void leg_control() noexcept;  // tau_direct_

  const Model& model_;
  QuadrupedOptions o_;
  Data data_;
  wbc::Controller wbc_;
  std::unique_ptr<ConvexMpc> mpc_;
  GaitScheduler gait_;
  std::array<Leg, kLegs> legs_;
  int base_frame_ = -1, com_task_ = -1, base_task_ = -1, posture_task_ = -1;
  double ground_z_ = 0.0, mass_ = 0.0, weight_ = 0.0, com_height_ = 0.0, reach_ = 0.0, t_ = 0.0;
  long tick_ = 0;
  Matrix3 inertia_ = Matrix3::Identity();
  Vector3 command_ = Vector3::Zero(), com_ = Vector3::Zero(), vcom_ = Vector3::Zero(), com_des_ = Vector3::Zero();
  Matrix3 base_rot_ = Matrix3::Identity();
  double yaw_des_ = 0.0;
  Vector3 acc_lin_ = Vector3::Zero(), acc_ang_ = Vector3::Zero();  // the MPC forces' rigid-body accelerations
  QuadrupedDiagnostics diag_;
  MatrixX Jtmp_;
  VectorX direct_, tau_direct_;
  bool leg_control_ = false;
};

/// The standing configuration of a quadruped from its URDF model alone: the base level at
/// `height` above the ground at x = y = 0, each foot frame `foot_radius` above the ground, the
/// feet spaced as they are at the neutral configuration (under the hips) and shifted together
/// until the CoM is over their centre (a CoM off the middle of the legs would tip the robot about
/// a trot's support diagonal), the legs solved by damped least squares with the knee bent
/// backwards (the knee behind the hip-foot line), within the position limits. Throws
/// ArgumentError naming the foot when it cannot be reached to 1 mm (the height is out of reach).
VectorX quadruped_stance(const Model& model, const std::array<std::string, kLegs>& feet, double height, double foot_radius);

/// Refuses a model whose joints cannot hold its weight: the static torques of the stance with
/// the weight shared equally by the four feet, against Model::effort_limit. Throws ArgumentError
/// naming the joint, its torque and its limit.
void check_quadruped_torques(const Model& model, const VectorX& q_stance, const std::array<std::string, kLegs>& feet);

}  // namespace sinew::locomotion
