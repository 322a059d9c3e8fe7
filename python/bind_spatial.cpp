// SPDX-License-Identifier: BSD-3-Clause
// Python bindings of the spatial layer: SE3, Inertia, SO(3)/SE(3) exp, log and Jacobians.
#include "bindings.hpp"
#include "sinew/spatial/inertia.hpp"
#include "sinew/spatial/se3_lie.hpp"
#include "sinew/spatial/so3.hpp"

namespace sinew::python {

void bind_spatial(py::module_& m) {
  py::class_<SE3>(m, "SE3", "Rigid transform aMb = (rotation, translation): x_a = R x_b + p")
      .def(py::init<>())
      .def(py::init<const Matrix3&, const Vector3&>(), py::arg("rotation"), py::arg("translation"))
      .def(py::init([](const Matrix4& H) { return SE3(H); }), py::arg("homogeneous"))
      .def_readwrite("rotation", &SE3::rotation)
      .def_readwrite("translation", &SE3::translation)
      .def("homogeneous", &SE3::homogeneous)
      .def("inverse", &SE3::inverse)
      .def("action_matrix", &SE3::action_matrix, "6x6 adjoint acting on [linear; angular] motions")
      .def("dual_action_matrix", &SE3::dual_action_matrix, "6x6 action on [force; moment] wrenches")
      .def("act_point", [](const SE3& M, const Vector3& x) { return M.act(x); })
      .def("act_motion", [](const SE3& M, const Vector6& x) { return M.act(Motion(x)).vector(); })
      .def("act_force", [](const SE3& M, const Vector6& x) { return M.act(Force(x)).vector(); })
      .def("is_approx", &SE3::isApprox, py::arg("other"), py::arg("tol") = 1e-12)
      .def("__mul__", [](const SE3& a, const SE3& b) { return a * b; })
      .def_static("identity", &SE3::Identity)
      .def("__repr__", [](const SE3& M) {
        std::ostringstream os;
        os << "SE3(translation=[" << M.translation.transpose() << "], rotation=[[" << M.rotation.row(0) << "], ["
           << M.rotation.row(1) << "], [" << M.rotation.row(2) << "]])";
        return os.str();
      });

  py::class_<Inertia>(m, "Inertia", "Spatial inertia: mass, centre of mass (lever) and rotational inertia about it")
      .def(py::init<double, const Vector3&, const Matrix3&>(), py::arg("mass"), py::arg("lever"), py::arg("inertia"))
      .def_readwrite("mass", &Inertia::mass)
      .def_readwrite("lever", &Inertia::lever)
      .def_readwrite("inertia", &Inertia::inertia)
      .def("matrix", &Inertia::matrix)
      .def("transformed", &Inertia::transformed)
      .def("__add__", [](const Inertia& a, const Inertia& b) { return a + b; });

  m.def("hat", &hat);
  m.def("vee", &vee);
  m.def("exp3", &exp3, "rotation matrix of a rotation vector");
  m.def("log3", py::overload_cast<const Matrix3&>(&log3), "rotation vector of R, angle in [0, pi]");
  m.def("Jr3", &Jr3);
  m.def("Jr3_inv", &Jr3_inv);
  m.def("Jl3", &Jl3);
  m.def("Jl3_inv", &Jl3_inv);
  m.def("Jexp3", &Jexp3);
  m.def("Jlog3", &Jlog3);
  m.def("exp6", [](const Vector6& xi) { return exp6(Motion(xi)); }, "SE3 of a twist [v; w]");
  m.def("log6", [](const SE3& M) { return log6(M).vector(); }, "twist [v; w] of an SE3");
  m.def("Jr6", [](const Vector6& xi) { return Jr6(Motion(xi)); });
  m.def("Jr6_inv", [](const Vector6& xi) { return Jr6_inv(Motion(xi)); });
  m.def("Jl6", [](const Vector6& xi) { return Jl6(Motion(xi)); });
  m.def("Jl6_inv", [](const Vector6& xi) { return Jl6_inv(Motion(xi)); });
  m.def("Jexp6", [](const Vector6& xi) { return Jexp6(Motion(xi)); });
  m.def("Jlog6", &Jlog6);
  m.def("interpolate_se3", py::overload_cast<const SE3&, const SE3&, double>(&interpolate));
  m.def("interpolate_so3", py::overload_cast<const Matrix3&, const Matrix3&, double>(&interpolate));
  m.def("quaternion_from_matrix", [](const Matrix3& R) { return to_xyzw(quaternion_from_matrix(R)); },
        "unit quaternion (x, y, z, w) of a rotation matrix, w >= 0");
  m.def("matrix_from_quaternion", [](const Vector4& xyzw) { return matrix_from_quaternion(from_xyzw(xyzw)); },
        "rotation matrix of a quaternion given as (x, y, z, w)");
  m.def("xyzw_to_wxyz", [](const Vector4& q) { return to_wxyz(from_xyzw(q)); });
  m.def("wxyz_to_xyzw", [](const Vector4& q) { return to_xyzw(from_wxyz(q)); });
}

}  // namespace sinew::python
