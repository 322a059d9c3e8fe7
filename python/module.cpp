// SPDX-License-Identifier: BSD-3-Clause
// The `sinew` Python module: errors become Python exceptions with the same message.
#include <cstdint>

#include "bindings.hpp"
#include "sinew/error.hpp"

namespace sinew::python {

void bind_rt(pybind11::module_& m);  // python/bind_rt.cpp: sinew.rt and sinew.fieldbus
void bind_control(pybind11::module_& m);  // python/bind_control.cpp: sinew.control
void bind_demo(pybind11::module_& m);  // python/bind_demo.cpp: sinew.demo
void bind_contact(pybind11::module_& m);  // python/bind_contact.cpp: sinew.contact (collision, friction cones)
void bind_contact_solvers(pybind11::module_& m);  // python/bind_contact_solvers.cpp: sinew.contact (softness, LCP solvers)
void bind_report(pybind11::module_& m);  // python/bind_report.cpp: sinew.report
void bind_sim(pybind11::module_& m);  // python/bind_sim.cpp: sinew.sim
void bind_wbc(pybind11::module_& m);  // python/bind_wbc.cpp: sinew.wbc
void bind_locomotion(pybind11::module_& m);  // python/bind_locomotion.cpp: sinew.locomotion
void bind_hop(pybind11::module_& m);  // python/bind_hop.cpp: sinew.locomotion (the Raibert hopper)
void bind_quadruped(pybind11::module_& m);  // python/bind_quadruped.cpp, bind_trot.cpp: sinew.locomotion (quadruped, trot)

int frame_index(const Model& m, const FrameArg& f) {
  if (const auto* s = std::get_if<std::string>(&f)) return m.frame_id(*s);
  const int i = std::get<int>(f);
  if (i < 0 || i >= m.nframes()) throw ArgumentError("frame index " + std::to_string(i) + " out of range [0, " + std::to_string(m.nframes()) + ")");
  return i;
}

int joint_index(const Model& m, const FrameArg& j) {
  if (const auto* s = std::get_if<std::string>(&j)) return m.joint_id(*s);
  const int i = std::get<int>(j);
  if (i < 0 || i >= m.njoints()) throw ArgumentError("joint index " + std::to_string(i) + " out of range [0, " + std::to_string(m.njoints()) + ")");
  return i;
}

void check_data(const Model& m, const Data& d) {
  if (static_cast<int>(d.oMi.size()) != m.njoints() || d.J.cols() != m.nv)
    throw ArgumentError("this Data was not made for model '" + m.name + "'");
}

}  // namespace sinew::python

PYBIND11_MODULE(sinew, m) {
  namespace py = pybind11;
  m.doc() = "sinew: kinematics and dynamics of robots. Quaternions are (x, y, z, w); spatial vectors [linear; angular].";
  static py::exception<sinew::Error> error(m, "Error", PyExc_RuntimeError);
  static py::exception<sinew::ModelError> model_error(m, "ModelError", error.ptr());
  static py::exception<sinew::ArgumentError> argument_error(m, "ArgumentError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const sinew::ModelError& e) {
      model_error(e.what());
    } catch (const sinew::ArgumentError& e) {
      argument_error(e.what());
    } catch (const sinew::Error& e) {
      error(e.what());
    }
  });
  sinew::python::bind_spatial(m);
  sinew::python::bind_model(m);
  sinew::python::bind_kinematics(m);
  sinew::python::bind_dynamics(m);
  sinew::python::bind_ik(m);
  sinew::python::bind_qp(m);
  sinew::python::bind_rt(m);
  sinew::python::bind_control(m);
  sinew::python::bind_demo(m);
  sinew::python::bind_contact(m);
  sinew::python::bind_contact_solvers(m);
  sinew::python::bind_report(m);
  sinew::python::bind_sim(m);
  sinew::python::bind_wbc(m);
  sinew::python::bind_locomotion(m);
  sinew::python::bind_hop(m);
  sinew::python::bind_quadruped(m);
  m.def("_buffer_address", [](sinew::python::VecIn x) { return reinterpret_cast<std::uintptr_t>(x.data()); },
        py::arg("x"),
        "Address of the memory a binding reads a vector argument from: the array's own buffer when it is "
        "contiguous float64 (no copy), a converted copy otherwise.");
}
