// SPDX-License-Identifier: BSD-3-Clause
// Python bindings of the kinematics layer. Functions check sizes and raise ValueError (ArgumentError).
#include "bindings.hpp"
#include "sinew/error.hpp"
#include "sinew/kinematics/analysis.hpp"
#include "sinew/kinematics/center_of_mass.hpp"
#include "sinew/kinematics/forward.hpp"
#include "sinew/kinematics/jacobian.hpp"

namespace sinew::python {

namespace {
void check(const Model& m, const Data& d) { check_data(m, d); }
const MatrixX& task_jacobian(const MatrixX& J) {
  if (J.rows() < 1 || J.rows() > 6) throw ArgumentError("a task Jacobian has 1 to 6 rows, this one has " + std::to_string(J.rows()));
  return J;
}
void check_q(const Model& m, const Data& d, VecIn q) {
  check(m, d);
  m.check_q(q.size());
}
}  // namespace

void bind_kinematics(py::module_& m) {
  py::enum_<ReferenceFrame>(m, "ReferenceFrame")
      .value("WORLD", ReferenceFrame::World, "spatial velocity in the world frame, at the world origin")
      .value("LOCAL", ReferenceFrame::Local, "velocity of the frame origin in the frame's axes")
      .value("LOCAL_WORLD_ALIGNED", ReferenceFrame::LocalWorldAligned, "velocity of the frame origin in world axes");

  m.def(
      "forward_kinematics",
      [](const Model& mm, Data& d, VecIn q, std::optional<VectorX> v, std::optional<VectorX> a) {
        check_q(mm, d, q);
        if (a && !v) throw ArgumentError("forward_kinematics: a needs v");
        if (v) mm.check_v(v->size(), "v");
        if (a) mm.check_v(a->size(), "a");
        if (a) forward_kinematics(mm, d, q, *v, *a);
        else if (v) forward_kinematics(mm, d, q, *v);
        else forward_kinematics(mm, d, q);
      },
      py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v") = py::none(), py::arg("a") = py::none());
  m.def("update_frame_placements", [](const Model& mm, Data& d) {
    check(mm, d);
    update_frame_placements(mm, d);
  });
  m.def("frame_placement", [](const Model& mm, Data& d, const FrameArg& f) {
    check(mm, d);
    return update_frame_placement(mm, d, frame_index(mm, f));
  }, "placement of a frame from the last forward_kinematics");
  m.def("frame_velocity", [](const Model& mm, const Data& d, const FrameArg& f, ReferenceFrame rf) {
    check(mm, d);
    return frame_velocity(mm, d, frame_index(mm, f), rf).vector();
  }, py::arg("model"), py::arg("data"), py::arg("frame"), py::arg("reference_frame") = ReferenceFrame::Local);
  m.def("frame_acceleration", [](const Model& mm, const Data& d, const FrameArg& f, ReferenceFrame rf) {
    check(mm, d);
    return frame_acceleration(mm, d, frame_index(mm, f), rf).vector();
  }, py::arg("model"), py::arg("data"), py::arg("frame"), py::arg("reference_frame") = ReferenceFrame::Local);
  m.def("frame_classical_acceleration", [](const Model& mm, const Data& d, const FrameArg& f, ReferenceFrame rf) {
    check(mm, d);
    return frame_classical_acceleration(mm, d, frame_index(mm, f), rf).vector();
  }, py::arg("model"), py::arg("data"), py::arg("frame"), py::arg("reference_frame") = ReferenceFrame::Local);

  m.def("compute_joint_jacobians", [](const Model& mm, Data& d, VecIn q) {
    check_q(mm, d, q);
    compute_joint_jacobians(mm, d, q);
    return d.J;
  }, "forward kinematics and WORLD joint Jacobians (6 x nv), also left in data.J");
  m.def("compute_joint_jacobians_time_variation", [](const Model& mm, Data& d, VecIn q, VecIn v) {
    check_q(mm, d, q);
    mm.check_v(v.size());
    compute_joint_jacobians_time_variation(mm, d, q, v);
    return d.dJ;
  });
  m.def("frame_jacobian", [](const Model& mm, const Data& d, const FrameArg& f, ReferenceFrame rf) {
    check(mm, d);
    MatrixX J(6, mm.nv);
    frame_jacobian(mm, d, frame_index(mm, f), rf, J);
    return J;
  }, py::arg("model"), py::arg("data"), py::arg("frame"), py::arg("reference_frame") = ReferenceFrame::Local,
     "Jacobian of a frame from data.J (call compute_joint_jacobians first)");
  m.def("joint_jacobian", [](const Model& mm, const Data& d, const FrameArg& j, ReferenceFrame rf) {
    check(mm, d);
    MatrixX J(6, mm.nv);
    joint_jacobian(mm, d, joint_index(mm, j), rf, J);
    return J;
  }, py::arg("model"), py::arg("data"), py::arg("joint"), py::arg("reference_frame") = ReferenceFrame::Local);
  m.def("frame_jacobian_time_variation", [](const Model& mm, const Data& d, const FrameArg& f, ReferenceFrame rf) {
    check(mm, d);
    MatrixX dJ(6, mm.nv);
    frame_jacobian_time_variation(mm, d, frame_index(mm, f), rf, dJ);
    return dJ;
  }, py::arg("model"), py::arg("data"), py::arg("frame"), py::arg("reference_frame") = ReferenceFrame::Local);
  m.def("compute_frame_jacobian", [](const Model& mm, Data& d, VecIn q, const FrameArg& f, ReferenceFrame rf) {
    check_q(mm, d, q);
    MatrixX J(6, mm.nv);
    compute_frame_jacobian(mm, d, q, frame_index(mm, f), rf, J);
    return J;
  }, py::arg("model"), py::arg("data"), py::arg("q"), py::arg("frame"), py::arg("reference_frame") = ReferenceFrame::Local);

  m.def("center_of_mass", [](const Model& mm, Data& d, VecIn q, std::optional<VectorX> v) {
    check_q(mm, d, q);
    if (v) {
      mm.check_v(v->size());
      return Vector3(center_of_mass(mm, d, q, *v));
    }
    return Vector3(center_of_mass(mm, d, q));
  }, py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v") = py::none(),
     "centre of mass of all bodies; with v, data.vcom holds its velocity");
  m.def("jacobian_center_of_mass", [](const Model& mm, Data& d, VecIn q) {
    check_q(mm, d, q);
    return Matrix3X(jacobian_center_of_mass(mm, d, q));
  });

  m.def("manipulability", [](const MatrixX& J) { return manipulability(task_jacobian(J)); }, "sqrt(det(J J^T))");
  m.def("condition_number", [](const MatrixX& J) { return condition_number(task_jacobian(J)); });
  m.def("manipulability_ellipsoid", [](const MatrixX& J) {
    task_jacobian(J);
    const Ellipsoid e = manipulability_ellipsoid(J);
    return py::make_tuple(MatrixX(e.axes.topLeftCorner(e.dim, e.dim)), VectorX(e.lengths.head(e.dim)));
  }, "(axes as columns, semi-axis lengths), descending");
  m.def("classify_singularity", [](const Model& mm, const Data& d, const FrameArg& f, double tol) {
    check(mm, d);
    const SingularityReport r = classify_singularity(mm, d, frame_index(mm, f), tol);
    py::dict out;
    out["type"] = singularity_type_name(r.type);
    out["sigma_min"] = r.sigma_min;
    out["sigma_max"] = r.sigma_max;
    out["manipulability"] = r.manipulability;
    out["joints"] = py::make_tuple(r.joint_a >= 0 ? py::object(py::str(mm.joints[r.joint_a].name)) : py::none(),
                                   r.joint_b >= 0 ? py::object(py::str(mm.joints[r.joint_b].name)) : py::none());
    out["lost_direction"] = r.lost_direction;
    return out;
  }, py::arg("model"), py::arg("data"), py::arg("frame"), py::arg("tol") = 1e-3,
     "after compute_joint_jacobians: regular, aligned_axes, boundary or internal");
  m.def("singularity_report_along", [](const Model& mm, const FrameArg& frame, VecIn q0, VecIn q1,
                                       int steps, double tol) {
    py::list out;
    for (const PathPoint& p : singularity_report_along(mm, frame_index(mm, frame), q0, q1, steps, tol)) {
      py::dict d;
      d["s"] = p.s;
      d["type"] = singularity_type_name(p.report.type);
      d["manipulability"] = p.report.manipulability;
      d["condition_number"] = p.condition_number;
      d["sigma_min"] = p.report.sigma_min;
      d["sigma_max"] = p.report.sigma_max;
      d["lost_direction"] = Vector6(p.report.lost_direction);
      out.append(d);
    }
    return out;
  }, py::arg("model"), py::arg("frame"), py::arg("q0"), py::arg("q1"), py::arg("steps") = 20, py::arg("tol") = 1e-3,
     "analysis at steps + 1 points of interpolate(q0, q1, s): list of dicts");
}

}  // namespace sinew::python
