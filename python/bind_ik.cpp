// SPDX-License-Identifier: BSD-3-Clause
// Python bindings of the ik layer: IkSolver with its options and results.
#include "bindings.hpp"
#include "sinew/error.hpp"
#include "sinew/ik/analytic6r.hpp"
#include "sinew/ik/numerical.hpp"
#include "sinew/ik/planar_analytic.hpp"
#include "sinew/ik/race.hpp"
#include "sinew/ik/sqp.hpp"
#include "sinew/ik/redundancy.hpp"
#include "sinew/ik/workspace.hpp"

namespace sinew::python {

namespace {

void bind_analytic_6r(py::module_& m) {
  py::enum_<Analytic6RKind>(m, "Analytic6RKind")
      .value("SPHERICAL_WRIST", Analytic6RKind::SphericalWrist)
      .value("UNIVERSAL_ROBOTS", Analytic6RKind::UniversalRobots);
  py::enum_<Analytic6RStatus>(m, "Analytic6RStatus")
      .value("SOLVED", Analytic6RStatus::Solved)
      .value("SINGULAR", Analytic6RStatus::Singular)
      .value("OUT_OF_LIMITS", Analytic6RStatus::OutOfLimits)
      .value("UNREACHABLE", Analytic6RStatus::Unreachable)
      .value("INVALID_TARGET", Analytic6RStatus::InvalidTarget);
  py::class_<Analytic6RArm>(m, "Analytic6RArm", "geometry of a 6R arm with a closed-form IK (read at q = 0)")
      .def_readonly("kind", &Analytic6RArm::kind)
      .def_readonly("tip_frame", &Analytic6RArm::tip_frame)
      .def_property_readonly("idx_q", [](const Analytic6RArm& a) { return std::vector<int>(a.idx_q.begin(), a.idx_q.end()); })
      .def_property_readonly("axes", [](const Analytic6RArm& a) { return std::vector<Vector3>(a.axis.begin(), a.axis.end()); })
      .def_property_readonly("points", [](const Analytic6RArm& a) { return std::vector<Vector3>(a.point.begin(), a.point.end()); })
      .def_readonly("centre", &Analytic6RArm::centre, "wrist centre (spherical wrist) or the meeting point of axes 5 and 6 (UR), at q = 0");
  m.def("detect_analytic_6r", [](const Model& mm, const FrameArg& frame) {
    return detect_analytic_6r(mm, frame_index(mm, frame));
  }, py::arg("model"), py::arg("frame"), "the closed-form 6R geometry of the chain to frame, or None");
  m.def("analytic_6r_ik", [](const Model& mm, const Analytic6RArm& arm, const SE3& target, VecIn seed) {
    mm.check_q(seed.size(), "seed");
    if (arm.nq != mm.nq) throw ArgumentError("analytic_6r_ik: the arm was detected on another model");
    Analytic6RSolutions sol;
    analytic_6r_ik(arm, target, seed, sol);
    if (sol.status == Analytic6RStatus::InvalidTarget) throw ArgumentError("analytic_6r_ik: the target or the seed is not finite");
    std::vector<VectorX> qs;
    std::vector<double> dist;
    for (int k = 0; k < sol.count; ++k) {
      VectorX q = seed;
      set_chain_configuration(arm, sol.q[k], q);
      qs.push_back(q);
      dist.push_back(sol.distance[k]);
    }
    py::dict out;
    out["status"] = sol.status;
    out["solutions"] = qs;
    out["distance"] = dist;
    return out;
  }, py::arg("model"), py::arg("arm"), py::arg("target"), py::arg("seed"),
     "every closed-form solution within limits, closest to the seed first: dict with status, solutions (full q), distance");
}

IkTarget pose_target(const Model& mm, const FrameArg& frame, const SE3& pose, VecIn seed) {
  IkTarget t;
  t.frame = frame_index(mm, frame);
  t.pose = pose;
  mm.check_q(seed.size(), "seed");
  return t;
}

void bind_sqp_and_race(py::module_& m) {
  py::class_<SqpIkOptions>(m, "SqpIkOptions")
      .def(py::init<>())
      .def_readwrite("tolerance", &SqpIkOptions::tolerance)
      .def_readwrite("max_iterations", &SqpIkOptions::max_iterations)
      .def_readwrite("time_budget", &SqpIkOptions::time_budget, "seconds")
      .def_readwrite("random_restarts", &SqpIkOptions::random_restarts)
      .def_readwrite("max_restarts", &SqpIkOptions::max_restarts)
      .def_readwrite("seed", &SqpIkOptions::seed)
      .def_readwrite("near", &SqpIkOptions::near)
      .def_readwrite("mu0", &SqpIkOptions::mu0)
      .def_readwrite("max_step", &SqpIkOptions::max_step);
  py::class_<SqpIkSolver>(m, "SqpIkSolver", "IK by SQP on sinew's QP solver: min |q - seed|^2 s.t. the pose, within limits")
      .def(py::init<const Model&, const SqpIkOptions&>(), py::arg("model"), py::arg("options") = SqpIkOptions(),
           py::keep_alive<1, 2>())
      .def("solve", [](SqpIkSolver& s, const FrameArg& frame, const SE3& pose, VecIn seed) {
        const IkResult& r = s.solve(pose_target(s.model(), frame, pose, seed), seed);
        if (r.status == IkStatus::InvalidTarget) throw ArgumentError("ik: invalid target (non-finite pose)");
        return r;
      }, py::arg("frame"), py::arg("pose"), py::arg("seed"), "an IkResult (a copy)")
      .def("set_chain", [](SqpIkSolver& s, const FrameArg& base, const FrameArg& tip) {
        s.set_chain(frame_index(s.model(), base), frame_index(s.model(), tip));
      }, py::arg("base"), py::arg("tip"));
  py::enum_<RaceMode>(m, "RaceMode")
      .value("SPEED", RaceMode::Speed)
      .value("DISTANCE", RaceMode::Distance)
      .value("MANIPULABILITY", RaceMode::Manipulability);
  py::class_<RaceOptions>(m, "RaceOptions")
      .def(py::init<>())
      .def_readwrite("mode", &RaceOptions::mode)
      .def_readwrite("tolerance", &RaceOptions::tolerance)
      .def_readwrite("time_budget", &RaceOptions::time_budget, "seconds")
      .def_readwrite("threaded", &RaceOptions::threaded, "False: the single-thread interleaved variant")
      .def_readwrite("max_restarts", &RaceOptions::max_restarts)
      .def_readwrite("seed", &RaceOptions::seed);
  py::class_<RaceResult>(m, "RaceResult")
      .def_readonly("status", &RaceResult::status)
      .def_readonly("q", &RaceResult::q)
      .def_readonly("error", &RaceResult::error)
      .def_readonly("winner", &RaceResult::winner, "0: LM, 1: SQP, -1: neither converged")
      .def_readonly("solutions", &RaceResult::solutions)
      .def_readonly("distance", &RaceResult::distance)
      .def_readonly("manipulability", &RaceResult::manipulability)
      .def_readonly("lm_iterations", &RaceResult::lm_iterations)
      .def_readonly("sqp_iterations", &RaceResult::sqp_iterations)
      .def_readonly("seconds", &RaceResult::seconds)
      .def_property_readonly("converged", [](const RaceResult& r) { return r.status == IkStatus::Converged; });
  py::class_<RacingIkSolver>(m, "RacingIkSolver", "LM with restarts racing SQP (TRAC-IK style), modes Speed / Distance / Manipulability")
      .def(py::init<const Model&, const RaceOptions&>(), py::arg("model"), py::arg("options") = RaceOptions(),
           py::keep_alive<1, 2>())
      .def("solve", [](RacingIkSolver& s, const FrameArg& frame, const SE3& pose, VecIn seed) {
        const IkTarget t = pose_target(s.model(), frame, pose, seed);
        py::gil_scoped_release release;
        const RaceResult& r = s.solve(t, seed);
        if (r.status == IkStatus::InvalidTarget) throw ArgumentError("ik: invalid target (non-finite pose)");
        return r;
      }, py::arg("frame"), py::arg("pose"), py::arg("seed"), "a RaceResult (a copy)")
      .def("set_chain", [](RacingIkSolver& s, const FrameArg& base, const FrameArg& tip) {
        s.set_chain(frame_index(s.model(), base), frame_index(s.model(), tip));
      }, py::arg("base"), py::arg("tip"))
      .def_property("options", &RacingIkSolver::options, &RacingIkSolver::set_options);
}

}  // namespace

void bind_ik(py::module_& m) {
  py::enum_<IkMethod>(m, "IkMethod")
      .value("DAMPED_LEAST_SQUARES", IkMethod::DampedLeastSquares)
      .value("LEVENBERG_MARQUARDT", IkMethod::LevenbergMarquardt);
  py::enum_<IkStatus>(m, "IkStatus")
      .value("CONVERGED", IkStatus::Converged)
      .value("NOT_CONVERGED", IkStatus::NotConverged)
      .value("INVALID_TARGET", IkStatus::InvalidTarget);
  py::class_<IkOptions>(m, "IkOptions")
      .def(py::init<>())
      .def_readwrite("method", &IkOptions::method)
      .def_readwrite("tolerance", &IkOptions::tolerance)
      .def_readwrite("max_iterations", &IkOptions::max_iterations)
      .def_readwrite("time_budget", &IkOptions::time_budget, "seconds")
      .def_readwrite("random_restarts", &IkOptions::random_restarts)
      .def_readwrite("max_restarts", &IkOptions::max_restarts)
      .def_readwrite("seed", &IkOptions::seed)
      .def_readwrite("w0", &IkOptions::w0)
      .def_readwrite("lambda_max", &IkOptions::lambda_max)
      .def_readwrite("mu0", &IkOptions::mu0)
      .def_readwrite("max_step", &IkOptions::max_step);
  py::class_<IkResult>(m, "IkResult")
      .def_readonly("status", &IkResult::status)
      .def_readonly("q", &IkResult::q)
      .def_readonly("error", &IkResult::error)
      .def_readonly("iterations", &IkResult::iterations)
      .def_readonly("restarts", &IkResult::restarts)
      .def_readonly("seconds", &IkResult::seconds)
      .def_property_readonly("converged", [](const IkResult& r) { return r.status == IkStatus::Converged; });
  // The solver keeps a reference to the model: keep the model alive as long as the solver.
  py::class_<IkSolver>(m, "IkSolver", "numerical IK of one frame (LM or DLS, limits, restarts)")
      .def(py::init<const Model&, const IkOptions&>(), py::arg("model"), py::arg("options") = IkOptions(),
           py::keep_alive<1, 2>())
      .def(
          "solve",
          [](IkSolver& s, const FrameArg& frame, const SE3& pose, VecIn seed, const std::string& mode,
             std::optional<Vector6> weights) {
            const Model& mm = s.model();
            IkTarget t;
            t.frame = frame_index(mm, frame);
            t.pose = pose;
            if (mode == "pose") t.mode = IkTarget::Mode::Pose;
            else if (mode == "position") t.mode = IkTarget::Mode::Position;
            else if (mode == "orientation") t.mode = IkTarget::Mode::Orientation;
            else throw ArgumentError("mode must be 'pose', 'position' or 'orientation', got '" + mode + "'");
            if (weights) t.weights = *weights;
            mm.check_q(seed.size(), "seed");
            const IkResult& r = s.solve(t, seed);
            if (r.status == IkStatus::InvalidTarget) throw ArgumentError("ik: invalid target (non-finite pose or weights <= 0)");
            return r;
          },
          py::arg("frame"), py::arg("pose"), py::arg("seed"), py::arg("mode") = "pose", py::arg("weights") = py::none(),
          "solve for the frame to reach pose (an SE3); returns an IkResult (a copy)")
      .def("set_chain", [](IkSolver& s, const FrameArg& base, const FrameArg& tip) {
        s.set_chain(frame_index(s.model(), base), frame_index(s.model(), tip));
      }, py::arg("base"), py::arg("tip"), "move only the joints between these frames; the others keep the seed")
      .def("clear_chain", &IkSolver::clear_chain)
      .def_property("options", [](IkSolver& s) { return s.options(); },
                    [](IkSolver& s, const IkOptions& o) { s.options() = o; });
  m.def("redundancy_step", [](const MatrixX& J, VecIn xd, VecIn qd0, double damping) {
    if (J.rows() < 1 || J.rows() > 6) throw ArgumentError("J must have 1 to 6 rows");
    if (xd.size() != J.rows() || qd0.size() != J.cols()) throw ArgumentError("xd needs J.rows() entries and qd0 J.cols()");
    VectorX qd(J.cols());
    if (!redundancy_step(J, xd, qd0, damping, qd)) throw Error("redundancy_step: J J^T + damping^2 I is singular");
    return qd;
  }, py::arg("J"), py::arg("xd"), py::arg("qd0"), py::arg("damping") = 0.0,
     "qd = J# xd + (I - J# J) qd0: the task exactly (damping 0, full row rank), qd0 in its null space");
  m.def("joint_limit_gradient", [](const Model& mm, VecIn q) {
    mm.check_q(q.size());
    VectorX g(mm.nv);
    joint_limit_gradient(mm, q, g);
    return g;
  }, py::arg("model"), py::arg("q"));
  m.def("manipulability_gradient", [](const Model& mm, Data& d, VecIn q, const FrameArg& frame) {
    check_data(mm, d);
    mm.check_q(q.size());
    RedundancyWorkspace ws(mm);
    VectorX g(mm.nv);
    manipulability_gradient(mm, d, q, frame_index(mm, frame), ws, g);
    return g;
  }, py::arg("model"), py::arg("data"), py::arg("q"), py::arg("frame"));
  m.def("sample_workspace", [](const Model& mm, const FrameArg& frame, int samples, double voxel, std::uint64_t seed,
                               double dexterous_fraction) {
    WorkspaceOptions o;
    o.samples = samples;
    o.voxel = voxel;
    o.seed = seed;
    o.dexterous_fraction = dexterous_fraction;
    const WorkspaceResult w = sample_workspace(mm, frame_index(mm, frame), o);
    Eigen::MatrixX3d P(static_cast<Eigen::Index>(w.points.size()), 3);
    for (std::size_t k = 0; k < w.points.size(); ++k) P.row(static_cast<Eigen::Index>(k)) = w.points[k].transpose();
    py::dict out;
    out["points"] = P;
    out["volume"] = w.volume;
    out["dexterous_volume"] = w.dexterous_volume;
    out["voxels"] = w.voxels;
    out["convergence"] = w.convergence;
    out["lower"] = Vector3(w.lower);
    out["upper"] = Vector3(w.upper);
    return out;
  }, py::arg("model"), py::arg("frame"), py::arg("samples") = 100000, py::arg("voxel") = 0.02, py::arg("seed") = 1,
     py::arg("dexterous_fraction") = 0.5, "Monte-Carlo workspace: dict with points (N x 3), volume, dexterous_volume, ...");
  m.def("planar_ik", [](const Model& mm, const FrameArg& frame, const SE3& target, VecIn seed) {
    mm.check_q(seed.size(), "seed");
    const auto arm = detect_planar_arm(mm, frame_index(mm, frame));
    if (!arm) throw ArgumentError("planar_ik: the chain to this frame is not a planar 2R or 3R arm");
    const PlanarSolutions sol = planar_ik(mm, *arm, target, seed);
    std::vector<VectorX> out;
    for (int k = 0; k < sol.count; ++k) out.push_back(sol.q[k]);
    return out;
  }, py::arg("model"), py::arg("frame"), py::arg("target"), py::arg("seed"),
     "every closed-form solution of a planar 2R / 3R arm within limits, closest to the seed first");
  bind_analytic_6r(m);
  bind_sqp_and_race(m);
}

}  // namespace sinew::python
