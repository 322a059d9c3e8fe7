# SPDX-License-Identifier: BSD-3-Clause
"""Closed-form 6R IK from Python: every UR5 solution reproduces the target, the original is among them."""
import os

import numpy as np
import pytest

import sinew

MODELS = os.environ.get("SINEW_MODELS_DIR", os.path.join(os.path.dirname(__file__), "..", "..", "models"))


def test_ur5_every_solution():
    m = sinew.load_urdf(os.path.join(MODELS, "ur5_robot.urdf"))
    d = sinew.Data(m)
    arm = sinew.detect_analytic_6r(m, "tool0")
    assert arm is not None and arm.kind == sinew.Analytic6RKind.UNIVERSAL_ROBOTS
    rng = np.random.default_rng(3)
    for _ in range(20):
        q = rng.uniform(-np.pi, np.pi, 6)
        sinew.forward_kinematics(m, d, q)
        goal = sinew.frame_placement(m, d, "tool0")
        out = sinew.analytic_6r_ik(m, arm, goal, np.zeros(6))
        assert out["status"] == sinew.Analytic6RStatus.SOLVED
        assert out["distance"] == sorted(out["distance"])
        found = False
        for qs in out["solutions"]:
            sinew.forward_kinematics(m, d, qs)
            got = sinew.frame_placement(m, d, "tool0")
            np.testing.assert_allclose(got.translation, goal.translation, atol=1e-9)
            np.testing.assert_allclose(got.rotation, goal.rotation, atol=1e-9)
            found = found or np.allclose(np.remainder(qs - q + np.pi, 2 * np.pi) - np.pi, 0, atol=1e-7)
        assert found


def test_refusals_and_errors():
    panda = sinew.load_urdf(os.path.join(MODELS, "panda.urdf"))
    assert sinew.detect_analytic_6r(panda, "panda_link8") is None
    m = sinew.load_urdf(os.path.join(MODELS, "ur5_robot.urdf"))
    arm = sinew.detect_analytic_6r(m, "tool0")
    with pytest.raises(ValueError):
        sinew.analytic_6r_ik(m, arm, sinew.SE3.identity(), np.zeros(5))
    far = sinew.SE3.identity()
    far.translation = np.array([3.0, 0, 0])
    assert sinew.analytic_6r_ik(m, arm, far, np.zeros(6))["status"] == sinew.Analytic6RStatus.UNREACHABLE
