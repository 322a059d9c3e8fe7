// SPDX-License-Identifier: BSD-3-Clause
// Convex MPC of the ground reaction forces on the single-rigid-body model (locomotion/convex_mpc.hpp;
// Di Carlo et al., IROS 2018). The model and the two QP formulations are described at the top of
// the header; this file builds them without allocation and runs the deadline monitor and the
// fallback.
//
// Discrete step k (dt = D, yaw psi_k, S_ka = I_w,k^-1 [r_ka]x for each foot a in contact):
//   Theta+ = Theta + D Rz^T omega + D^2/2 Rz^T sum_a S_ka f_a
//   p+     = p + D v + D^2/2 (sum_a f_a / m + g)
//   omega+ = omega + D sum_a S_ka f_a
//   v+     = v + D (sum_a f_a / m + g)
// i.e. x_k+1 = A_k x_k + B_k u_k + d, A_k = I + D N_k with N_k^2 = 0 (N_k: omega -> Theta by
// Rz^T, v -> p by I). A_k and A_k^T act on a 12 x m block in O(m): only the Theta and p rows (A)
// or the omega and v rows (A^T) change.
//
// Condensed Hessian: with G_jl = d x_j / d u_l (G_l+1,l = B_l, G_j+1,l = A_j G_jl) and the
// adjoint W_jl = Q G_jl + A_j^T W_j+1,l (W_N+1,l = 0),
//   H_il = sum_{j > max(i,l)} G_ji^T Q G_jl = B_i^T W_i+1,l    (i >= l),
// so each column block l costs one forward and one backward sweep of O(N) small products. The
// gradient is the same sweep on the free response's error e_j = x_free,j - x_ref,j:
//   lambda_N = Q e_N,  lambda_j = Q e_j + A_j^T lambda_j+1,  g_i = B_i^T lambda_i+1.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <Eigen/Eigenvalues>

#include "sinew/error.hpp"
#include "sinew/locomotion/convex_mpc.hpp"

namespace sinew::locomotion {

namespace {

using Clock = std::chrono::steady_clock;

double us_since(Clock::time_point t0) noexcept {
  return std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
}

Matrix3 skew(const Vector3& r) noexcept {
  Matrix3 S;
  S << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
  return S;
}

std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

void require(bool ok, const std::string& what) {
  if (!ok) throw ArgumentError("ConvexMpc: " + what);
}

bool finite_at_least(double x, double lo) { return std::isfinite(x) && x >= lo; }

const ConvexMpcOptions& checked(double mass, const Matrix3& inertia, int nfeet, const ConvexMpcOptions& o) {
  require(std::isfinite(mass) && mass > 0, "mass must be a finite number > 0 kg, not " + num(mass));
  require(inertia.allFinite(), "inertia must be finite");
  const double scale = inertia.cwiseAbs().maxCoeff();
  require((inertia - inertia.transpose()).cwiseAbs().maxCoeff() <= 1e-9 * scale, "inertia must be symmetric");
  const Eigen::SelfAdjointEigenSolver<Matrix3> eig(inertia, Eigen::EigenvaluesOnly);
  require(scale > 0 && eig.eigenvalues().minCoeff() > 1e-12 * scale, "inertia must be positive definite");
  require(nfeet >= 1 && nfeet <= ConvexMpc::kMaxFeet,
          "nfeet must be in [1, " + std::to_string(ConvexMpc::kMaxFeet) + "], not " + std::to_string(nfeet));
  require(o.horizon >= 1 && o.horizon <= ConvexMpc::kMaxHorizon,
          "horizon must be in [1, " + std::to_string(ConvexMpc::kMaxHorizon) + "], not " + std::to_string(o.horizon));
  require(std::isfinite(o.dt) && o.dt > 0, "dt must be a finite number > 0 s, not " + num(o.dt));
  require(std::isfinite(o.mu) && o.mu > 0, "mu must be a finite number > 0, not " + num(o.mu));
  require(finite_at_least(o.f_min, 0.0), "f_min must be a finite number >= 0 N, not " + num(o.f_min));
  require(finite_at_least(o.f_max, o.f_min) && o.f_max > 0,
          "f_max must be a finite number > 0 N and >= f_min (" + num(o.f_min) + "), not " + num(o.f_max));
  for (int i = 0; i < 12; ++i)
    require(finite_at_least(o.weights[static_cast<std::size_t>(i)], 0.0),
            "weights[" + std::to_string(i) + "] must be a finite number >= 0, not " + num(o.weights[static_cast<std::size_t>(i)]));
  require(std::isfinite(o.alpha) && o.alpha > 0, "alpha must be a finite number > 0, not " + num(o.alpha));
  require(finite_at_least(o.gravity, 0.0), "gravity must be a finite number >= 0 m/s^2, not " + num(o.gravity));
  require(o.budget_us > 0, "budget_us must be > 0 us (inf: no deadline), not " + num(o.budget_us));
  require(o.min_horizon >= 1 && o.min_horizon <= o.horizon,
          "min_horizon must be in [1, horizon = " + std::to_string(o.horizon) + "], not " + std::to_string(o.min_horizon));
  require(o.formulation == MpcFormulation::Condensed || o.formulation == MpcFormulation::Sparse,
          "formulation must be Condensed or Sparse");
  return o;
}

// QP sizes of a formulation for horizon h and c (step, foot) contacts.
struct Size {
  int n, me, mi;
};
Size condensed_size(int c) { return {3 * c, 0, 4 * c}; }
Size sparse_size(int h, int nf) { return {12 * h + 3 * nf * h, 12 * h, 4 * nf * h}; }
Size solver_size(int N, int nf, MpcFormulation f) {
  if (f == MpcFormulation::Sparse) return sparse_size(N, nf);
  const Size s = condensed_size(N * nf);
  return {std::max(1, s.n), 0, s.mi};
}

// The friction pyramid of the force at column j (rows r..r+3) and its normal bounds.
void pyramid_rows(qp::Problem& p, int r, int j, double mu) {
  for (int axis = 0; axis < 2; ++axis) {
    const int a = r + 2 * axis;
    p.C(a, j + axis) = 1, p.C(a, j + 2) = -mu;  // f_t - mu f_z <= 0
    p.C(a + 1, j + axis) = 1, p.C(a + 1, j + 2) = mu;  // f_t + mu f_z >= 0
  }
}
void pyramid_bounds(qp::Problem& p, int r, int j, bool active, double f_min, double f_max) {
  for (int axis = 0; axis < 2; ++axis) {
    const int a = r + 2 * axis;
    p.l[a] = -qp::kInf, p.u[a] = active ? 0.0 : qp::kInf;
    p.l[a + 1] = active ? 0.0 : -qp::kInf, p.u[a + 1] = qp::kInf;
  }
  p.x_min[j + 2] = active ? f_min : -qp::kInf;
  p.x_max[j + 2] = active ? f_max : qp::kInf;
}

}  // namespace

const char* to_string(MpcFormulation f) noexcept { return f == MpcFormulation::Sparse ? "sparse" : "condensed"; }

const char* to_string(MpcStatus s) noexcept {
  switch (s) {
    case MpcStatus::Optimal: return "optimal";
    case MpcStatus::Fallback: return "fallback";
    case MpcStatus::InvalidInput: return "invalid input";
  }
  return "?";
}

Vector12 SrbState::vector() const noexcept {
  Vector12 x;
  x << rpy, position, angular_velocity, linear_velocity;
  return x;
}

SrbState SrbState::from_vector(const Vector12& x) noexcept {
  return {x.segment<3>(0), x.segment<3>(3), x.segment<3>(6), x.segment<3>(9)};
}

ConvexMpc::ConvexMpc(double mass, const Matrix3& inertia, int nfeet, ConvexMpcOptions o)
    : mass_(mass),
      inertia_(inertia),
      nf_(nfeet),
      N_(o.horizon),
      o_(checked(mass, inertia, nfeet, o)),
      h_(o.horizon),
      solver_(solver_size(o.horizon, nfeet, o.formulation).n, solver_size(o.horizon, nfeet, o.formulation).me,
              solver_size(o.horizon, nfeet, o.formulation).mi) {
  inertia_inv_ = inertia_.inverse();
  const auto N = static_cast<std::size_t>(N_), NF = N * static_cast<std::size_t>(nf_);
  ref_.assign(N, Vector12::Zero());
  contact_.assign(NF, 1);
  foot_.assign(NF, Vector3::Zero());
  RzT_.assign(N, Matrix3::Identity());
  S_.assign(NF, Matrix3::Zero());
  xfree_.assign(N + 1, Vector12::Zero());
  col_.assign(N, 0), nc_.assign(N, 0);
  F_ = Matrix3X::Zero(3, N_ * nf_);
  Fprev_ = F_;
  cprev_ = contact_;
  X_ = Matrix12X::Zero(12, N_);
  T1_ = Matrix3X::Zero(3, 3 * nf_), T2_ = T1_;
  solver_.settings = o_.qp;
  if (o_.formulation == MpcFormulation::Condensed) {
    G_ = Matrix12X::Zero(12, 3 * nf_ * (N_ + 1));
    W_ = Matrix12X::Zero(12, 3 * nf_);
    lam_ = Matrix12X::Zero(12, 1);
    for (int c = 0; c <= N_ * nf_; ++c) {
      const Size s = condensed_size(c);
      problems_.emplace_back(s.n, s.me, s.mi);
      results_.emplace_back(s.n, s.me, s.mi);
      qp::Problem& p = problems_.back();
      for (int j = 0; j < c; ++j) pyramid_rows(p, 4 * j, 3 * j, o_.mu), pyramid_bounds(p, 4 * j, 3 * j, true, o_.f_min, o_.f_max);
    }
  } else {
    double wmax = 0;
    for (double w : o_.weights) wmax = std::max(wmax, w);
    rho_ = std::max(1.0, wmax);
    const int ne = 24 + 3 * nf_;
    E_ = Eigen::MatrixXd::Zero(12, ne);
    EtE_ = Eigen::MatrixXd::Zero(ne, ne);
    Eb_ = Eigen::VectorXd::Zero(ne);
    Ecol_ = Eigen::VectorXi::Zero(ne);
    for (int h = 0; h <= N_; ++h) {
      if (h < o_.min_horizon) {
        problems_.emplace_back();
        results_.emplace_back();
        continue;
      }
      const Size s = sparse_size(h, nf_);
      problems_.emplace_back(s.n, s.me, s.mi);
      results_.emplace_back(s.n, s.me, s.mi);
      qp::Problem& p = problems_.back();
      for (int k = 0; k < h; ++k) {
        p.A.block<12, 12>(12 * k, 12 * k).setIdentity();  // x_k+1
        for (int a = 0; a < nf_; ++a) {
          const int r = 4 * (k * nf_ + a), j = 12 * h + 3 * (k * nf_ + a);
          pyramid_rows(p, r, j, o_.mu), pyramid_bounds(p, r, j, true, o_.f_min, o_.f_max);
        }
      }
    }
  }
  last_ = problems_.size() - 1;
}

bool ConvexMpc::set_reference(int k, const Vector12& x_ref) noexcept {
  if (k < 0 || k >= N_) return false;
  ref_[static_cast<std::size_t>(k)] = x_ref;
  return true;
}

bool ConvexMpc::set_contact(int k, int foot, bool in_contact) noexcept {
  if (k < 0 || k >= N_ || foot < 0 || foot >= nf_) return false;
  contact_[static_cast<std::size_t>(k * nf_ + foot)] = in_contact ? 1 : 0;
  return true;
}

bool ConvexMpc::set_foot(int k, int foot, const Vector3& r) noexcept {
  if (k < 0 || k >= N_ || foot < 0 || foot >= nf_) return false;
  foot_[static_cast<std::size_t>(k * nf_ + foot)] = r;
  return true;
}

Vector3 ConvexMpc::force(int k, int foot) const noexcept {
  if (k < 0 || k >= diag_.horizon || foot < 0 || foot >= nf_) return Vector3::Zero();
  return F_.col(k * nf_ + foot);
}

Vector12 ConvexMpc::predicted(int k) const noexcept {
  if (k < 0 || k >= diag_.horizon) return Vector12::Zero();
  return X_.col(k);
}

bool ConvexMpc::set_budget_us(double budget_us) noexcept {
  if (!(budget_us > 0)) return false;
  o_.budget_us = budget_us;
  fast_ = 0;
  return true;
}

void ConvexMpc::reset() noexcept {
  solver_.reset();
  hprev_ = 0;
}

int ConvexMpc::contact_count(int h) const noexcept {
  int c = 0;
  for (int i = 0; i < h * nf_; ++i) c += contact_[static_cast<std::size_t>(i)];
  return c;
}

bool ConvexMpc::inputs_finite(const SrbState& x0, int h) const noexcept {
  if (!x0.rpy.allFinite() || !x0.position.allFinite() || !x0.angular_velocity.allFinite() || !x0.linear_velocity.allFinite())
    return false;
  for (int k = 0; k < h; ++k) {
    if (!ref_[static_cast<std::size_t>(k)].allFinite()) return false;
    for (int a = 0; a < nf_; ++a) {
      const auto i = static_cast<std::size_t>(k * nf_ + a);
      if (contact_[i] && !foot_[i].allFinite()) return false;
    }
  }
  return true;
}

void ConvexMpc::build_model(const Vector12& x0, int h) noexcept {
  const double D = o_.dt, gz = -o_.gravity;
  int col = 0;
  xfree_[0] = x0;
  for (int k = 0; k < h; ++k) {
    const auto K = static_cast<std::size_t>(k);
    const double psi = k == 0 ? x0(2) : ref_[K - 1](2);
    const double c = std::cos(psi), s = std::sin(psi);
    Matrix3 Rz;
    Rz << c, -s, 0, s, c, 0, 0, 0, 1;
    RzT_[K] = Rz.transpose();
    const Matrix3 Iw_inv = Rz * inertia_inv_ * RzT_[K];
    col_[K] = col;
    int n = 0;
    for (int a = 0; a < nf_; ++a) {
      const auto i = static_cast<std::size_t>(k * nf_ + a);
      if (!contact_[i]) continue;
      S_[i] = Iw_inv * skew(foot_[i]);
      ++n;
    }
    nc_[K] = n;
    col += 3 * n;
    // free response: A_k x + d
    const Vector12& x = xfree_[K];
    Vector12& y = xfree_[K + 1];
    y = x;
    y.segment<3>(0) += D * (RzT_[K] * x.segment<3>(6));
    y.segment<3>(3) += D * x.segment<3>(9);
    y(5) += 0.5 * D * D * gz;
    y(11) += D * gz;
  }
}

Vector12 ConvexMpc::step(int k, const Vector12& x) const noexcept {
  const double D = o_.dt;
  const auto K = static_cast<std::size_t>(k);
  Vector3 Sf = Vector3::Zero(), fsum = Vector3::Zero();
  for (int a = 0; a < nf_; ++a) {
    const auto i = static_cast<std::size_t>(k * nf_ + a);
    if (!contact_[i]) continue;
    const Vector3 f = F_.col(k * nf_ + a);
    Sf += S_[i] * f;
    fsum += f;
  }
  const Vector3 acc = fsum / mass_ + Vector3(0, 0, -o_.gravity);
  Vector12 y = x;
  y.segment<3>(0) += RzT_[K] * (D * x.segment<3>(6) + 0.5 * D * D * Sf);
  y.segment<3>(3) += D * x.segment<3>(9) + 0.5 * D * D * acc;
  y.segment<3>(6) += D * Sf;
  y.segment<3>(9) += D * acc;
  return y;
}

void ConvexMpc::bt_times(int i, const Eigen::Ref<const Matrix12X>& W, qp::Problem& p, int col, bool gradient) noexcept {
  // rows of H (or entries of g) of the forces of step i: B_i^T W, foot by foot
  const auto I = static_cast<std::size_t>(i);
  const double D = o_.dt, h2 = 0.5 * D * D;
  const int m = static_cast<int>(W.cols());
  auto T1 = T1_.leftCols(m);
  auto T2 = T2_.leftCols(m);
  T1.noalias() = (h2 * RzT_[I].transpose()).lazyProduct(W.topRows<3>());
  T1 += D * W.middleRows<3>(6);
  T2 = (h2 / mass_) * W.middleRows<3>(3) + (D / mass_) * W.bottomRows<3>();
  int row = col_[I];
  for (int a = 0; a < nf_; ++a) {
    const auto ia = static_cast<std::size_t>(i * nf_ + a);
    if (!contact_[ia]) continue;
    if (gradient) {
      p.g.segment<3>(row).noalias() = S_[ia].transpose().lazyProduct(T1.col(0));
      p.g.segment<3>(row) += T2.col(0);
    } else {
      auto Hb = p.H.block(row, col, 3, m);
      Hb.noalias() = S_[ia].transpose().lazyProduct(T1);
      Hb += T2;
    }
    row += 3;
  }
}

void ConvexMpc::apply_a(int j, Eigen::Ref<Matrix12X> G) const noexcept {
  // G := A_j G  (Theta += D Rz^T omega, p += D v)
  const auto J = static_cast<std::size_t>(j);
  const double D = o_.dt;
  const Matrix3 M = D * RzT_[J];
  for (int c = 0; c < G.cols(); ++c) {
    G.col(c).segment<3>(0) += M * G.col(c).segment<3>(6);
    G.col(c).segment<3>(3) += D * G.col(c).segment<3>(9);
  }
}

void ConvexMpc::apply_at(int j, Eigen::Ref<Matrix12X> W) const noexcept {
  // W := A_j^T W  (omega += D Rz W_Theta, v += D W_p)
  const auto J = static_cast<std::size_t>(j);
  const double D = o_.dt;
  const Matrix3 M = D * RzT_[J].transpose();
  for (int c = 0; c < W.cols(); ++c) {
    W.col(c).segment<3>(6) += M * W.col(c).segment<3>(0);
    W.col(c).segment<3>(9) += D * W.col(c).segment<3>(3);
  }
}

void ConvexMpc::build_condensed(int h, qp::Problem& p) noexcept {
  const double D = o_.dt, h2 = 0.5 * D * D;
  const Eigen::Map<const Vector12> q(o_.weights.data());
  const int blk = 3 * nf_;
  for (int l = 0; l < h; ++l) {
    const auto L = static_cast<std::size_t>(l);
    const int m = 3 * nc_[L];
    if (m == 0) continue;
    // G_l+1,l = B_l
    auto G0 = G_.middleCols(blk * (l + 1), m);
    int c = 0;
    for (int a = 0; a < nf_; ++a) {
      const auto ia = static_cast<std::size_t>(l * nf_ + a);
      if (!contact_[ia]) continue;
      auto B = G0.middleCols(c, 3);
      B.middleRows<3>(6) = D * S_[ia];
      B.middleRows<3>(0).noalias() = (h2 * RzT_[L]).lazyProduct(S_[ia]);
      B.middleRows<3>(3) = (h2 / mass_) * Matrix3::Identity();
      B.middleRows<3>(9) = (D / mass_) * Matrix3::Identity();
      c += 3;
    }
    for (int j = l + 1; j < h; ++j) {  // G_j+1,l = A_j G_j,l
      auto Gn = G_.middleCols(blk * (j + 1), m);
      Gn = G_.middleCols(blk * j, m);
      apply_a(j, Gn);
    }
    auto W = W_.leftCols(m);
    W.setZero();
    for (int j = h; j > l; --j) {  // W_j,l = Q G_j,l + A_j^T W_j+1,l;  H_j-1,l = B_j-1^T W_j,l
      if (j < h) apply_at(j, W);
      W += q.asDiagonal() * G_.middleCols(blk * j, m);
      if (nc_[static_cast<std::size_t>(j - 1)] > 0) bt_times(j - 1, W, p, col_[L], false);
    }
  }
  p.H.diagonal().array() += o_.alpha;
  // gradient: lambda_j = Q e_j + A_j^T lambda_j+1, g_j-1 = B_j-1^T lambda_j
  auto lam = lam_.leftCols(1);
  lam.setZero();
  for (int j = h; j >= 1; --j) {
    if (j < h) apply_at(j, lam);
    lam.col(0) += q.cwiseProduct(xfree_[static_cast<std::size_t>(j)] - ref_[static_cast<std::size_t>(j - 1)]);
    if (nc_[static_cast<std::size_t>(j - 1)] > 0) bt_times(j - 1, lam, p, 0, true);
  }
}

void ConvexMpc::build_sparse(const Vector12& x0, int h, qp::Problem& p) noexcept {
  // z = [x_1 .. x_h, u_0 .. u_h-1]; row block k: x_k+1 - A_k x_k - B_k u_k = d (+ A_0 x0 for k = 0)
  const double D = o_.dt, h2 = 0.5 * D * D, gz = -o_.gravity;
  const int uoff = 12 * h, blk = 3 * nf_;
  p.H.setZero();
  p.g.setZero();
  for (int j = 0; j < h; ++j) {
    const auto J = static_cast<std::size_t>(j);
    for (int i = 0; i < 12; ++i) p.H(12 * j + i, 12 * j + i) = o_.weights[static_cast<std::size_t>(i)];
    p.g.segment<12>(12 * j) = -Eigen::Map<const Vector12>(o_.weights.data()).cwiseProduct(ref_[J]);
  }
  for (int i = uoff; i < p.n(); ++i) p.H(i, i) = o_.alpha;
  for (int k = 0; k < h; ++k) {
    const auto K = static_cast<std::size_t>(k);
    const int r = 12 * k;
    // -A_k on x_k (for k >= 1), or A_0 x0 on the right-hand side
    Matrix12 Ak = Matrix12::Identity();
    Ak.block<3, 3>(0, 6) = D * RzT_[K];
    Ak.block<3, 3>(3, 9) = D * Matrix3::Identity();
    Vector12 bk = Vector12::Zero();
    bk(5) = h2 * gz, bk(11) = D * gz;
    if (k == 0) bk += Ak * x0;
    else p.A.block<12, 12>(r, 12 * (k - 1)) = -Ak;
    p.b.segment<12>(r) = bk;
    for (int a = 0; a < nf_; ++a) {
      const auto ia = static_cast<std::size_t>(k * nf_ + a);
      auto B = p.A.block<12, 3>(r, uoff + blk * k + 3 * a);
      const bool on = contact_[ia] != 0;
      if (on) {
        B.middleRows<3>(0).noalias() = (-h2 * RzT_[K]).lazyProduct(S_[ia]);
        B.middleRows<3>(3) = (-h2 / mass_) * Matrix3::Identity();
        B.middleRows<3>(6) = -D * S_[ia];
        B.middleRows<3>(9) = (-D / mass_) * Matrix3::Identity();
      } else {
        B.setZero();
      }
      pyramid_bounds(p, 4 * (k * nf_ + a), uoff + blk * k + 3 * a, on, o_.f_min, o_.f_max);
    }
    // + rho/2 |E_k z - b_k|^2: zero on the feasible set, makes H positive definite
    int ne = 0;
    if (k >= 1)
      for (int i = 0; i < 12; ++i) Ecol_[ne++] = 12 * (k - 1) + i;
    for (int i = 0; i < 12; ++i) Ecol_[ne++] = 12 * k + i;
    for (int i = 0; i < blk; ++i) Ecol_[ne++] = uoff + blk * k + i;
    for (int i = 0; i < ne; ++i) E_.col(i) = p.A.block<12, 1>(r, Ecol_[i]);
    auto E = E_.leftCols(ne);
    auto EtE = EtE_.topLeftCorner(ne, ne);
    EtE.noalias() = E.transpose() * E;
    auto Eb = Eb_.head(ne);
    Eb.noalias() = E.transpose() * bk;
    for (int j = 0; j < ne; ++j) {
      p.g[Ecol_[j]] -= rho_ * Eb[j];
      for (int i = 0; i < ne; ++i) p.H(Ecol_[i], Ecol_[j]) += rho_ * EtE(i, j);
    }
  }
}

void ConvexMpc::extract(int h, const qp::Result& r) noexcept {
  F_.setZero();
  for (int k = 0; k < h; ++k) {
    const auto K = static_cast<std::size_t>(k);
    int c = 0;
    for (int a = 0; a < nf_; ++a) {
      const auto ia = static_cast<std::size_t>(k * nf_ + a);
      if (!contact_[ia]) continue;
      const int j = o_.formulation == MpcFormulation::Condensed ? col_[K] + 3 * c : 12 * h + 3 * (k * nf_ + a);
      F_.col(k * nf_ + a) = r.x.segment<3>(j);
      ++c;
    }
  }
}

void ConvexMpc::fallback(int h) noexcept {
  F_.setZero();
  for (int k = 0; k < h; ++k) {
    bool shift = k + 1 < hprev_;
    int n = 0;
    for (int a = 0; a < nf_; ++a) {
      const auto ia = static_cast<std::size_t>(k * nf_ + a);
      n += contact_[ia];
      if (shift && cprev_[static_cast<std::size_t>((k + 1) * nf_ + a)] != contact_[ia]) shift = false;
    }
    if (shift && !Fprev_.middleCols((k + 1) * nf_, nf_).allFinite()) shift = false;
    for (int a = 0; a < nf_; ++a) {
      const auto ia = static_cast<std::size_t>(k * nf_ + a);
      if (!contact_[ia]) continue;
      if (shift) F_.col(k * nf_ + a) = Fprev_.col((k + 1) * nf_ + a);
      else F_.col(k * nf_ + a) = Vector3(0, 0, std::clamp(mass_ * o_.gravity / n, o_.f_min, o_.f_max));
    }
  }
}

void ConvexMpc::predict(const Vector12& x0, int h) noexcept {
  X_.setZero();
  Vector12 x = x0;
  for (int k = 0; k < h; ++k) {
    x = step(k, x);
    X_.col(k) = x;
  }
}

void ConvexMpc::monitor(double elapsed_us) noexcept {
  if (elapsed_us > o_.budget_us) {
    ++diag_.overruns;
    fast_ = 0;
    if (h_ > o_.min_horizon) --h_, ++diag_.horizon_shortened;
  } else if (elapsed_us < 0.5 * o_.budget_us && h_ < N_) {
    if (++fast_ >= kGrowAfter) ++h_, fast_ = 0;
  } else {
    fast_ = 0;
  }
}

MpcStatus ConvexMpc::solve(const SrbState& x0) noexcept {
  const Clock::time_point t0 = Clock::now();
  const int h = h_;
  diag_.horizon = h;
  diag_.iterations = 0;
  diag_.build_us = diag_.qp_us = 0;
  if (!inputs_finite(x0, h)) {
    F_.setZero();
    X_.setZero();
    diag_.status = MpcStatus::InvalidInput;
    diag_.qp_status = qp::SolveStatus::InvalidInput;
    diag_.variables = diag_.equalities = diag_.rows = 0;
    ++diag_.invalid_inputs;
    hprev_ = 0;
    diag_.solve_us = us_since(t0);
    return diag_.status;
  }
  const Vector12 x = x0.vector();
  build_model(x, h);
  const int c = contact_count(h);
  bool solved = false;
  if (o_.formulation == MpcFormulation::Condensed && c == 0) {
    // nothing to optimise: every foot in the air
    F_.setZero();
    diag_.qp_status = qp::SolveStatus::Solved;
    diag_.variables = diag_.equalities = diag_.rows = 0;
    diag_.build_us = us_since(t0);
    solved = true;
  } else {
    const std::size_t idx = static_cast<std::size_t>(o_.formulation == MpcFormulation::Condensed ? c : h);
    qp::Problem& p = problems_[idx];
    qp::Result& r = results_[idx];
    if (o_.formulation == MpcFormulation::Condensed) build_condensed(h, p);
    else build_sparse(x, h, p);
    const Clock::time_point t1 = Clock::now();
    diag_.build_us = std::chrono::duration<double, std::micro>(t1 - t0).count();
    diag_.qp_status = solver_.solve(p, r);
    diag_.qp_us = us_since(t1);
    diag_.iterations = r.iterations;
    diag_.variables = p.n(), diag_.equalities = p.m_eq(), diag_.rows = p.m_in();
    last_ = idx;
    solved = diag_.qp_status == qp::SolveStatus::Solved && r.x.allFinite();
    if (solved) extract(h, r);
  }
  if (solved) {
    diag_.status = MpcStatus::Optimal;
  } else {
    fallback(h);
    diag_.status = MpcStatus::Fallback;
    ++diag_.fallbacks;
  }
  Fprev_ = F_;
  cprev_ = contact_;
  hprev_ = h;
  predict(x, h);
  diag_.solve_us = us_since(t0);
  monitor(diag_.solve_us);
  return diag_.status;
}

}  // namespace sinew::locomotion
