# SPDX-License-Identifier: BSD-3-Clause
"""SQP and racing IK from Python: round trips within limits, the modes' promises."""
import os

import numpy as np
import pytest

import sinew

MODELS = os.environ.get("SINEW_MODELS_DIR", os.path.join(os.path.dirname(__file__), "..", "..", "models"))


def panda():
    m = sinew.load_urdf(os.path.join(MODELS, "panda.urdf"))
    mid = sinew.neutral(m)
    lo, hi = m.lower_position_limit, m.upper_position_limit
    fin = np.isfinite(lo) & np.isfinite(hi)
    mid[fin] = 0.5 * (lo[fin] + hi[fin])
    return m, mid


def goal(m, q):
    d = sinew.Data(m)
    sinew.forward_kinematics(m, d, q)
    return sinew.frame_placement(m, d, "panda_link8")


def check(m, q, g):
    got = goal(m, q)
    np.testing.assert_allclose(got.translation, g.translation, atol=1e-5)
    assert np.all(q >= m.lower_position_limit - 1e-12) and np.all(q <= m.upper_position_limit + 1e-12)


def test_sqp_and_race_round_trips():
    m, mid = panda()
    o = sinew.SqpIkOptions()
    o.time_budget = 1e9
    o.max_restarts = 100
    sqp = sinew.SqpIkSolver(m, o)
    race = sinew.RacingIkSolver(m)
    for s in range(10):
        g = goal(m, sinew.random_configuration(m, 60 + s))
        r = sqp.solve("panda_link8", g, mid)
        assert r.converged
        check(m, r.q, g)
        rr = race.solve("panda_link8", g, mid)
        assert rr.converged and rr.winner in (0, 1)
        check(m, rr.q, g)
    with pytest.raises(ValueError):
        race.solve("panda_link8", g, mid[:3])


def test_modes():
    m, mid = panda()
    g = goal(m, sinew.random_configuration(m, 5))
    res = {}
    for mode in (sinew.RaceMode.SPEED, sinew.RaceMode.DISTANCE, sinew.RaceMode.MANIPULABILITY):
        o = sinew.RaceOptions()
        o.mode, o.threaded, o.time_budget, o.max_restarts = mode, False, 1e9, 6
        res[mode] = sinew.RacingIkSolver(m, o).solve("panda_link8", g, mid)
        assert res[mode].converged
    assert res[sinew.RaceMode.DISTANCE].distance <= res[sinew.RaceMode.SPEED].distance + 1e-12
    assert res[sinew.RaceMode.MANIPULABILITY].manipulability > 0
