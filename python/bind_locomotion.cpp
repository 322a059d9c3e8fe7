// SPDX-License-Identifier: BSD-3-Clause
// sinew.locomotion: ZMP and support polygons (include/sinew/locomotion/zmp.hpp), ZMP preview
// control (include/sinew/locomotion/preview_control.hpp) and its acceptance walk
// (tools/zmp_preview.hpp).
#include <optional>

#include "bindings.hpp"
#include "sinew/error.hpp"
#include "sinew/locomotion/preview_control.hpp"
#include "sinew/locomotion/zmp.hpp"
#include "tools/zmp_preview.hpp"

namespace sinew::python {

void bind_dcm(py::module_& l);
void bind_walk(py::module_& l);
void bind_mpc(py::module_& l);  // python/bind_locomotion_mpc.cpp

namespace {
void check_size(ConstVectorRef x, int n, const char* name) {
  if (x.size() != n) throw ArgumentError(std::string(name) + " must have " + std::to_string(n) + " entries, not " + std::to_string(x.size()));
}

using Points = Eigen::Matrix<double, Eigen::Dynamic, 2>;
Points points(const std::vector<Eigen::Vector2d>& v) {
  Points a(static_cast<Eigen::Index>(v.size()), 2);
  for (std::size_t i = 0; i < v.size(); ++i) a.row(static_cast<Eigen::Index>(i)) = v[i].transpose();
  return a;
}

// Q_x from a number (times the identity) or a 3x3 matrix.
Eigen::Matrix3d weight3(const py::object& q) {
  if (py::isinstance<py::float_>(q) || py::isinstance<py::int_>(q)) return q.cast<double>() * Eigen::Matrix3d::Identity();
  try {
    return q.cast<Eigen::Matrix3d>();
  } catch (const py::cast_error&) {
    throw ArgumentError("qx must be a number or a 3x3 matrix");
  }
}

locomotion::PreviewParameters preview_parameters(double dt, double zc, double g, double qe, const py::object& qx, double r,
                                                 double preview_time) {
  locomotion::PreviewParameters p;
  p.dt = dt, p.com_height = zc, p.gravity = g, p.qe = qe, p.qx = weight3(qx), p.r = r, p.preview_time = preview_time;
  return p;
}

py::dict gains_dict(const locomotion::PreviewGains& g) {
  py::dict d;
  d["gi"] = g.gi, d["gx"] = Eigen::Vector3d(g.gx.transpose()), d["gp"] = g.gp;
  return d;
}

void bind_preview(py::module_& l) {
  using namespace locomotion;
  using Opt = std::optional<double>;
  py::class_<PreviewController>(l, "PreviewController",
                                "Kajita's ZMP preview controller of the cart-table model (both horizontal axes): gains from "
                                "the DARE of the integral-action servo, one step per tick given the future ZMP reference.")
      .def(py::init([](double dt, double zc, double g, double qe, const py::object& qx, double r, double preview_time) {
             return PreviewController(preview_parameters(dt, zc, g, qe, qx, r, preview_time));
           }),
           py::kw_only(), py::arg("dt") = 0.005, py::arg("com_height") = 0.814, py::arg("gravity") = 9.81, py::arg("qe") = 1.0,
           py::arg("qx") = 0.0, py::arg("r") = 1e-6, py::arg("preview_time") = 1.6,
           "Period dt (s), CoM height (m), gravity (m/s^2), weights qe (ZMP error), qx (state increment: a number times "
           "the identity, or 3x3), r (jerk increment), preview time (s; N = round(preview_time / dt)). Raises "
           "sinew.ArgumentError naming a bad parameter.")
      .def(
          "set_parameters",
          [](PreviewController& c, Opt dt, Opt zc, Opt g, Opt qe, const py::object& qx, Opt r, Opt preview_time) {
            PreviewParameters p = c.parameters();
            p.dt = dt.value_or(p.dt), p.com_height = zc.value_or(p.com_height), p.gravity = g.value_or(p.gravity);
            p.qe = qe.value_or(p.qe), p.r = r.value_or(p.r), p.preview_time = preview_time.value_or(p.preview_time);
            if (!qx.is_none()) p.qx = weight3(qx);
            c.set_parameters(p);
          },
          py::kw_only(), py::arg("dt") = py::none(), py::arg("com_height") = py::none(), py::arg("gravity") = py::none(),
          py::arg("qe") = py::none(), py::arg("qx") = py::none(), py::arg("r") = py::none(), py::arg("preview_time") = py::none(),
          "Changes the given parameters and recomputes every gain (the state is kept).")
      .def_property_readonly("dt", [](const PreviewController& c) { return c.parameters().dt; }, "period T (s)")
      .def_property_readonly("preview_steps", &PreviewController::preview_steps, "N, the preview window in ticks")
      .def_property_readonly("gi", [](const PreviewController& c) { return c.gains().gi; }, "G_i, the integral gain")
      .def_property_readonly("gx", [](const PreviewController& c) { return Eigen::Vector3d(c.gains().gx.transpose()); },
                             "G_x, the state gain (position, velocity, acceleration)")
      .def_property_readonly("gp", [](const PreviewController& c) { return c.gains().gp; }, "gp[j - 1] = G_p(j), j = 1..N")
      .def_property_readonly("riccati", [](const PreviewController& c) { return c.gains().p; },
                             "P, the 4x4 stabilising solution of the augmented DARE")
      .def_property_readonly("riccati_residual", [](const PreviewController& c) { return c.gains().residual; },
                             "|DARE(P) - P| / |P|")
      .def_property_readonly("spectral_radius", [](const PreviewController& c) { return c.gains().spectral_radius; },
                             "spectral radius of the closed loop At - Bt [G_i G_x]")
      .def("reset", [](PreviewController& c, const Eigen::Vector2d& com) { c.reset(com); }, py::arg("com") = Eigen::Vector2d::Zero(),
           "Starts at rest with the CoM at (x, y), zero integrated error.")
      .def(
          "step",
          [](PreviewController& c, const Points& ref) {
            if (ref.rows() < 1) throw ArgumentError("ref must hold at least p_ref(k) (an (n, 2) array, n >= 1)");
            std::vector<Eigen::Vector2d> w(static_cast<std::size_t>(ref.rows()));
            for (Eigen::Index i = 0; i < ref.rows(); ++i) w[static_cast<std::size_t>(i)] = ref.row(i).transpose();
            return c.step(w.data(), static_cast<int>(w.size()));
          },
          py::arg("ref"),
          "One tick: ref[0] = p_ref(k), ref[j] = p_ref(k + j) as an (n, 2) array (rows past n held at the last one). "
          "Returns the jerk (x, y) and advances the state.")
      .def_property_readonly("com", &PreviewController::com, "CoM position (x, y)")
      .def_property_readonly("com_velocity", &PreviewController::com_velocity, "CoM velocity (x, y)")
      .def_property_readonly("com_acceleration", &PreviewController::com_acceleration, "CoM acceleration (x, y)")
      .def_property_readonly("zmp", &PreviewController::zmp, "the cart-table ZMP of the state (x, y)")
      .def_property_readonly("state", [](const PreviewController& c) { return Eigen::Matrix<double, 3, 2>(c.state()); },
                             "3x2: rows position, velocity, acceleration; columns x, y");
  l.def(
      "walk_zmp_reference",
      [](double dt, int padding, double ssp, double dsp, double stride, double lateral, int steps, double start_hold, double end_hold) {
        WalkParameters w;
        w.ssp = ssp, w.dsp = dsp, w.stride = stride, w.lateral = lateral, w.steps = steps, w.start_hold = start_hold, w.end_hold = end_hold;
        const ZmpReference r = walk_zmp_reference(w, dt, padding);
        py::dict d;
        d["samples"] = points(r.samples), d["ticks"] = r.ticks, d["final_point"] = r.final_point;
        return d;
      },
      py::kw_only(), py::arg("dt") = 0.005, py::arg("padding") = 320, py::arg("ssp") = 1.0, py::arg("dsp") = 0.2,
      py::arg("stride") = 0.3, py::arg("lateral") = 0.1, py::arg("steps") = 5, py::arg("start_hold") = 2.0, py::arg("end_hold") = 2.0,
      "The ZMP reference of a straight walk sampled at dt: {'samples': (ticks + padding, 2), 'ticks', 'final_point'}.");
  l.def(
      "zmp_preview",
      [](double dt, double zc, double preview_time, double qe, const py::object& qx, double r, double stride, double ssp,
         double dsp, int steps) {
        tools::ZmpPreviewConfig c;
        c.preview = preview_parameters(dt, zc, 9.81, qe, qx, r, preview_time);
        c.walk.stride = stride, c.walk.ssp = ssp, c.walk.dsp = dsp, c.walk.steps = steps;
        const tools::ZmpPreviewResult res = tools::run_zmp_preview(c, true);
        py::dict d;
        d["success"] = res.success, d["message"] = res.message, d["max_zmp_error"] = res.max_zmp_error;
        d["final_zmp_error"] = res.final_zmp_error, d["final_com_error"] = res.final_com_error;
        d["final_com_velocity_error"] = res.final_com_velocity_error, d["preview_steps"] = res.preview_steps;
        d["ticks"] = res.ticks, d["gains"] = gains_dict(res.gains), d["final_point"] = res.final_point;
        d["t"] = res.t, d["zmp_ref"] = points(res.zmp_ref), d["zmp"] = points(res.zmp), d["com"] = points(res.com);
        return d;
      },
      py::kw_only(), py::arg("dt") = 0.005, py::arg("com_height") = 0.814, py::arg("preview_time") = 1.6, py::arg("qe") = 1.0,
      py::arg("qx") = 0.0, py::arg("r") = 1e-6, py::arg("stride") = 0.3, py::arg("ssp") = 1.0, py::arg("dsp") = 0.2,
      py::arg("steps") = 5,
      "The acceptance walk of `sinew zmp-preview`: the errors, the verdict ('success'), the gains and the time series "
      "(t, zmp_ref, zmp, com).");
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
  bind_preview(l);
  bind_dcm(l);  // python/bind_locomotion_dcm.cpp
  bind_walk(l);  // python/bind_walk.cpp
  bind_mpc(l);
}

}  // namespace sinew::python
