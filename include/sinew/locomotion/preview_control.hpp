// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// ZMP preview control of the cart-table model (Kajita et al., "Biped walking pattern generation by
// using preview control of zero-moment point", ICRA 2003; the servo form of Katayama et al., 1985).
//
// Cart-table model, one horizontal axis, state x = [c, c', c''] (CoM position, velocity,
// acceleration), input the jerk u, period T, CoM height z_c, gravity g:
//   x(k+1) = A x(k) + B u(k),   p(k) = C x(k)
//   A = [1 T T^2/2; 0 1 T; 0 0 1],   B = [T^3/6; T^2/2; T],   C = [1 0 -z_c/g]
// Augmented system (integral action): the state X = [e(k); dx(k)] of the tracking error
// e = p - p_ref and the state increment dx(k) = x(k) - x(k-1), the input du(k) = u(k) - u(k-1):
//   X(k+1) = At X(k) + Bt du(k) - It dp_ref(k+1)
//   At = [1 C A; 0 A],   Bt = [C B; B],   It = [1; 0; 0; 0]
// Cost sum Q_e e^2 + dx' Q_x dx + R du^2. With P the stabilising solution of the discrete algebraic
// Riccati equation (DARE)
//   P = At' P At - At' P Bt (R + Bt' P Bt)^-1 Bt' P At + diag(Q_e, Q_x)
// and M = R + Bt' P Bt, K = M^-1 Bt' P At = [G_i, G_x], Ac = At - Bt K, the law is
//   u(k) = -G_i sum_{i<=k} e(i) - G_x x(k) - sum_{j=1..N} G_p(j) p_ref(k+j)
//   G_p(1) = -G_i,   G_p(j) = -M^-1 Bt' (Ac')^(j-1) P It     (j = 1..N, N = round(preview_time / T))
// written here about the ZMP p0 of the state at reset (x -> x - p0 [1 0 0]', p_ref -> p_ref - p0),
// which is the summed increment law exactly when the robot starts at rest; for p0 = 0 it is
// Kajita's equation. The DARE is solved by the structure-preserving doubling algorithm, then
// polished by Riccati iterations until the residual is below 1e-12 relative.
#include <Eigen/Core>
#include <vector>

namespace sinew::locomotion {

/// What the gains are computed from. Units: s, m, m/s^2.
struct PreviewParameters {
  double dt = 0.005;            ///< T, the control period
  double com_height = 0.814;    ///< z_c, above the ZMP plane
  double gravity = 9.81;        ///< g
  double qe = 1.0;              ///< Q_e, weight of the ZMP tracking error
  Eigen::Matrix3d qx = Eigen::Matrix3d::Zero();  ///< Q_x, weight of the state increment (symmetric, >= 0)
  double r = 1e-6;              ///< R, weight of the jerk increment
  double preview_time = 1.6;    ///< N T; N = round(preview_time / T)
};

/// The gains and the Riccati solution they come from.
struct PreviewGains {
  double gi = 0;                          ///< G_i
  Eigen::RowVector3d gx = Eigen::RowVector3d::Zero();  ///< G_x
  Eigen::VectorXd gp;                     ///< gp[j - 1] = G_p(j), j = 1..N
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();  ///< P, the stabilising DARE solution (augmented)
  Eigen::Matrix4d a = Eigen::Matrix4d::Zero();  ///< At
  Eigen::Vector4d b = Eigen::Vector4d::Zero();  ///< Bt
  Eigen::Matrix4d q = Eigen::Matrix4d::Zero();  ///< diag(Q_e, Q_x)
  double residual = 0;                    ///< |DARE(P) - P| / |P| (max norms)
  double spectral_radius = 0;             ///< of At - Bt [G_i, G_x]
  int iterations = 0;                     ///< doubling steps plus polishing iterations
};

/// The cart-table matrices for period dt and CoM height z_c.
void cart_table(double dt, double com_height, double gravity, Eigen::Matrix3d& A, Eigen::Vector3d& B,
                Eigen::RowVector3d& C) noexcept;

/// Checks the parameters (ArgumentError naming the first bad one and its range), solves the DARE
/// and computes the gains. Throws sinew::Error when the DARE does not converge or its solution
/// does not stabilise the loop (e.g. Q_e = 0 with Q_x = 0).
PreviewGains preview_gains(const PreviewParameters& params);

/// The preview controller for both horizontal axes (columns x and y of a 3x2 state).
/// Construction and set_parameters compute the gains (they allocate); reset and step do not.
class PreviewController {
 public:
  using State = Eigen::Matrix<double, 3, 2>;  ///< rows c, c', c''; columns x, y

  explicit PreviewController(const PreviewParameters& params = {});
  /// Recomputes every gain (and N) from the new parameters; the state is kept.
  void set_parameters(const PreviewParameters& params);
  const PreviewParameters& parameters() const noexcept { return params_; }
  const PreviewGains& gains() const noexcept { return gains_; }
  int preview_steps() const noexcept { return static_cast<int>(gains_.gp.size()); }

  /// Starts at rest with the CoM at (x, y): zero velocity and acceleration, zero integrated error.
  void reset(const Eigen::Vector2d& com) noexcept;
  /// Starts at a given cart-table state (the offset p0 of the law is its ZMP).
  void reset_state(const State& state) noexcept;
  /// Replaces the state (a measured CoM state fed back); the integrated error is kept.
  void set_state(const State& state) noexcept { x_ = state; }

  /// One tick: ref[0] = p_ref(k), ref[j] = p_ref(k + j); samples at or beyond count (count >= 1)
  /// are taken as ref[count - 1]. Accumulates e(k), applies u(k) and advances the state to k + 1.
  /// Returns u(k) (jerk, x and y). With no sample (count < 1) nothing changes and zero is returned.
  Eigen::Vector2d step(const Eigen::Vector2d* ref, int count) noexcept;

  const State& state() const noexcept { return x_; }
  Eigen::Vector2d com() const noexcept { return x_.row(0).transpose(); }
  Eigen::Vector2d com_velocity() const noexcept { return x_.row(1).transpose(); }
  Eigen::Vector2d com_acceleration() const noexcept { return x_.row(2).transpose(); }
  /// The cart-table ZMP C x of the current state.
  Eigen::Vector2d zmp() const noexcept { return (c_ * x_).transpose(); }

 private:
  PreviewParameters params_;
  PreviewGains gains_;
  Eigen::Matrix3d a_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d b_ = Eigen::Vector3d::Zero();
  Eigen::RowVector3d c_ = Eigen::RowVector3d::Zero();
  State x_ = State::Zero();
  Eigen::Vector2d error_sum_ = Eigen::Vector2d::Zero(), p0_ = Eigen::Vector2d::Zero();
  double gp_sum_ = 0;  // sum_j G_p(j)
};

/// A straight walk: the feet start side by side at (0, +-lateral); support foot i = 1..steps is at
/// ((i - 1) stride, -lateral) for odd i (the right foot first), +lateral for even i; the last swing
/// foot lands beside the last support foot.
struct WalkParameters {
  double ssp = 1.0;         ///< single support (s)
  double dsp = 0.2;         ///< double support (s): the ZMP moves linearly between the foot centres
  double stride = 0.3;      ///< x distance between consecutive support feet (m)
  double lateral = 0.1;     ///< half the distance between the feet (m)
  int steps = 5;            ///< single supports
  /// s standing centred before the first double support: at least the preview time, or the first
  /// change is in the window at the start and the controller, starting at rest, is late for it
  double start_hold = 2.0;
  double end_hold = 2.0;    ///< s standing centred between the last two feet after the last one
};

/// The ZMP reference of a walk sampled at dt: samples[k] = p_ref(k T); the run is the first
/// `ticks` samples, followed by `padding` copies of the last one (the preview window at the end).
struct ZmpReference {
  std::vector<Eigen::Vector2d> samples;
  int ticks = 0;
  Eigen::Vector2d final_point = Eigen::Vector2d::Zero();  ///< centred between the last two feet
};
/// ArgumentError naming the parameter: dt > 0 finite, ssp >= dt, 0 <= dsp, steps >= 1, stride
/// and lateral finite, holds >= 0, padding >= 1 (one preview step).
ZmpReference walk_zmp_reference(const WalkParameters& walk, double dt, int padding);

}  // namespace sinew::locomotion
