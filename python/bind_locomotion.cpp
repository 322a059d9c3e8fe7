// SPDX-License-Identifier: BSD-3-Clause
// sinew.locomotion: ZMP and support polygons (include/sinew/locomotion/zmp.hpp).
#include "bindings.hpp"
#include "sinew/error.hpp"
#include "sinew/locomotion/zmp.hpp"

namespace sinew::python {

namespace {
void check_size(ConstVectorRef x, int n, const char* name) {
  if (x.size() != n) throw ArgumentError(std::string(name) + " must have " + std::to_string(n) + " entries, not " + std::to_string(x.size()));
}
}  // namespace

void bind_locomotion(py::module_& m) {
  using namespace locomotion;
  py::module_ l = m.def_submodule("locomotion", "locomotion: ZMP, support polygons, preview control, DCM, footsteps");
  l.def(
      "multibody_zmp",
      [](const Model& model, ConstVectorRef q, ConstVectorRef v, ConstVectorRef a, double z0) -> py::object {
        check_size(q, model.nq, "q"), check_size(v, model.nv, "v"), check_size(a, model.nv, "a");
        Data d(model);
        Vector3 p;
        if (!multibody_zmp(model, d, q, v, a, z0, p)) return py::none();
        return py::cast(p);
      },
      py::arg("model"), py::arg("q"), py::arg("v"), py::arg("a"), py::arg("z0") = 0.0,
      "The exact ZMP on the plane z = z0 of the motion (q, v, a) from the centroidal momentum rate; None when the "
      "vertical contact force it needs is below 1 N (the robot is not supported).");
  l.def(
      "zmp_from_contact_forces",
      [](const std::vector<Vector3>& points, const std::vector<Vector3>& forces, double z0) -> py::object {
        if (points.size() != forces.size())
          throw ArgumentError("forces: " + std::to_string(forces.size()) + " forces for " + std::to_string(points.size()) + " points");
        Vector3 p;
        if (!zmp_from_contact_forces(points.data(), forces.data(), static_cast<int>(points.size()), z0, p)) return py::none();
        return py::cast(p);
      },
      py::arg("points"), py::arg("forces"), py::arg("z0") = 0.0,
      "ZMP on z = z0 of world forces applied at world points (the simulator's contacts); None below 1 N of vertical force.");
  py::class_<SupportPolygon>(l, "SupportPolygon", "A convex polygon in the x-y plane (the support polygon of a stance).")
      .def(py::init<>())
      .def(
          "set_hull",
          [](SupportPolygon& s, const std::vector<Eigen::Vector2d>& pts) {
            if (!s.set_hull(pts.data(), static_cast<int>(pts.size())))
              throw ArgumentError("points: at most " + std::to_string(SupportPolygon::kMaxPoints) + " points, not " + std::to_string(pts.size()));
          },
          py::arg("points"), "Sets the polygon to the convex hull of the points.")
      .def(
          "add_sole",
          [](SupportPolygon& s, const SE3& M, double hx, double hy) {
            if (!(hx > 0) || !(hy > 0)) throw ArgumentError("half_x, half_y must be > 0");
            if (!s.add_sole(M, hx, hy)) throw ArgumentError("the polygon holds at most 64 points");
            s.hull();
          },
          py::arg("placement"), py::arg("half_x"), py::arg("half_y"),
          "Adds the four corners of a rectangular sole at this placement and updates the hull.")
      .def_property_readonly("vertices",
                             [](const SupportPolygon& s) {
                               std::vector<Eigen::Vector2d> v;
                               for (int i = 0; i < s.size(); ++i) v.push_back(s.vertex(i));
                               return v;
                             },
                             "The vertices, counter-clockwise.")
      .def("margin", &SupportPolygon::margin, py::arg("point"),
           "Signed distance from the point to the boundary: positive inside, negative outside.")
      .def("project", &SupportPolygon::project, py::arg("point"), "The point of the polygon closest to this one.")
      .def("area", &SupportPolygon::area, "The polygon's area (m^2).");
}

}  // namespace sinew::python
