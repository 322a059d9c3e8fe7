// SPDX-License-Identifier: BSD-3-Clause
// Python bindings of the report layer (sinew.report): the HTML report (plots from numpy arrays,
// phases, summary) and the 3-D replay (bodies, shapes, poses as (nbodies, 7) arrays of
// x y z qx qy qz qw), and the sample run. Bad input raises ValueError (sinew::ArgumentError).
#include <pybind11/numpy.h>

#include "bindings.hpp"
#include "sinew/error.hpp"
#include "tools/report_example.hpp"
#include "sinew/report/replay.hpp"
#include "sinew/report/report.hpp"

namespace sinew::python {

namespace {
using namespace sinew::report;
using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

// The poses of one frame: (nbodies, 7) or flat 7 nbodies values.
VectorX flat_poses(const Array& a) {
  if (a.ndim() > 2 || (a.ndim() == 2 && a.shape(1) != 7))
    throw ArgumentError("replay: poses must have shape (nbodies, 7) or (7 nbodies,)");
  return Eigen::Map<const VectorX>(a.data(), a.size());
}
}  // namespace

void bind_report(py::module_& m) {
  py::module_ r = m.def_submodule("report", "self-contained HTML report (plots, phases, summary) and 3-D replay pages");
  py::class_<Report>(r, "Report", "Plots over time with phase bands and a summary table, as one offline HTML page")
      .def(py::init<std::string>(), py::arg("title"))
      .def(
          "add_plot",
          [](Report& self, std::string title, std::string y_unit, std::vector<std::string> names, const std::vector<double>& t,
             const MatrixX& values) { self.add_plot(std::move(title), std::move(y_unit), std::move(names), t, values); },
          py::arg("title"), py::arg("y_unit"), py::arg("names"), py::arg("t"), py::arg("values"),
          "values: (len(t), len(names)) array, one column per series (1-D for one series)")
      .def("add_phase", &Report::add_phase, py::arg("name"), py::arg("t_start"), py::arg("t_end"))
      .def("add_summary", py::overload_cast<std::string, std::string>(&Report::add_summary), py::arg("key"), py::arg("value"))
      .def("add_summary", py::overload_cast<std::string, double, std::string_view>(&Report::add_summary), py::arg("key"),
           py::arg("value"), py::arg("unit") = "")
      .def("html", &Report::html)
      .def("write", &Report::write, py::arg("path"));

  py::class_<Shape> shape(r, "Shape", "A primitive shape fixed to a body (or to the world: body -1)");
  py::enum_<Shape::Type>(shape, "Type")
      .value("BOX", Shape::Type::Box)
      .value("SPHERE", Shape::Type::Sphere)
      .value("CYLINDER", Shape::Type::Cylinder)
      .value("CAPSULE", Shape::Type::Capsule)
      .value("PLANE", Shape::Type::Plane);
  shape.def_readwrite("type", &Shape::type)
      .def_readwrite("size", &Shape::size)
      .def_readwrite("body", &Shape::body)
      .def_readwrite("placement", &Shape::placement)
      .def_readwrite("color", &Shape::color)
      .def_readwrite("opacity", &Shape::opacity)
      .def_static("box", &Shape::box, py::arg("half_extents"), py::arg("body") = -1, py::arg("placement") = SE3(),
                  py::arg("color") = "#9aa5b1")
      .def_static("sphere", &Shape::sphere, py::arg("radius"), py::arg("body") = -1, py::arg("placement") = SE3(),
                  py::arg("color") = "#9aa5b1")
      .def_static("cylinder", &Shape::cylinder, py::arg("radius"), py::arg("length"), py::arg("body") = -1,
                  py::arg("placement") = SE3(), py::arg("color") = "#9aa5b1")
      .def_static("capsule", &Shape::capsule, py::arg("radius"), py::arg("length"), py::arg("body") = -1,
                  py::arg("placement") = SE3(), py::arg("color") = "#9aa5b1")
      .def_static("plane", &Shape::plane, py::arg("half_x"), py::arg("half_y"), py::arg("body") = -1,
                  py::arg("placement") = SE3(), py::arg("color") = "#9aa5b1");

  py::class_<Replay>(r, "Replay", "Bodies, shapes and recorded poses, as one offline three.js page")
      .def(py::init<std::string, double>(), py::arg("title"), py::arg("max_rate") = 60.0)
      .def("add_body", &Replay::add_body, py::arg("name"))
      .def("add_shape", &Replay::add_shape, py::arg("shape"))
      .def("add_phase", &Replay::add_phase, py::arg("name"), py::arg("t_start"), py::arg("t_end"))
      .def(
          "add_frame", [](Replay& self, double t, const std::vector<SE3>& poses) { self.add_frame(t, poses); },
          py::arg("t"), py::arg("poses"), "poses: one SE3 per body (data.oMi for the bodies of add_robot)")
      .def(
          "add_frame", [](Replay& self, double t, const Array& poses) { self.add_frame(t, flat_poses(poses)); },
          py::arg("t"), py::arg("poses"), "poses: (nbodies, 7) array of x y z qx qy qz qw")
      .def(
          "add_frames",
          [](Replay& self, const std::vector<double>& t, const Array& poses) {
            const py::ssize_t per = 7 * self.nbodies();
            if (poses.size() != per * static_cast<py::ssize_t>(t.size()))
              throw ArgumentError("replay: poses must have shape (len(t), nbodies, 7)");
            for (std::size_t k = 0; k < t.size(); ++k)
              self.add_frame(t[k], Eigen::Map<const VectorX>(poses.data() + per * static_cast<py::ssize_t>(k), per));
          },
          py::arg("t"), py::arg("poses"), "poses: (len(t), nbodies, 7) array")
      .def_property_readonly("nbodies", &Replay::nbodies)
      .def_property_readonly("nframes", &Replay::nframes)
      .def("html", &Replay::html)
      .def("write", &Replay::write, py::arg("path"));
  r.def(
      "add_robot", [](Replay& replay, const Model& model) { return add_robot(replay, model); }, py::arg("replay"),
      py::arg("model"), "one body per joint (body first + i is joint i, so data.oMi are their poses); returns first");
  r.def(
      "write_example",
      [](const std::string& urdf, const std::string& out, double duration) {
        const ExampleResult e = write_example(urdf, out, duration);
        return py::dict(py::arg("report") = e.report_path, py::arg("replay") = e.replay_path,
                        py::arg("final_joint_error") = e.final_joint_error, py::arg("final_tool_error") = e.final_tool_error,
                        py::arg("peak_torque") = e.peak_torque, py::arg("replay_frames") = e.replay_frames);
      },
      py::arg("urdf"), py::arg("out_dir"), py::arg("duration") = 2.0);
}

}  // namespace sinew::python
