// SPDX-License-Identifier: BSD-3-Clause
// A quadruped's gait, footholds, convex MPC and whole-body control at 1 kHz
// (locomotion/quadruped_controller.hpp).
#include "sinew/locomotion/quadruped_controller.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "sinew/dynamics/centroidal.hpp"
#include "sinew/dynamics/rnea.hpp"
#include "sinew/error.hpp"
#include "sinew/kinematics/center_of_mass.hpp"
#include "sinew/kinematics/forward.hpp"
#include "sinew/kinematics/jacobian.hpp"
#include "sinew/locomotion/swing.hpp"
#include "sinew/model/configuration.hpp"

namespace sinew::locomotion {
namespace {

using Clock = std::chrono::steady_clock;
double us_since(Clock::time_point t0) { return std::chrono::duration<double, std::micro>(Clock::now() - t0).count(); }

Matrix3 rot_z(double yaw) { return Eigen::AngleAxisd(yaw, Vector3::UnitZ()).toRotationMatrix(); }

// Z-Y-X Euler angles (roll, pitch, yaw) of R = Rz(yaw) Ry(pitch) Rx(roll).
Vector3 rpy_of(const Matrix3& R) {
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  return Vector3(std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0)));
}

double wrap_pi(double a) { return std::remainder(a, 2.0 * 3.14159265358979323846); }

// The joints of a leg: those supporting the foot's joint, after the free flyer (root first).
std::vector<int> leg_joints(const Model& m, int foot_frame) {
  const int j = m.frames[static_cast<std::size_t>(foot_frame)].parent_joint;
  std::vector<int> out;
  for (int k : m.supports[static_cast<std::size_t>(j)])
    if (k > 1) out.push_back(k);
  return out;
}

std::vector<int> foot_frames(const Model& m, const std::array<std::string, kLegs>& feet) {
  if (m.njoints() < 2 || m.joints[1].type != JointType::FreeFlyer)
    throw ArgumentError("the quadruped's model needs a free-flyer root joint");
  std::vector<int> frames;
  for (int i = 0; i < kLegs; ++i) {
    const std::string& name = feet[static_cast<std::size_t>(i)];
    if (name.empty()) throw ArgumentError("--feet: foot " + std::to_string(i) + " (FL FR RL RR order) has no frame name");
    frames.push_back(m.frame_id(name));  // throws naming the closest frames
    for (int k = 0; k < i; ++k)
      if (frames[static_cast<std::size_t>(k)] == frames.back()) throw ArgumentError("--feet: '" + name + "' is named twice");
    if (leg_joints(m, frames.back()).size() < 3)
      throw ArgumentError("--feet: '" + name + "' is carried by fewer than 3 joints below the base (a leg needs hip, thigh, knee)");
  }
  return frames;
}

}  // namespace

const char* to_string(LegState s) noexcept {
  switch (s) {
    case LegState::Stance: return "stance";
    case LegState::Swing: return "swing";
    case LegState::Late: return "late";
  }
  return "?";
}

VectorX quadruped_stance(const Model& m, const std::array<std::string, kLegs>& feet, double height, double foot_radius) {
  if (!(height > 0.0) || !std::isfinite(height)) throw ArgumentError("--height must be a positive number of metres, not " + std::to_string(height));
  if (!(foot_radius >= 0.0 && foot_radius < height)) throw ArgumentError("foot radius must be in [0, height), not " + std::to_string(foot_radius));
  const std::vector<int> frames = foot_frames(m, feet);
  VectorX q = neutral(m);
  q.head<3>() = Vector3(0, 0, height);
  q.segment<4>(3) << 0, 0, 0, 1;  // identity quaternion (x, y, z, w)
  Data d(m);
  forward_kinematics(m, d, q);
  MatrixX J(6, m.nv);
  std::array<Vector3, kLegs> under{};  // each foot's x, y at the neutral configuration
  for (int i = 0; i < kLegs; ++i) under[static_cast<std::size_t>(i)] = update_frame_placement(m, d, frames[static_cast<std::size_t>(i)]).translation;
  const VectorX q_neutral = q;
  auto solve_legs = [&]() {
  q = q_neutral;
  for (int i = 0; i < kLegs; ++i) {
    const int f = frames[static_cast<std::size_t>(i)];
    const std::vector<int> joints = leg_joints(m, f);
    const Vector3 p0 = under[static_cast<std::size_t>(i)];
    const Vector3 target(p0.x(), p0.y(), foot_radius);
    const int knee = joints.back(), thigh = joints[joints.size() - 2];
    const JointModel& jk = m.joints[static_cast<std::size_t>(knee)];
    const JointModel& jt = m.joints[static_cast<std::size_t>(thigh)];
    double best_err = std::numeric_limits<double>::infinity();
    VectorX best = q;
    bool best_back = false;
    for (int seed = 0; seed < 2; ++seed) {
      VectorX qs = q;
      const double s = seed == 0 ? 1.0 : -1.0;
      auto clamp = [&](VectorX& x) { x = x.cwiseMax(m.lower_position_limit).cwiseMin(m.upper_position_limit); };
      qs[jt.idx_q] += -0.6 * s, qs[jk.idx_q] += 1.2 * s;
      clamp(qs);
      Vector3 e = Vector3::Zero();
      for (int it = 0; it < 200; ++it) {
        forward_kinematics(m, d, qs);
        e = target - update_frame_placement(m, d, f).translation;
        if (e.norm() < 1e-9) break;
        compute_joint_jacobians(m, d);
        J.setZero();
        frame_jacobian(m, d, f, ReferenceFrame::LocalWorldAligned, J);
        Eigen::Matrix<double, 3, Eigen::Dynamic> Jl(3, static_cast<Eigen::Index>(joints.size()));
        for (std::size_t k = 0; k < joints.size(); ++k)
          Jl.col(static_cast<Eigen::Index>(k)) = J.block<3, 1>(0, m.joints[static_cast<std::size_t>(joints[k])].idx_v);
        const Matrix3 A = Jl * Jl.transpose() + 1e-6 * Matrix3::Identity();
        const VectorX dq = Jl.transpose() * A.ldlt().solve(e);
        const double scale = std::min(1.0, 0.3 / std::max(dq.cwiseAbs().maxCoeff(), 1e-12));
        for (std::size_t k = 0; k < joints.size(); ++k) qs[m.joints[static_cast<std::size_t>(joints[k])].idx_q] += scale * dq[static_cast<Eigen::Index>(k)];
        clamp(qs);
      }
      // knee behind the line from the thigh joint to the foot (in x)
      forward_kinematics(m, d, qs);
      const double xk = d.oMi[static_cast<std::size_t>(knee)].translation.x();
      const double xt = d.oMi[static_cast<std::size_t>(thigh)].translation.x();
      const double xf = update_frame_placement(m, d, f).translation.x();
      const bool back = xk < 0.5 * (xt + xf);
      const double err = e.norm();
      const bool ok = err < 1e-3, best_ok = best_err < 1e-3;
      if ((ok && !best_ok) || (ok == best_ok && ((back && !best_back) || (back == best_back && err < best_err))))
        best = qs, best_err = err, best_back = back;
    }
    if (!(best_err < 1e-3))
      throw ArgumentError("--height: foot '" + feet[static_cast<std::size_t>(i)] + "' cannot reach the ground under its hip with the base at " +
                          std::to_string(height) + " m (residual " + std::to_string(best_err) + " m)");
    for (int j : joints) {
      const JointModel& jm = m.joints[static_cast<std::size_t>(j)];
      q.segment(jm.idx_q, jm.nq) = best.segment(jm.idx_q, jm.nq);
    }
  }
  };
  // the feet keep their neutral spacing; the stance moves under the base until the CoM is over
  // their centre (a robot whose CoM is off the middle of its legs would tip about the diagonal
  // of a trot's support)
  for (int pass = 0; pass < 6; ++pass) {
    solve_legs();
    const Vector3 c = center_of_mass(m, d, q);
    Eigen::Vector2d mid = Eigen::Vector2d::Zero();
    for (const Vector3& u : under) mid += 0.25 * u.head<2>();
    const Eigen::Vector2d off = c.head<2>() - mid;
    if (off.norm() < 1e-7) break;
    for (Vector3& u : under) u.head<2>() += off;
  }
  return q;
}

void check_quadruped_torques(const Model& m, const VectorX& q, const std::array<std::string, kLegs>& feet) {
  const std::vector<int> frames = foot_frames(m, feet);
  Data d(m);
  const double weight = m.total_mass() * -m.gravity.linear.z();
  VectorX tau = rnea(m, d, q, VectorX::Zero(m.nv), VectorX::Zero(m.nv));
  compute_joint_jacobians(m, d, q);
  MatrixX J(6, m.nv);
  for (int f : frames) {
    J.setZero();
    frame_jacobian(m, d, f, ReferenceFrame::LocalWorldAligned, J);
    tau -= J.topRows<3>().transpose() * Vector3(0, 0, weight / kLegs);
  }
  for (int j = 2; j < m.njoints(); ++j) {
    const JointModel& jm = m.joints[static_cast<std::size_t>(j)];
    for (int k = 0; k < jm.nv; ++k) {
      const int dof = jm.idx_v + k;
      const double lim = m.effort_limit[dof];
      if (std::abs(tau[dof]) > lim)
        throw ArgumentError("joint '" + jm.name + "' needs " + std::to_string(std::abs(tau[dof])) +
                            " N m to hold the robot's weight standing, above its effort limit " + std::to_string(lim) + " N m");
    }
  }
}

QuadrupedController::QuadrupedController(const Model& model, const VectorX& q_stance, double ground_z, const Gait& gait,
                                         const QuadrupedOptions& options)
    : model_(model), o_(options), data_(model), wbc_(model, [&] {
        wbc::Options wo;
        wo.dt = options.dt;
        wo.acceleration_limit = VectorX::Constant(1, options.joint_acceleration_limit);
        // the joints' position and velocity viability bounds are hard rows of the QP: on a
        // stance leg they bound the base's motion through the contact, and at speed they make it
        // infeasible (a knee near its limit at the end of a stance); the plan keeps the legs in
        // range and the simulator (or the robot) enforces the limits
        wo.joint_limits = false;
        return wo;
      }()),
      gait_(gait) {
  const QuadrupedOptions& o = o_;
  if (!(o.dt > 0.0 && o.dt <= 0.01)) throw ArgumentError("dt must be in (0, 0.01] s, not " + std::to_string(o.dt));
  if (o.mpc_every < 1 || o.mpc_every > 100) throw ArgumentError("mpc_every must be in [1, 100] ticks, not " + std::to_string(o.mpc_every));
  if (!(o.mu > 0.0 && o.mu <= 2.0)) throw ArgumentError("mu must be in (0, 2], not " + std::to_string(o.mu));
  if (!(o.swing_height > 0.0 && o.swing_height < 1.0)) throw ArgumentError("swing height must be in (0, 1) m, not " + std::to_string(o.swing_height));
  if (!(o.touch_force > 0.0 && o.touch_force < 1.0)) throw ArgumentError("touch force must be in (0, 1) of the weight, not " + std::to_string(o.touch_force));
  if (!(o.early_contact >= 0.0 && o.early_contact <= 1.0)) throw ArgumentError("early contact must be in [0, 1], not " + std::to_string(o.early_contact));
  if (q_stance.size() != model.nq || !q_stance.allFinite()) throw ArgumentError("the stance configuration must have nq finite entries");
  const std::vector<int> frames = foot_frames(model, o.feet);
  ground_z_ = ground_z;
  mass_ = model.total_mass();
  weight_ = mass_ * -model.gravity.linear.z();
  // the base frame: the first body frame on the free flyer
  for (int f = 0; f < model.nframes() && base_frame_ < 0; ++f)
    if (model.frames[static_cast<std::size_t>(f)].parent_joint == 1 && model.frames[static_cast<std::size_t>(f)].type == FrameType::Body)
      base_frame_ = f;
  if (base_frame_ < 0) throw ArgumentError("no body frame on the free-flyer joint (the base)");
  // the rigid body of the MPC: mass, composite inertia about the CoM in the base's axes
  const VectorX v0 = VectorX::Zero(model.nv);
  const Matrix6X& AG = centroidal_momentum_matrix(model, data_, q_stance, v0);
  forward_kinematics(model, data_, q_stance);
  const Matrix3 Rb = update_frame_placement(model, data_, base_frame_).rotation;
  // the base's angular velocity columns are in the free flyer's local axes: I_world = AG_ang,ang R^T
  const Matrix3 Iw = AG.block<3, 3>(3, 3) * data_.oMi[1].rotation.transpose();
  inertia_ = Rb.transpose() * (0.5 * (Iw + Iw.transpose())) * Rb;
  const Vector3 com0 = center_of_mass(model, data_, q_stance);
  com_height_ = com0.z() - ground_z;
  ConvexMpcOptions mo = o.mpc;
  mo.mu = o.mu;
  mpc_ = std::make_unique<ConvexMpc>(mass_, inertia_, kLegs, mo);
  // legs
  double reach = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kLegs; ++i) {
    Leg& L = legs_[static_cast<std::size_t>(i)];
    L.frame = frames[static_cast<std::size_t>(i)];
    const std::vector<int> joints = leg_joints(model, L.frame);
    const Vector3 pf = update_frame_placement(model, data_, L.frame).translation;
    L.foot = L.target = L.lift = Vector3(pf.x(), pf.y(), ground_z);
    // the foot's place relative to the CoM (the footholds are laid out around it), base axes
    L.hip_offset = data_.oMi[1].rotation.transpose() * Vector3(pf.x() - com0.x(), pf.y() - com0.y(), 0.0);
    L.hip_offset.z() = 0.0;
    // horizontal reach: the thigh-to-foot length with the knee straight, at the thigh's height
    const int thigh = joints[joints.size() - 2], knee = joints.back();
    const double l1 = (data_.oMi[static_cast<std::size_t>(knee)].translation - data_.oMi[static_cast<std::size_t>(thigh)].translation).norm();
    const double l2 = (pf - data_.oMi[static_cast<std::size_t>(knee)].translation).norm();
    const double dz = data_.oMi[static_cast<std::size_t>(thigh)].translation.z() - pf.z();
    const double L2 = (l1 + l2) * (l1 + l2) - dz * dz;
    reach = std::min(reach, L2 > 0 ? std::sqrt(L2) : 0.0);
    wbc::Contact c = wbc::point_contact(model, model.frames[static_cast<std::size_t>(L.frame)].name, o.mu, 4, 0.0, o.mpc.f_max);
    c.share_weight = !o.use_mpc;
    L.contact = wbc_.add_contact(c);
    wbc::Task sw = wbc::frame_task(model, model.frames[static_cast<std::size_t>(L.frame)].name, o.swing_kp, o.swing_kd, o.swing_weight);
    sw.kp << o.swing_kp, o.swing_kp, o.swing_kp, 0, 0, 0;
    sw.kd << o.swing_kd, o.swing_kd, o.swing_kd, 0, 0, 0;
    sw.mask << 0, 0, 0, 0, 0, 0;
    sw.name = "swing_" + model.frames[static_cast<std::size_t>(L.frame)].name;
    L.swing_task = wbc_.add_task(sw);
    if (o.use_mpc) {
      wbc::Task ft = wbc::force_task(L.contact, o.force_weight);
      ft.name = "force_" + model.frames[static_cast<std::size_t>(L.frame)].name;
      L.force_task = wbc_.add_task(ft);
    }
  }
  reach_ = reach;
  wbc::Task com = wbc::com_task(o.com_kp, o.com_kd, o.com_weight);
  com.com_ref = com0;
  com_task_ = wbc_.add_task(com);
  wbc::Task base = wbc::frame_task(model, model.frames[static_cast<std::size_t>(base_frame_)].name, o.base_kp, o.base_kd, o.base_weight);
  base.mask << 0, 0, 0, 1, 1, 1;
  base.pose_ref = SE3(Rb, Vector3::Zero());
  base_task_ = wbc_.add_task(base);
  wbc::Task posture = wbc::posture_task(model, o.posture_kp, o.posture_kd, o.posture_weight);
  posture.q_ref = q_stance;
  posture_task_ = wbc_.add_task(posture);
  Jtmp_ = MatrixX::Zero(6, model.nv);
  direct_ = VectorX::Zero(model.nv);
  tau_direct_ = VectorX::Zero(model.nv - 6);
  for (Leg& L : legs_) wbc_.activate_contact(L.contact, q_stance);
  com_des_ = com0;
  yaw_des_ = rpy_of(Rb).z();
  acc_lin_.setZero(), acc_ang_.setZero();
  for (int i = 0; i < kLegs; ++i) legs_[static_cast<std::size_t>(i)].scheduled_stance = gait_.stance(i);
}

QuadrupedController::~QuadrupedController() = default;

double QuadrupedController::max_speed(const Gait& g) const noexcept {
  double t_st = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kLegs; ++i) t_st = std::min(t_st, g.duty[static_cast<std::size_t>(i)] * g.period);
  if (g.standing()) return 0.0;
  return 2.0 * 0.6 * reach_ / t_st;
}

Vector3 QuadrupedController::wbc_force(int leg) const noexcept {
  const Leg& L = legs_[static_cast<std::size_t>(leg)];
  if (!wbc_.contact_active(L.contact)) return Vector3::Zero();
  return wbc_.force(L.contact).head<3>();
}

void QuadrupedController::swing_reference(Leg& L, double t) noexcept {
  const double T = std::max(L.duration, 1e-3);
  const double s = std::clamp((t - L.t0) / T, 0.0, 1.0);
  // horizontal: rest-to-rest quintic towards the (moving) foothold
  const double sp = s * s * s * (10 - 15 * s + 6 * s * s), dsp = 30 * s * s * (1 - s) * (1 - s) / T,
               ddsp = 60 * s * (1 - 3 * s + 2 * s * s) / (T * T);
  const Vector3 d = L.target - L.lift;
  Vector3 p = L.lift + sp * d, v = dsp * d, a = ddsp * d;
  // vertical: up to the apex at mid-swing, down to the ground at touch_velocity
  const double z0 = L.lift.z() + o_.foot_radius, zg = ground_z_ + o_.foot_radius - o_.touch_depth, apex = zg + o_.swing_height;
  double z, vz, az;
  if (s < 0.5) quintic(z0, 0.0, 0.0, apex, 0.0, 0.0, 0.5 * T, t - L.t0, z, vz, az);
  else if (t - L.t0 <= T) quintic(apex, 0.0, 0.0, zg, -o_.touch_velocity, 0.0, 0.5 * T, t - L.t0 - 0.5 * T, z, vz, az);
  else z = zg - o_.touch_velocity * (t - L.t0 - T), vz = -o_.touch_velocity, az = 0.0;  // late: keep descending
  z = std::max(z, zg - 0.1);
  p.z() = z, v.z() = vz, a.z() = az;
  wbc::Task& task = wbc_.task(L.swing_task);
  task.pose_ref = SE3(Matrix3::Identity(), p);
  task.velocity_ref << v, Vector3::Zero();
  task.acceleration_ref << a, Vector3::Zero();
}

void QuadrupedController::update_legs(const std::array<double, kLegs>& force) noexcept {
  const double touch = o_.touch_force * weight_;
  const Matrix3 Ryaw = rot_z(yaw_des_);
  const Vector3 v_cmd = Ryaw * Vector3(command_.x(), command_.y(), 0.0);
  const Vector3 vh(vcom_.x(), vcom_.y(), 0.0);
  const double base_yaw = rpy_of(base_rot_).z();
  FootholdOptions fo;
  fo.height = com_height_;
  fo.gravity = -model_.gravity.linear.z();
  fo.max_offset = o_.max_foothold_offset > 0 ? o_.max_foothold_offset : 0.6 * reach_;
  // a leg scheduled in stance that has not landed yet: the legs due to lift wait for it
  bool late = false;
  for (int j = 0; j < kLegs; ++j) late = late || (gait_.stance(j) && legs_[static_cast<std::size_t>(j)].state != LegState::Stance);
  for (int i = 0; i < kLegs; ++i) {
    Leg& L = legs_[static_cast<std::size_t>(i)];
    const bool sched = gait_.stance(i);
    if (L.scheduled_stance && !sched) L.lift_due = true;  // the scheduled stance ended
    if (sched) L.lift_due = false;
    const bool lift = L.lift_due && (!late || gait_.swing_time(i) - gait_.time_left(i) >= o_.max_lift_delay * gait_.swing_time(i));
    L.scheduled_stance = sched;
    const bool sensed = force[static_cast<std::size_t>(i)] > touch;
    if (L.state == LegState::Stance && lift) {
      L.lift_due = false;
      wbc_.release_contact(L.contact, 0.0);
      L.state = LegState::Swing;
      L.t0 = t_;
      // the touch-down stays where the schedule has it, but a swing is never shorter than half
      L.duration = std::max(gait_.time_left(i), 0.5 * gait_.swing_time(i));
      L.lift = Vector3(L.foot.x(), L.foot.y(), L.foot.z() - o_.foot_radius);
      L.f_mpc.setZero();
    } else if (L.state != LegState::Stance) {
      const double s = (t_ - L.t0) / std::max(L.duration, 1e-3);
      if (lift && L.state == LegState::Late) {  // never landed: a new swing from where it is
        L.lift_due = false;
        L.state = LegState::Swing, L.t0 = t_, L.duration = gait_.time_left(i);
        L.lift = Vector3(L.foot.x(), L.foot.y(), std::max(L.foot.z() - o_.foot_radius, ground_z_));
      } else if (sensed && (s >= o_.early_contact)) {
        // early: before the swing's own landing, touch_depth above its end at touch_velocity
        const double planned = L.duration - o_.touch_depth / std::max(o_.touch_velocity, 1e-3) - 0.01;
        if (t_ - L.t0 < planned && L.state == LegState::Swing) ++diag_.early_contacts;
        if (L.state == LegState::Late) ++diag_.late_contacts;
        ++diag_.touchdowns;
        L.state = LegState::Stance;
        wbc_.task(L.swing_task).mask.setZero();
        wbc_.activate_contact(L.contact);
        L.target = Vector3(L.foot.x(), L.foot.y(), ground_z_);
        continue;
      } else if (s >= 1.0) {
        L.state = LegState::Late;
      }
    }
    if (L.state == LegState::Stance) {
      L.target = Vector3(L.foot.x(), L.foot.y(), ground_z_);
      continue;
    }
    // the foothold: the hip at the predicted touch-down, then Raibert + capture point
    const double t_left = std::max(L.duration - (t_ - L.t0), 0.0);
    const double yaw_td = base_yaw + command_.z() * t_left;
    const Vector3 hip = Vector3(com_.x(), com_.y(), 0.0) + v_cmd * t_left + rot_z(yaw_td) * L.hip_offset;
    const Eigen::Vector2d xy = raibert_foothold(hip, vh, v_cmd, command_.z(), gait_.stance_time(i), fo);
    if (L.state == LegState::Swing) L.target = Vector3(xy.x(), xy.y(), ground_z_);
    wbc::Task& task = wbc_.task(L.swing_task);
    task.mask << 1, 1, 1, 0, 0, 0;
    swing_reference(L, t_);
  }
}

void QuadrupedController::run_mpc(const Vector3& rpy, const Vector3& omega) noexcept {
  const int N = mpc_->horizon();
  const double h = o_.mpc.dt;
  SrbState x0;
  x0.rpy = rpy;
  x0.rpy.z() = yaw_des_ + wrap_pi(rpy.z() - yaw_des_);  // continuous with the reference's yaw
  x0.position = com_, x0.angular_velocity = omega, x0.linear_velocity = vcom_;
  const Vector3 v_body(command_.x(), command_.y(), 0.0);
  Vector3 p = com_des_;  // the position reference integrates the command along the turning yaw
  for (int k = 0; k < N; ++k) {
    const double tk = (k + 1) * h;
    const double yaw = yaw_des_ + command_.z() * tk;
    const int sub = 4;
    for (int s = 0; s < sub; ++s) p += rot_z(yaw_des_ + command_.z() * (k * h + (s + 0.5) * h / sub)) * v_body * (h / sub);
    Vector12 xr;
    xr << 0.0, 0.0, yaw, p.x(), p.y(), ground_z_ + com_height_, 0.0, 0.0, command_.z(), rot_z(yaw) * v_body;
    mpc_->set_reference(k, xr);
    for (int i = 0; i < kLegs; ++i) {
      const Leg& L = legs_[static_cast<std::size_t>(i)];
      const double tm = k * h + 0.5 * h;
      bool c = k == 0 ? L.state == LegState::Stance : gait_.stance_at(i, tm);
      if (L.state == LegState::Late && k <= 1) c = false;  // it lands when it lands
      mpc_->set_contact(k, i, c);
      // the foot: where it stands, the foothold it is heading for, or, for a stance after the
      // next swing, where the command will have carried it; relative to the CoM reference
      Vector3 at = L.state == LegState::Stance ? Vector3(L.foot.x(), L.foot.y(), ground_z_) : L.target;
      if (L.state == LegState::Stance && gait_.time_left(i) < tm) at += rot_z(yaw_des_) * v_body * (gait_.time_left(i) + gait_.swing_time(i));
      const Vector3 com_k = k == 0 ? com_ : Vector3(xr[3], xr[4], xr[5]);
      mpc_->set_foot(k, i, at - com_k);
    }
  }
  const auto t0 = Clock::now();
  diag_.mpc_status = mpc_->solve(x0);
  diag_.mpc_us = us_since(t0);
  diag_.mpc_solved = true;
  ++diag_.mpc_solves;
  if (diag_.mpc_status != MpcStatus::Optimal) ++diag_.mpc_fallbacks;
  diag_.horizon_shortened = mpc_->diagnostics().horizon_shortened;
  acc_lin_ = model_.gravity.linear;
  Vector3 moment = Vector3::Zero();
  for (int i = 0; i < kLegs; ++i) {
    Leg& L = legs_[static_cast<std::size_t>(i)];
    L.f_mpc = L.state == LegState::Stance ? mpc_->force(i) : Vector3::Zero();
    if (!L.f_mpc.allFinite()) L.f_mpc.setZero();
    acc_lin_ += L.f_mpc / mass_;
    moment += (Vector3(L.foot.x(), L.foot.y(), ground_z_) - com_).cross(L.f_mpc);
  }
  const Matrix3 Iw = base_rot_ * inertia_ * base_rot_.transpose();
  acc_ang_ = Iw.ldlt().solve(moment);
  if (!acc_ang_.allFinite()) acc_ang_.setZero();
}

void QuadrupedController::leg_control() noexcept {
  compute_joint_jacobians(model_, data_);
  direct_.setZero();
  const double kp = o_.leg_kp * mass_, kd = o_.leg_kd * mass_;
  for (Leg& L : legs_) {
    Jtmp_.setZero();
    frame_jacobian(model_, data_, L.frame, ReferenceFrame::LocalWorldAligned, Jtmp_);
    Vector3 F;
    if (L.state == LegState::Stance) {
      F = -L.f_mpc;  // the leg pushes the ground with the MPC's force
    } else {
      const wbc::Task& t = wbc_.task(L.swing_task);
      F = kp * (t.pose_ref.translation - L.foot) + kd * (t.velocity_ref.head<3>() - L.vfoot);
    }
    direct_.noalias() += Jtmp_.topRows<3>().transpose() * F;
  }
  tau_direct_ = direct_.tail(model_.nv - 6);
  for (Eigen::Index j = 0; j < tau_direct_.size(); ++j) {
    const double lim = model_.effort_limit[6 + j];
    if (std::isfinite(lim)) tau_direct_[j] = std::clamp(tau_direct_[j], -lim, lim);
  }
}

wbc::Status QuadrupedController::compute(ConstVectorRef q, ConstVectorRef v, const std::array<double, kLegs>& foot_force) noexcept {
  diag_.mpc_solved = false, diag_.mpc_us = 0.0;
  if (!q.allFinite() || !v.allFinite()) {
    diag_.wbc_status = wbc_.compute(q, v);  // the WBC's InvalidState output
    return diag_.wbc_status;
  }
  if (tick_ > 0) gait_.advance(o_.dt), t_ += o_.dt;
  ++tick_;
  forward_kinematics(model_, data_, q, v);
  com_ = center_of_mass(model_, data_, q, v);
  vcom_ = data_.vcom;
  base_rot_ = update_frame_placement(model_, data_, base_frame_).rotation;
  const Vector3 omega = data_.oMi[1].rotation * v.segment<3>(3);
  for (Leg& L : legs_) {
    const SE3& M = update_frame_placement(model_, data_, L.frame);
    L.foot = M.translation;
    L.vfoot = frame_velocity(model_, data_, L.frame, ReferenceFrame::LocalWorldAligned).linear;
  }
  // the reference: integrated from the command, kept within 0.1 m of the CoM
  const Matrix3 Ryaw = rot_z(yaw_des_);
  com_des_ += Ryaw * Vector3(command_.x(), command_.y(), 0.0) * o_.dt;
  yaw_des_ += command_.z() * o_.dt;
  for (int a = 0; a < 2; ++a) com_des_[a] = std::clamp(com_des_[a], com_[a] - 0.1, com_[a] + 0.1);
  com_des_.z() = ground_z_ + com_height_;
  const Vector3 rpy = rpy_of(base_rot_);
  yaw_des_ = rpy.z() + std::clamp(wrap_pi(yaw_des_ - rpy.z()), -0.3, 0.3);
  update_legs(foot_force);
  if (o_.use_mpc && ((tick_ - 1) % o_.mpc_every == 0)) run_mpc(rpy, omega);
  // WBC references
  const Vector3 v_ref = rot_z(yaw_des_) * Vector3(command_.x(), command_.y(), 0.0);
  wbc::Task& com = wbc_.task(com_task_);
  com.com_ref = com_des_;
  com.velocity_ref.head<3>() = v_ref;
  com.acceleration_ref.head<3>() = o_.use_mpc ? acc_lin_ : Vector3::Zero();
  wbc::Task& base = wbc_.task(base_task_);
  base.pose_ref = SE3(rot_z(yaw_des_), Vector3::Zero());
  base.velocity_ref << 0, 0, 0, 0, 0, command_.z();
  base.acceleration_ref.tail<3>() = o_.use_mpc ? acc_ang_ : Vector3::Zero();
  for (Leg& L : legs_)
    if (L.force_task >= 0) wbc_.task(L.force_task).force_ref << L.f_mpc, Vector3::Zero();
  const auto t0 = Clock::now();
  if (o_.use_wbc) {
    diag_.wbc_status = wbc_.compute(q, v);
    if (diag_.wbc_status != wbc::Status::Optimal) ++diag_.wbc_fallbacks;
  }
  // the legs' own control: the output without the WBC, and its fallback when its QP fails
  leg_control_ = !o_.use_wbc || diag_.wbc_status != wbc::Status::Optimal;
  if (leg_control_) leg_control();
  diag_.wbc_us = us_since(t0);
  return diag_.wbc_status;
}

}  // namespace sinew::locomotion
