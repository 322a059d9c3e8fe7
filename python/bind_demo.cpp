// SPDX-License-Identifier: BSD-3-Clause
// sinew.demo: the main job (include/tools/peg_in_hole.hpp) from Python: run the peg-in-hole
// insertion in the simulator, get the verdict, figures and time series, write the pages.
#include "bindings.hpp"
#include "tools/peg_in_hole.hpp"

namespace sinew::python {

namespace {
py::dict result_dict(const demo::PegInHoleResult& r) {
  py::dict d;
  d["success"] = r.success, d["message"] = r.message, d["insertion_depth"] = r.insertion_depth;
  d["peak_force"] = r.peak_force, d["final_force"] = r.final_force, d["tick_us_p50"] = r.tick_us_p50;
  d["tick_us_p99"] = r.tick_us_p99, d["real_time_factor"] = r.real_time_factor, d["sim_time"] = r.sim_time;
  d["true_hole"] = Vector3(r.true_hole);
  py::list phases;
  for (const demo::PhaseRecord& p : r.phases) phases.append(py::make_tuple(p.name, p.t_start, p.t_end));
  d["phases"] = phases;
  d["t"] = r.t, d["q"] = r.q, d["tau"] = r.tau, d["tip"] = r.tip, d["tip_ref"] = r.tip_ref, d["force"] = r.force;
  d["stiffness"] = r.stiffness;
  return d;
}
}  // namespace

void bind_demo(py::module_& m) {
  py::module_ d = m.def_submodule("demo", "the main job: a simulated Panda inserts a peg by touch");
  py::class_<demo::PegInHoleConfig>(d, "PegInHoleConfig", "scene, hole estimate and offset, depth, solver")
      .def(py::init<>())
      .def_readwrite("model_path", &demo::PegInHoleConfig::model_path)
      .def_readwrite("duration", &demo::PegInHoleConfig::duration)
      .def_readwrite("dt", &demo::PegInHoleConfig::dt)
      .def_readwrite("seed", &demo::PegInHoleConfig::seed)
      .def_readwrite("max_offset", &demo::PegInHoleConfig::max_offset)
      .def_readwrite("hole", &demo::PegInHoleConfig::hole)
      .def_readwrite("hole_shift", &demo::PegInHoleConfig::hole_shift)
      .def_readwrite("clearance", &demo::PegInHoleConfig::clearance)
      .def_readwrite("required_depth", &demo::PegInHoleConfig::required_depth)
      .def_readwrite("max_search_radius", &demo::PegInHoleConfig::max_search_radius)
      .def_readwrite("record_every", &demo::PegInHoleConfig::record_every);
  d.def("run_peg_in_hole", [](const demo::PegInHoleConfig& c, const std::string& out) {
        const demo::PegInHoleResult r = demo::run_peg_in_hole(c);
        py::dict res = result_dict(r);
        res["outputs"] = out.empty() ? std::vector<std::string>{} : demo::write_peg_in_hole_outputs(c, r, out);
        return res;
      }, py::arg("config"), py::arg("out") = std::string(),
      "runs the insertion; with out, writes trajectory.csv, report.html and replay.html there");
}

}  // namespace sinew::python
