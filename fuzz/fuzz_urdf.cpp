// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target for the URDF loader (fuzz/README.md).
//
// The input bytes are a URDF document given to sinew::load_urdf_string three times: default
// options, free_flyer and strict. sinew::Error is the expected outcome for bad input; any other
// exception, a sanitizer report or a failed check below is a finding (the target aborts).
//
// Checks on a loaded model:
//  - the three loads agree: free_flyer loads iff the default load does (with 1 joint, 7 q and 6 v
//    more); strict loads iff the default load has no warnings;
//  - structural invariants of Model (indices, sizes, depth-first order, mimics, unit axes);
//  - every number of the model is finite (the loader rejects non-finite input);
//  - forward kinematics, frame placements, joint/frame Jacobians, their time variation and the
//    centre of mass at the neutral and at random configurations are finite and the rotations
//    orthonormal, whenever the magnitudes involved cannot overflow a double;
//  - frame Jacobians agree with central finite differences of the frame pose (through integrate),
//    dJ agrees with finite differences of J along v, compute_frame_jacobian agrees with
//    frame_jacobian, and compute_joint_jacobians(q) agrees with forward_kinematics + (model, data).
//
// Model numbers that become infinite or NaN only because the document holds numbers so large that
// arithmetic on them overflows (such as a mass of 1e300 merged with another, or limits of +-1e308
// whose range overflows) are also reported; set SINEW_FUZZ_ALLOW_OVERFLOW=1 in the environment to
// accept those while fuzzing for other bugs (fuzz/README.md, "Findings").
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <functional>
#include <string>
#include <typeinfo>

#include "sinew/error.hpp"
#include "sinew/kinematics/center_of_mass.hpp"
#include "sinew/kinematics/forward.hpp"
#include "sinew/kinematics/jacobian.hpp"
#include "sinew/model/configuration.hpp"
#include "sinew/model/data.hpp"
#include "sinew/model/urdf.hpp"
#include "sinew/spatial/so3.hpp"

using namespace sinew;

namespace {

// Magnitudes below this cannot overflow through the few products and the sums along a chain
// that kinematics does (|x| <= 1e100 squared is 1e200, times a few thousand joints stays finite).
constexpr double kTame = 1e100;
// Finite-difference oracles only for models of moderate size (both in metres and in joints).
constexpr double kFdScale = 1e3;
constexpr int kFdMaxDofs = 64;
constexpr int kMaxFramesChecked = 48;

[[noreturn]] void finding(const char* what, const std::string& detail = {}) {
  std::fprintf(stderr, "\n==== sinew fuzz_urdf FINDING: %s%s%s\n", what, detail.empty() ? "" : ": ", detail.c_str());
  std::fflush(stderr);
  std::abort();
}

#define FUZZ_CHECK(cond, ...)                                                        \
  do {                                                                               \
    if (!(cond)) finding("check failed: " #cond " (" __FILE__ ":" STR_(__LINE__) ")", \
                         std::string(__VA_ARGS__));                                  \
  } while (0)
#define STR_(x) STR2_(x)
#define STR2_(x) #x

bool allow_overflow() {
  static const bool allow = [] {
    const char* e = std::getenv("SINEW_FUZZ_ALLOW_OVERFLOW");
    return e && *e && std::strcmp(e, "0") != 0;
  }();
  return allow;
}

// Largest magnitude of any decimal or hexadecimal number written in the document: what the
// author asked for, so an overflow it causes can be told apart from one sinew makes up.
double largest_number_in(const std::string& xml) {
  double big = 0;
  const char* s = xml.c_str();  // std::string keeps a terminating NUL
  const char* end = s + xml.size();
  for (const char* p = s; p < end;) {
    const bool starts = std::isdigit(static_cast<unsigned char>(*p)) || *p == '.' ||
                        ((*p == '-' || *p == '+') && p + 1 < end &&
                         (std::isdigit(static_cast<unsigned char>(p[1])) || p[1] == '.'));
    if (!starts) {
      ++p;
      continue;
    }
    char* stop = nullptr;
    const double x = std::strtod(p, &stop);
    if (stop <= p) {
      ++p;
      continue;
    }
    big = std::max(big, std::isfinite(x) ? std::abs(x) : HUGE_VAL);
    p = stop;
  }
  return big;
}

// The bound in the check is not met; `input_overflows` tells whether numbers in the document are
// large enough to explain it.
void overflow_or_finding(bool input_overflows, const char* what, const std::string& detail = {}) {
  if (input_overflows) {
    if (allow_overflow()) return;
    finding((std::string(what) + " [document holds numbers >= 1e100: overflow class]").c_str(), detail);
  }
  finding(what, detail);
}

bool finite(const SE3& M) { return M.rotation.allFinite() && M.translation.allFinite(); }
bool orthonormal(const Matrix3& R, double tol = 1e-6) {
  return (R.transpose() * R - Matrix3::Identity()).cwiseAbs().maxCoeff() < tol && R.determinant() > 0;
}
bool no_nan(const VectorX& x) { return !x.hasNaN(); }

std::string str(double x) {
  char b[64];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}

// ---- structural invariants -------------------------------------------------------------------
void check_structure(const Model& m) {
  const int nj = m.njoints();
  FUZZ_CHECK(nj >= 1);
  FUZZ_CHECK(m.joints[0].type == JointType::Universe);
  FUZZ_CHECK(static_cast<int>(m.inertias.size()) == nj);
  FUZZ_CHECK(static_cast<int>(m.subtree_end.size()) == nj);
  FUZZ_CHECK(static_cast<int>(m.supports.size()) == nj);
  int nq = 0, nv = 0;
  for (int i = 1; i < nj; ++i) {
    const JointModel& j = m.joints[i];
    FUZZ_CHECK(j.type != JointType::Universe, j.name);
    FUZZ_CHECK(j.parent >= 0 && j.parent < i, j.name);
    FUZZ_CHECK(j.nq == joint_nq(j.type) && j.nv == joint_nv(j.type), j.name);
    FUZZ_CHECK(j.idx_q == nq && j.idx_v == nv, j.name);
    nq += j.nq;
    nv += j.nv;
    if (j.type == JointType::Revolute || j.type == JointType::Prismatic)
      FUZZ_CHECK(std::abs(j.axis.norm() - 1) < 1e-12, j.name);
    FUZZ_CHECK(m.subtree_end[i] > i && m.subtree_end[i] <= m.subtree_end[j.parent], j.name);
    FUZZ_CHECK(!m.supports[i].empty() && m.supports[i].back() == i, j.name);
    FUZZ_CHECK(m.supports[i].size() == m.supports[j.parent].size() + 1, j.name);
    // depth-first: joint i lies in the subtree of its parent, and the previous joint is its
    // parent or in a sibling subtree that ended before i
    FUZZ_CHECK(i >= j.parent + 1 && i < m.subtree_end[j.parent], j.name);
  }
  FUZZ_CHECK(m.subtree_end[0] == nj);
  FUZZ_CHECK(m.nq == nq && m.nv == nv);
  FUZZ_CHECK(m.lower_position_limit.size() == nq && m.upper_position_limit.size() == nq);
  FUZZ_CHECK(m.velocity_limit.size() == nv && m.effort_limit.size() == nv);
  FUZZ_CHECK(m.damping.size() == nv && m.friction.size() == nv && m.armature.size() == nv);
  FUZZ_CHECK(no_nan(m.lower_position_limit) && no_nan(m.upper_position_limit));
  FUZZ_CHECK(no_nan(m.velocity_limit) && no_nan(m.effort_limit));
  FUZZ_CHECK((m.lower_position_limit.array() <= m.upper_position_limit.array()).all());
  FUZZ_CHECK((m.velocity_limit.array() >= 0).all() && (m.effort_limit.array() >= 0).all());

  const int nf = m.nframes();
  FUZZ_CHECK(nf >= 1 && m.frames[0].name == "universe");
  for (int f = 0; f < nf; ++f) {
    const Frame& fr = m.frames[f];
    FUZZ_CHECK(fr.parent_joint >= 0 && fr.parent_joint < nj, fr.name);
    FUZZ_CHECK(fr.parent_frame >= 0 && (f == 0 || fr.parent_frame < f), fr.name);
    const int found = m.find_frame(fr.name);
    FUZZ_CHECK(found >= 0 && m.frames[found].name == fr.name, fr.name);
  }
  for (int i = 1; i < nj; ++i) {
    const int found = m.find_joint(m.joints[i].name);
    FUZZ_CHECK(found >= 1 && m.joints[found].name == m.joints[i].name, m.joints[i].name);
  }
  for (const Geometry& g : m.geometries) {
    FUZZ_CHECK(g.parent_joint >= 0 && g.parent_joint < nj, g.name);
    FUZZ_CHECK(g.parent_frame >= 0 && g.parent_frame < nf, g.name);
    FUZZ_CHECK(m.frames[g.parent_frame].parent_joint == g.parent_joint, g.name);
  }
  for (const Mimic& mi : m.mimics) {
    FUZZ_CHECK(mi.joint >= 1 && mi.joint < nj && mi.mimicked >= 1 && mi.mimicked < nj);
    FUZZ_CHECK(mi.joint != mi.mimicked);
    FUZZ_CHECK(m.joints[mi.joint].nq == 1 && m.joints[mi.mimicked].nq == 1);
  }
}

// Every number the loader stored must be finite (limits may be +-inf: "none given").
void check_model_numbers(const Model& m, bool input_overflows) {
  auto bad = [&](const std::string& what) { overflow_or_finding(input_overflows, "non-finite number in the loaded model", what); };
  for (const JointModel& j : m.joints)
    if (!finite(j.placement) || !j.axis.allFinite()) bad("joint '" + j.name + "' placement or axis");
  for (const Frame& f : m.frames)
    if (!finite(f.placement)) bad("frame '" + f.name + "' placement");
  for (int i = 0; i < m.njoints(); ++i) {
    const Inertia& I = m.inertias[i];
    if (!std::isfinite(I.mass) || !I.lever.allFinite() || !I.inertia.allFinite())
      bad("inertia of joint '" + m.joints[i].name + "' (mass " + str(I.mass) + ")");
    if (I.mass < 0) finding("negative mass in the loaded model", m.joints[i].name);
  }
  for (const Geometry& g : m.geometries)
    if (!finite(g.placement) || !g.size.allFinite() || !g.mesh_scale.allFinite()) bad("geometry '" + g.name + "'");
  for (const Mimic& mi : m.mimics)
    if (!std::isfinite(mi.multiplier) || !std::isfinite(mi.offset)) bad("mimic of joint " + std::to_string(mi.joint));
  if (!m.damping.allFinite() || !m.friction.allFinite() || !m.armature.allFinite()) bad("damping/friction/armature");
  for (const JointModel& j : m.joints)
    if (!orthonormal(j.placement.rotation)) finding("joint placement rotation is not orthonormal", j.name);
  for (const Frame& f : m.frames)
    if (!orthonormal(f.placement.rotation)) finding("frame placement rotation is not orthonormal", f.name);
}

// Largest translation in the model: bounds (with |q|) the size of every kinematic quantity.
double model_scale(const Model& m) {
  double s = 0;
  for (const JointModel& j : m.joints) s = std::max(s, j.placement.translation.cwiseAbs().maxCoeff());
  for (const Frame& f : m.frames) s = std::max(s, f.placement.translation.cwiseAbs().maxCoeff());
  for (const Inertia& I : m.inertias) s = std::max(s, I.lever.cwiseAbs().maxCoeff());
  return s;
}

double max_abs(const MatrixX& A) { return A.size() ? A.cwiseAbs().maxCoeff() : 0.0; }

// ---- kinematics -------------------------------------------------------------------------------
// Checks at configuration q (already valid for the model: quaternions normalized).
void check_kinematics_at(const Model& m, Data& d, const VectorX& q, std::uint64_t& rng) {
  const int nv = m.nv;
  VectorX v(nv), a(nv);
  for (int k = 0; k < nv; ++k) v[k] = 2 * uniform01(rng) - 1;
  for (int k = 0; k < nv; ++k) a[k] = 2 * uniform01(rng) - 1;

  const double qmax = q.size() ? q.cwiseAbs().maxCoeff() : 0.0;
  const double L = std::max(model_scale(m), qmax) * (m.njoints() + 1) + 1;  // bounds every lever arm
  const bool tame = std::isfinite(L) && L < kTame;

  forward_kinematics(m, d, q, v, a);
  update_frame_placements(m, d);
  compute_joint_jacobians(m, d);
  const Matrix6X J_from_fk = d.J;
  compute_joint_jacobians(m, d, q);
  const Vector3 com = center_of_mass(m, d, q, v);
  const Matrix3X Jcom = jacobian_center_of_mass(m, d, q);
  if (!tame) return;  // magnitudes where a double may legitimately overflow: no claims

  for (int i = 1; i < m.njoints(); ++i) {
    const std::string& n = m.joints[i].name;
    FUZZ_CHECK(finite(d.oMi[i]) && finite(d.liMi[i]), "oMi of joint '" + n + "'");
    FUZZ_CHECK(orthonormal(d.oMi[i].rotation), "oMi rotation of joint '" + n + "'");
    FUZZ_CHECK(d.v[i].linear.allFinite() && d.v[i].angular.allFinite(), "v of joint '" + n + "'");
    FUZZ_CHECK(d.a[i].linear.allFinite() && d.a[i].angular.allFinite(), "a of joint '" + n + "'");
  }
  for (int f = 0; f < m.nframes(); ++f) FUZZ_CHECK(finite(d.oMf[f]), "oMf of frame '" + m.frames[f].name + "'");
  FUZZ_CHECK(d.J.allFinite(), "joint Jacobians");
  FUZZ_CHECK(max_abs(d.J - J_from_fk) <= 1e-12 * L, "compute_joint_jacobians(q) differs from forward_kinematics + compute_joint_jacobians");
  // Centre of mass: masses are finite and may be huge; the quantities are mass-weighted averages
  // (ratios), finite whenever the total is.
  double total = 0;
  for (const Inertia& I : m.inertias) total += I.mass;
  if (std::isfinite(total) && total * L < 1e300) {
    FUZZ_CHECK(com.allFinite() && d.vcom.allFinite() && Jcom.allFinite(), "centre of mass, mass " + str(total));
  }

  // Time variation: dJ against central differences of J along v (q +- h v through integrate).
  compute_joint_jacobians_time_variation(m, d, q, v);
  FUZZ_CHECK(d.dJ.allFinite() && d.J.allFinite(), "dJ");
  const bool fd = L <= kFdScale * (m.njoints() + 1) && nv <= kFdMaxDofs;
  const double h = 1e-6;
  if (fd) {
    const Matrix6X dJ = d.dJ;
    const VectorX qp = integrate(m, q, h * v), qm = integrate(m, q, -h * v);
    compute_joint_jacobians(m, d, qp);
    const Matrix6X Jp = d.J;
    compute_joint_jacobians(m, d, qm);
    const Matrix6X fdJ = (Jp - d.J) / (2 * h);
    FUZZ_CHECK(max_abs(fdJ - dJ) <= 1e-4 * L, "dJ differs from finite differences by " + str(max_abs(fdJ - dJ)));
    compute_joint_jacobians_time_variation(m, d, q, v);
  }

  // Frames: Jacobians in the three conventions, their time variation, and the one-frame path.
  MatrixX Jf(6, nv), Jc(6, nv), dJf(6, nv);
  const int nf = m.nframes();
  const int stride = nf <= kMaxFramesChecked ? 1 : nf / kMaxFramesChecked + 1;
  Data d2(m);
  for (int f = nf - 1; f >= 0; f -= stride) {
    const std::string& n = m.frames[f].name;
    for (ReferenceFrame rf : {ReferenceFrame::World, ReferenceFrame::Local, ReferenceFrame::LocalWorldAligned}) {
      frame_jacobian(m, d, f, rf, Jf);
      FUZZ_CHECK(Jf.allFinite(), "frame Jacobian of '" + n + "'");
      compute_frame_jacobian(m, d2, q, f, rf, Jc);
      FUZZ_CHECK(max_abs(Jf - Jc) <= 1e-12 * L, "compute_frame_jacobian differs from frame_jacobian for '" + n + "' by " +
                                                    str(max_abs(Jf - Jc)));
      frame_jacobian_time_variation(m, d, f, rf, dJf);
      FUZZ_CHECK(dJf.allFinite(), "frame Jacobian time variation of '" + n + "'");
      const Motion fv = frame_velocity(m, d, f, rf), fa = frame_acceleration(m, d, f, rf);
      const Motion ca = frame_classical_acceleration(m, d, f, rf);
      FUZZ_CHECK(fv.vector().allFinite() && fa.vector().allFinite() && ca.vector().allFinite(), "frame velocity of '" + n + "'");
      // the frame velocity is J v in every convention
      FUZZ_CHECK((Jf * v - fv.vector()).cwiseAbs().maxCoeff() <= 1e-9 * L * (nv + 1),
                 "frame_velocity differs from J v for '" + n + "'");
    }
  }

  // Frame Jacobian (LOCAL_WORLD_ALIGNED) of the last frame against central differences of its pose.
  if (fd && nf > 1) {
    const int f = nf - 1;
    frame_jacobian(m, d, f, ReferenceFrame::LocalWorldAligned, Jf);
    const SE3 M0 = d.oMf[f];
    VectorX e = VectorX::Zero(nv);
    for (int k = 0; k < nv; ++k) {
      e.setZero();
      e[k] = h;
      forward_kinematics(m, d2, integrate(m, q, e));
      const SE3 Mp = update_frame_placement(m, d2, f);
      forward_kinematics(m, d2, integrate(m, q, -e));
      const SE3 Mm = update_frame_placement(m, d2, f);
      const Vector3 lin = (Mp.translation - Mm.translation) / (2 * h);
      const Matrix3 W = (Mp.rotation - Mm.rotation) / (2 * h) * M0.rotation.transpose();
      const Vector3 ang = vee(0.5 * (W - W.transpose()));
      const double err = std::max((lin - Jf.col(k).head<3>()).cwiseAbs().maxCoeff(),
                                  (ang - Jf.col(k).tail<3>()).cwiseAbs().maxCoeff());
      FUZZ_CHECK(err <= 1e-4 * L, "frame Jacobian column " + std::to_string(k) + " of '" + m.frames[f].name +
                                      "' differs from finite differences by " + str(err));
    }
  }
}

void check_kinematics(const Model& m, const std::string& xml, bool input_overflows) {
  Data d(m);
  FUZZ_CHECK(static_cast<int>(d.oMi.size()) == m.njoints() && static_cast<int>(d.oMf.size()) == m.nframes());
  FUZZ_CHECK(d.J.cols() == m.nv);

  VectorX q = neutral(m);
  FUZZ_CHECK(q.size() == m.nq && q.allFinite() && is_normalized(m, q));
  // seeds from the document, so that a run is reproducible
  std::uint64_t rng = 0x5157u ^ std::hash<std::string>{}(xml);
  check_kinematics_at(m, d, q, rng);

  for (int trial = 0; trial < 2; ++trial) {
    std::uint64_t seed = splitmix64(rng);
    q = random_configuration(m, seed);
    if (!q.allFinite()) {
      // finite limits (the loader guarantees them) must give a finite configuration
      int k = 0;
      while (k < q.size() && std::isfinite(q[k])) ++k;
      overflow_or_finding(input_overflows, "random_configuration is not finite",
                          "q[" + std::to_string(k) + "] = " + str(q[k]) + " with limits [" +
                              str(m.lower_position_limit[k]) + ", " + str(m.upper_position_limit[k]) + "]");
      return;
    }
    FUZZ_CHECK(is_normalized(m, q, 1e-9));
    for (int k = 0; k < m.nq; ++k) {
      if (std::isfinite(m.lower_position_limit[k]) && std::isfinite(m.upper_position_limit[k]))
        FUZZ_CHECK(q[k] >= m.lower_position_limit[k] && q[k] <= m.upper_position_limit[k],
                   "random q[" + std::to_string(k) + "] = " + str(q[k]) + " outside its limits");
    }
    apply_mimic(m, q);  // may overflow for huge multipliers: the checks below look at |q| first
    if (!q.allFinite()) continue;
    check_kinematics_at(m, d, q, rng);
  }
}

void run(const std::string& xml) {
  const double biggest = largest_number_in(xml);
  const bool input_overflows = !(biggest < kTame);

  Model m0, m_ff, m_strict;
  bool ok0 = false, ok_ff = false, ok_strict = false;
  std::string err0, err_ff;
  try {
    m0 = load_urdf_string(xml, {}, "fuzz.urdf");
    ok0 = true;
  } catch (const Error& e) {
    err0 = e.what();
  }
  try {
    m_ff = load_urdf_string(xml, {.free_flyer = true}, "fuzz.urdf");
    ok_ff = true;
  } catch (const Error& e) {
    err_ff = e.what();
  }
  try {
    m_strict = load_urdf_string(xml, {.strict = true}, "fuzz.urdf");
    ok_strict = true;
  } catch (const Error&) {
  }

  FUZZ_CHECK(ok0 == ok_ff, ok0 ? "free_flyer load failed: " + err_ff : "only the free_flyer load succeeded: " + err0);
  FUZZ_CHECK(!ok_strict || ok0, "strict load succeeded where the default one failed: " + err0);
  if (!ok0) return;
  FUZZ_CHECK(ok_strict == m0.warnings.empty(), ok_strict ? "strict load accepted a model with warnings: " + m0.warnings[0]
                                                        : "strict load rejected a model without warnings");

  FUZZ_CHECK(m_ff.njoints() == m0.njoints() + 1 && m_ff.nq == m0.nq + 7 && m_ff.nv == m0.nv + 6);
  FUZZ_CHECK(m_ff.nframes() == m0.nframes() + 1 && m_ff.joints[1].type == JointType::FreeFlyer);
  FUZZ_CHECK(m_ff.geometries.size() == m0.geometries.size() && m_ff.mimics.size() == m0.mimics.size());
  if (ok_strict) FUZZ_CHECK(m_strict.nq == m0.nq && m_strict.nframes() == m0.nframes());

  for (const Model* m : {&m0, &m_ff}) {
    check_structure(*m);
    check_model_numbers(*m, input_overflows);
    check_kinematics(*m, xml, input_overflows);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  try {
    run(xml);
  } catch (const Error& e) {
    // A loaded model must be usable: an Error after loading (Data, kinematics) is a finding.
    finding("sinew::Error after the model loaded", e.what());
  } catch (const std::exception& e) {
    finding((std::string("unexpected exception ") + typeid(e).name()).c_str(), e.what());
  } catch (...) {
    finding("unexpected exception of a non-std type");
  }
  return 0;
}
