# SPDX-License-Identifier: BSD-3-Clause
"""Numerical IK from Python: round trips FK -> IK -> FK, partial targets, errors."""
import os

import numpy as np
import pytest

import sinew

MODELS = os.environ.get("SINEW_MODELS_DIR", os.path.join(os.path.dirname(__file__), "..", "..", "models"))


def test_round_trip_and_modes():
    m = sinew.load_urdf(os.path.join(MODELS, "panda.urdf"))
    d = sinew.Data(m)
    opts = sinew.IkOptions()
    opts.time_budget = 1e9  # reproducible: bounded by restarts, not by time
    opts.max_restarts = 40
    solver = sinew.IkSolver(m, opts)
    seed = sinew.neutral(m)
    for s in range(10):
        q = sinew.random_configuration(m, 300 + s)
        sinew.forward_kinematics(m, d, q)
        goal = sinew.frame_placement(m, d, "panda_link8")
        r = solver.solve("panda_link8", goal, seed)
        assert r.converged and r.status == sinew.IkStatus.CONVERGED
        sinew.forward_kinematics(m, d, r.q)
        got = sinew.frame_placement(m, d, "panda_link8")
        np.testing.assert_allclose(got.translation, goal.translation, atol=1e-5)
        np.testing.assert_allclose(got.rotation, goal.rotation, atol=2e-5)  # entries: up to sqrt(2) x the angle
        assert np.all(r.q >= m.lower_position_limit - 1e-12) and np.all(r.q <= m.upper_position_limit + 1e-12)
    p = solver.solve("panda_link8", goal, seed, mode="position")
    assert p.converged
    solver.set_chain("panda_link0", "panda_link4")  # only joints 1-4 may move
    r = solver.solve("panda_link4", goal, seed, mode="position")
    np.testing.assert_array_equal(r.q[4:], seed[4:])
    solver.clear_chain()


def test_errors():
    m = sinew.load_urdf(os.path.join(MODELS, "ur5_robot.urdf"))
    solver = sinew.IkSolver(m)
    goal = sinew.SE3.identity()
    with pytest.raises(ValueError):
        solver.solve("tool0", goal, np.zeros(3))
    with pytest.raises(ValueError, match="mode"):
        solver.solve("tool0", goal, sinew.neutral(m), mode="elbow")
    with pytest.raises(ValueError):
        solver.solve("no_such_frame", goal, sinew.neutral(m))


def test_redundancy_keeps_the_task():
    m = sinew.load_urdf(os.path.join(MODELS, "panda.urdf"))
    d = sinew.Data(m)
    q = sinew.random_configuration(m, 2)
    J = sinew.compute_frame_jacobian(m, d, q, "panda_link8", sinew.ReferenceFrame.LOCAL_WORLD_ALIGNED)[:, :7]
    xd = np.array([0.1, -0.2, 0.05, 0.0, 0.3, -0.1])
    qd0 = -50 * sinew.joint_limit_gradient(m, q)[:7]
    qd = sinew.redundancy_step(J, xd, qd0)
    np.testing.assert_allclose(J @ qd, xd, atol=1e-12)
    assert sinew.manipulability_gradient(m, d, q, "panda_link8").shape == (m.nv,)
    with pytest.raises(ValueError):
        sinew.redundancy_step(J, xd[:3], qd0)


def test_workspace():
    m = sinew.load_urdf(os.path.join(MODELS, "ur5_robot.urdf"))
    w = sinew.sample_workspace(m, "tool0", samples=20000, voxel=0.1)
    assert w["points"].shape[1] == 3 and w["volume"] > 0
    assert np.all(np.linalg.norm(w["points"] - w["points"].mean(axis=0), axis=1) < 2.5)


def test_singularity_report_along():
    m = sinew.load_urdf(os.path.join(MODELS, "ur5_robot.urdf"))
    q0 = np.array([0, -1.2, 1.4, -0.5, 1.2, 0.2])
    q1 = q0.copy()
    q1[2] = 0.0
    pts = sinew.singularity_report_along(m, "tool0", q0, q1, 10)
    assert len(pts) == 11 and pts[-1]["type"] == "boundary" and pts[0]["type"] == "regular"


def test_planar_ik_refuses_a_spatial_arm():
    m = sinew.load_urdf(os.path.join(MODELS, "ur5_robot.urdf"))
    with pytest.raises(ValueError, match="planar"):
        sinew.planar_ik(m, "tool0", sinew.SE3.identity(), sinew.neutral(m))
