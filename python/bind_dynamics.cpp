// SPDX-License-Identifier: BSD-3-Clause
// Python bindings of the dynamics layer. Every function checks sizes (ValueError) and returns
// copies as numpy arrays. External wrenches: an (njoints x 6) array, row i the wrench [f; n] on
// body i in its joint frame (row 0, the world, is ignored), or None.
#include "bindings.hpp"
#include "sinew/dynamics/aba.hpp"
#include "sinew/dynamics/forward_dynamics_derivatives.hpp"
#include "sinew/dynamics/actuators.hpp"
#include "sinew/dynamics/centroidal.hpp"
#include "sinew/dynamics/cholesky.hpp"
#include "sinew/dynamics/contact_dynamics.hpp"
#include "sinew/dynamics/coriolis.hpp"
#include "sinew/dynamics/crba.hpp"
#include "sinew/dynamics/energy.hpp"
#include "sinew/dynamics/rnea.hpp"
#include "sinew/dynamics/rnea_derivatives.hpp"
#include "sinew/error.hpp"

namespace sinew::python {

namespace {
using RowMatrixX6 = Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor>;

void check_qv(const Model& m, const Data& d, VecIn q, const VecIn* v, const char* vname = "v") {
  check_data(m, d);
  m.check_q(q.size());
  if (v) m.check_v(v->size(), vname);
}

std::vector<Force> wrenches(const Model& m, const RowMatrixX6& F) {
  if (F.rows() != m.njoints())
    throw ArgumentError("f_ext must have one row per joint (" + std::to_string(m.njoints()) + " x 6), got " +
                        std::to_string(F.rows()) + " rows");
  std::vector<Force> out(m.njoints());
  for (int i = 0; i < m.njoints(); ++i) out[i] = Force(Vector6(F.row(i).transpose()));
  return out;
}

Vector6 force6(const Force& f) { return f.vector(); }

std::vector<RigidContact> contacts_arg(const Model& m, const std::vector<FrameArg>& frames, const std::string& type) {
  if (type != "point" && type != "frame") throw ArgumentError("contact type must be 'point' or 'frame', got '" + type + "'");
  std::vector<RigidContact> out;
  for (const FrameArg& f : frames)
    out.push_back({frame_index(m, f), type == "point" ? RigidContact::Type::Point : RigidContact::Type::Frame});
  return out;
}

void check_status(ContactDynamicsStatus st) {
  if (st != ContactDynamicsStatus::Ok) throw Error(std::string("contact dynamics: ") + to_string(st));
}
}  // namespace

void bind_dynamics(py::module_& m) {
  m.def(
      "rnea",
      [](const Model& mm, Data& d, VecIn q, VecIn v, VecIn a, std::optional<RowMatrixX6> f_ext) {
        check_qv(mm, d, q, &v);
        mm.check_v(a.size(), "a");
        if (f_ext) return VectorX(rnea(mm, d, q, v, a, wrenches(mm, *f_ext)));
        return VectorX(rnea(mm, d, q, v, a));
      },
      py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v"), py::arg("a"), py::arg("f_ext") = py::none(),
      "inverse dynamics tau = M a + C v + G - sum J^T f_ext (recursive Newton-Euler)");
  m.def("nonlinear_effects", [](const Model& mm, Data& d, VecIn q, VecIn v) {
    check_qv(mm, d, q, &v);
    return VectorX(nonlinear_effects(mm, d, q, v));
  }, py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v"), "h = C(q, v) v + G(q)");
  m.def("generalized_gravity", [](const Model& mm, Data& d, VecIn q) {
    check_qv(mm, d, q, nullptr);
    return VectorX(generalized_gravity(mm, d, q));
  }, py::arg("model"), py::arg("data"), py::arg("q"), "G(q)");
  m.def("static_torque", [](const Model& mm, Data& d, VecIn q, const RowMatrixX6& f_ext) {
    check_qv(mm, d, q, nullptr);
    return VectorX(static_torque(mm, d, q, wrenches(mm, f_ext)));
  }, py::arg("model"), py::arg("data"), py::arg("q"), py::arg("f_ext"), "G(q) - sum J^T f_ext");
  m.def("crba", [](const Model& mm, Data& d, VecIn q) {
    check_qv(mm, d, q, nullptr);
    return MatrixX(crba(mm, d, q));
  }, py::arg("model"), py::arg("data"), py::arg("q"), "mass matrix M(q), full symmetric (composite rigid-body algorithm)");
  m.def("compute_minverse", [](const Model& mm, Data& d, VecIn q) {
    check_qv(mm, d, q, nullptr);
    return MatrixX(compute_minverse(mm, d, q));
  }, py::arg("model"), py::arg("data"), py::arg("q"), "M(q)^-1 from the sparse L^T D L factor");
  auto factor = [](const Model& mm, Data& d, VecIn q, Eigen::Index rows) {
    check_qv(mm, d, q, nullptr);
    if (rows != mm.nv) throw ArgumentError("b must have nv = " + std::to_string(mm.nv) + " rows, got " + std::to_string(rows));
    crba(mm, d, q);
    if (!factorize_mass_matrix(mm, d)) throw Error("mass_matrix_solve: M is not positive definite at this q");
  };
  m.def("mass_matrix_solve", [factor](const Model& mm, Data& d, VecIn q, VecIn b) {
    factor(mm, d, q, b.size());
    VectorX x = b;
    solve_mass_matrix(mm, d, x);
    return x;
  }, py::arg("model"), py::arg("data"), py::arg("q"), py::arg("b"), "M(q)^-1 b (sparse L^T D L factor)");
  m.def("mass_matrix_solve", [factor](const Model& mm, Data& d, VecIn q, const MatrixX& B) {
    factor(mm, d, q, B.rows());
    MatrixX X = B;
    solve_mass_matrix_columns(mm, d, X);
    return X;
  }, py::arg("model"), py::arg("data"), py::arg("q"), py::arg("b"), "M(q)^-1 B, column by column");
  m.def(
      "aba",
      [](const Model& mm, Data& d, VecIn q, VecIn v, VecIn tau, std::optional<RowMatrixX6> f_ext) {
        check_qv(mm, d, q, &v);
        mm.check_v(tau.size(), "tau");
        if (f_ext) return VectorX(aba(mm, d, q, v, tau, wrenches(mm, *f_ext)));
        return VectorX(aba(mm, d, q, v, tau));
      },
      py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v"), py::arg("tau"), py::arg("f_ext") = py::none(),
      "forward dynamics qdd (articulated-body algorithm)");
  m.def("forward_dynamics_crba", [](const Model& mm, Data& d, VecIn q, VecIn v, VecIn tau) {
    check_qv(mm, d, q, &v);
    mm.check_v(tau.size(), "tau");
    if (!forward_dynamics_crba(mm, d, q, v, tau)) throw Error("forward_dynamics_crba: M is not positive definite at this q");
    return VectorX(d.ddq);
  }, py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v"), py::arg("tau"), "qdd = M^-1 (tau - h) by CRBA and L^T D L");
  m.def("coriolis_matrix", [](const Model& mm, Data& d, VecIn q, VecIn v) {
    check_qv(mm, d, q, &v);
    return MatrixX(coriolis_matrix(mm, d, q, v));
  }, py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v"), "C(q, v) with Mdot - 2 C skew-symmetric");
  m.def("mass_matrix_time_derivative", [](const Model& mm, Data& d, VecIn q, VecIn v) {
    check_qv(mm, d, q, &v);
    MatrixX dM(mm.nv, mm.nv);
    mass_matrix_time_derivative(mm, d, q, v, dM);
    return dM;
  }, py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v"), "Mdot(q, v) = C + C^T");
  m.def("kinetic_energy", [](const Model& mm, Data& d, VecIn q, VecIn v) {
    check_qv(mm, d, q, &v);
    return kinetic_energy(mm, d, q, v);
  }, py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v"));
  m.def("potential_energy", [](const Model& mm, Data& d, VecIn q) {
    check_qv(mm, d, q, nullptr);
    return potential_energy(mm, d, q);
  }, py::arg("model"), py::arg("data"), py::arg("q"));
  m.def("centroidal_momentum_matrix", [](const Model& mm, Data& d, VecIn q, VecIn v) {
    check_qv(mm, d, q, &v);
    centroidal_momentum_matrix(mm, d, q, v);
    return py::make_tuple(Matrix6X(d.Ag), force6(d.hg), Matrix6(d.Ig));
  }, py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v"),
     "(A_G, h_G, I_G): centroidal momentum matrix (6 x nv), momentum [linear; angular] about the CoM, locked inertia");
  m.def("centroidal_momentum_time_variation", [](const Model& mm, Data& d, VecIn q, VecIn v) {
    check_qv(mm, d, q, &v);
    return force6(centroidal_momentum_time_variation(mm, d, q, v));
  }, py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v"), "Adot_G v");
  m.def("rnea_derivatives", [](const Model& mm, Data& d, VecIn q, VecIn v, VecIn a) {
    check_qv(mm, d, q, &v);
    mm.check_v(a.size(), "a");
    rnea_derivatives(mm, d, q, v, a);
    return py::make_tuple(MatrixX(d.derivatives->dtau_dq), MatrixX(d.derivatives->dtau_dv), MatrixX(crba(mm, d, q)));
  }, py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v"), py::arg("a"),
     "(dtau/dq, dtau/dv, dtau/da = M), analytic; q-derivatives along integrate(q, eps e_k)");
  m.def("forward_dynamics_derivatives", [](const Model& mm, Data& d, VecIn q, VecIn v, VecIn tau) {
    check_qv(mm, d, q, &v);
    mm.check_v(tau.size(), "tau");
    if (!forward_dynamics_derivatives(mm, d, q, v, tau)) throw Error("forward_dynamics_derivatives: M is not positive definite at this q");
    return py::make_tuple(MatrixX(d.derivatives->ddq_dq), MatrixX(d.derivatives->ddq_dv), MatrixX(d.Minv));
  }, py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v"), py::arg("tau"),
     "(dqdd/dq, dqdd/dv, dqdd/dtau = M^-1) of forward dynamics, analytic (-M^-1 dID; Pinocchio's "
     "computeABADerivatives)");
  m.attr("aba_derivatives") = m.attr("forward_dynamics_derivatives");  // the name Pinocchio users know
  m.def("contact_forward_dynamics",
        [](const Model& mm, Data& d, VecIn q, VecIn v, VecIn tau,
           const std::vector<FrameArg>& frames, const std::string& type, double damping) {
          check_qv(mm, d, q, &v);
          mm.check_v(tau.size(), "tau");
          const auto contacts = contacts_arg(mm, frames, type);
          ContactWorkspace ws(mm, 6 * static_cast<int>(contacts.size()));
          contact_jacobian(mm, d, q, v, contacts, ws);
          check_status(contact_forward_dynamics(mm, d, q, v, tau, ws, damping));
          return py::make_tuple(VectorX(d.ddq), VectorX(ws.f.head(ws.rows)), MatrixX(ws.Jc.topRows(ws.rows)));
        },
        py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v"), py::arg("tau"), py::arg("frames"),
        py::arg("type") = "point", py::arg("damping") = 0.0,
        "(qdd, contact forces, Jc) with the frames held rigidly ('point': 3 rows, 'frame': 6 rows, world axes)");
  m.def("impulse_dynamics",
        [](const Model& mm, Data& d, VecIn q, VecIn v_minus, const std::vector<FrameArg>& frames,
           double restitution, const std::string& type, double damping) {
          check_qv(mm, d, q, &v_minus);
          const auto contacts = contacts_arg(mm, frames, type);
          ContactWorkspace ws(mm, 6 * static_cast<int>(contacts.size()));
          contact_jacobian(mm, d, q, v_minus, contacts, ws);
          VectorX vp(mm.nv);
          check_status(impulse_dynamics(mm, d, q, v_minus, restitution, ws, vp, damping));
          return py::make_tuple(vp, VectorX(ws.f.head(ws.rows)));
        },
        py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v_minus"), py::arg("frames"), py::arg("restitution") = 0.0,
        py::arg("type") = "point", py::arg("damping") = 0.0, "(v_plus, impulses): Jc v_plus = -e Jc v_minus");
  m.def("joint_friction_torque", [](const Model& mm, VecIn v, double smooth_velocity) {
    mm.check_v(v.size());
    VectorX out(mm.nv);
    joint_friction_torque(mm, v, out, smooth_velocity);
    return out;
  }, py::arg("model"), py::arg("v"), py::arg("smooth_velocity") = 0.0,
     "-damping v - friction sign(v) (tanh(v / smooth_velocity) when smooth_velocity > 0)");
  py::class_<FlexibleJoint>(m, "FlexibleJoint",
                            "series-elastic joint: motor (reflected inertia B = N^2 J_m) -> spring K, damper D -> link")
      .def(py::init([](double K, double D, double B) { return FlexibleJoint{K, D, B}; }), py::arg("stiffness"),
           py::arg("damping"), py::arg("motor_inertia"))
      .def_readwrite("stiffness", &FlexibleJoint::stiffness)
      .def_readwrite("damping", &FlexibleJoint::damping)
      .def_readwrite("motor_inertia", &FlexibleJoint::motor_inertia)
      .def("spring_torque", &FlexibleJoint::spring_torque, py::arg("theta"), py::arg("thetad"), py::arg("q"), py::arg("qd"),
           "K (theta - q) + D (thetad - qd): the torque on the link")
      .def("motor_acceleration", &FlexibleJoint::motor_acceleration, py::arg("tau_m"), py::arg("tau_s"));
  m.def("set_armature", &set_armature, py::arg("model"), py::arg("dof"), py::arg("gear_ratio"), py::arg("rotor_inertia"),
        "armature[dof] = gear_ratio^2 rotor_inertia (1-dof joints only); make Data after this");
}

}  // namespace sinew::python
