// SPDX-License-Identifier: BSD-3-Clause
// sinew.rt and sinew.fieldbus: latency histograms, the rt-check measurement and the simulated
// EtherCAT bus run. Durations are strings ("1ms", "250us", "10s") or seconds as a float. The
// measurements release the GIL while they run.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <variant>

#include "tools/bus_run.hpp"
#include "tools/rt_check.hpp"

namespace sinew::python {
namespace py = pybind11;

namespace {
using Duration = std::variant<double, std::string>;
rt::Nanos nanos(const Duration& d) {
  if (const auto* s = std::get_if<std::string>(&d)) return rt::parse_duration(*s);
  return rt::parse_duration(std::to_string(std::get<double>(d)) + "s");
}

py::dict percentiles(const rt::Percentiles& p, const char* suffix) {
  py::dict d;
  const std::string s = suffix;
  d[("p50" + s).c_str()] = p.p50;
  d[("p99" + s).c_str()] = p.p99;
  d[("p999" + s).c_str()] = p.p999;
  d[("max" + s).c_str()] = p.max;
  d[("mean" + s).c_str()] = p.mean;
  d["samples"] = p.count;
  return d;
}

py::dict side(const rt::RtCheckSide& s) {
  py::dict d = s.ran ? percentiles(s.latency_us, "_us") : py::dict();
  d["ran"] = s.ran;
  d["note"] = s.note;
  d["overruns"] = s.overruns;
  return d;
}
}  // namespace

void bind_rt(py::module_& root) {
  py::module_ m = root.def_submodule("rt", "real-time loop statistics and the rt-check latency measurement");
  py::class_<rt::Histogram>(m, "Histogram", "fixed-bin histogram of durations in nanoseconds")
      .def(py::init<int, rt::Nanos>(), py::arg("bins") = 20000, py::arg("bin_ns") = 1000)
      .def("record", &rt::Histogram::record, py::arg("ns"))
      .def("quantile", &rt::Histogram::quantile, py::arg("q"), "value in ns below which a fraction q lies")
      .def("percentiles", [](const rt::Histogram& h) { return percentiles(h.percentiles(), "_us"); })
      .def_property_readonly("count", &rt::Histogram::count)
      .def_property_readonly("max", &rt::Histogram::max)
      .def_property_readonly("overflow", &rt::Histogram::overflow);
  m.def("parse_duration", &rt::parse_duration, py::arg("text"), "'1ms' -> 1000000 (ns)");
  m.def("humanoid_budget_1khz", [] {
    py::list l;
    for (const auto& s : rt::humanoid_budget_1khz()) l.append(py::make_tuple(s.name, s.budget_ns));
    return l;
  });
  m.def(
      "rt_check",
      [](const Duration& period, const Duration& duration, int priority, bool load, bool cyclictest, int cpu) {
        rt::RtCheckOptions o{nanos(period), nanos(duration), priority, load, 0.3, cyclictest, cpu};
        rt::RtCheckResult r;
        {
          py::gil_scoped_release release;
          r = rt::run_rt_check(o);
        }
        py::dict d;
        d["sinew"] = side(r.sinew);
        d["cyclictest"] = side(r.cyclictest);
        d["warnings"] = r.warnings;
        d["applied"] = r.applied;
        d["budget_table"] = r.budget_table;
        d["status"] = rt::to_string(r.status);
        return d;
      },
      py::arg("period") = "1ms", py::arg("duration") = "5s", py::arg("priority") = 90, py::arg("load") = false,
      py::arg("cyclictest") = true, py::arg("cpu") = -1,
      "run sinew's loop and cyclictest side by side; wake-up latency percentiles in microseconds");

  py::module_ f = root.def_submodule("fieldbus", "simulated EtherCAT bus of CiA 402 drives");
  f.def(
      "run_bus",
      [](int drives, const Duration& period, const Duration& duration, int priority, const std::string& transport,
         bool busy_poll, bool faults) {
        fieldbus::BusRunOptions o;
        o.drives = drives;
        o.period_ns = nanos(period);
        o.duration_ns = nanos(duration);
        o.priority = priority;
        o.transport = transport;
        o.busy_poll = busy_poll;
        o.faults = faults;
        fieldbus::BusRunResult r;
        {
          py::gil_scoped_release release;
          r = fieldbus::run_bus(o);
        }
        py::dict d;
        d["state"] = r.state;
        d["healthy"] = r.healthy;
        d["transport"] = r.transport;
        d["cycles"] = r.cycles;
        d["wkc_errors"] = r.wkc_errors;
        d["lost_frames"] = r.lost_frames;
        d["faults"] = r.faults;
        d["recoveries"] = r.recoveries;
        d["rtt_us"] = percentiles(r.rtt_us, "");
        d["cpu_us"] = percentiles(r.cpu_us, "");
        d["process_image_bytes"] = r.process_image_bytes;
        d["tracking_error_rad"] = r.tracking_error_rad;
        d["log"] = r.log;
        d["warnings"] = r.warnings;
        return d;
      },
      py::arg("drives") = 20, py::arg("period") = "1ms", py::arg("duration") = "10s", py::arg("priority") = 90,
      py::arg("transport") = "auto", py::arg("busy_poll") = false, py::arg("faults") = false,
      "bring a simulated bus to OP, run a CSP sine on every drive, return the statistics (same fields as `sinew bus --json`)");
}

}  // namespace sinew::python
