# SPDX-License-Identifier: BSD-3-Clause
"""sinew.locomotion's convex MPC: the condensed and the sparse QP give the same forces, standing
forces carry the weight in equal shares, bad input is reported."""
import math

import numpy as np
import pytest

import sinew

L = sinew.locomotion
MASS, G, HEIGHT = 15.0, 9.81, 0.3
INERTIA = np.diag([0.07, 0.26, 0.24])
HIPS = [np.array([x, y, -HEIGHT]) for x, y in ((0.19, 0.13), (0.19, -0.13), (-0.19, 0.13), (-0.19, -0.13))]


def make(formulation=L.MpcFormulation.Condensed, horizon=10, trot=False, vx=0.0, alpha=4e-5):
    o = L.ConvexMpcOptions()
    o.horizon, o.formulation, o.alpha = horizon, formulation, alpha
    m = L.ConvexMpc(MASS, INERTIA, 4, o)
    for k in range(horizon):
        ref = np.zeros(12)
        ref[3], ref[5], ref[9] = vx * (k + 1) * o.dt, HEIGHT, vx
        m.set_reference(k, ref)
        com = np.array([vx * (k + 0.5) * o.dt, 0.0, HEIGHT])
        for a in range(4):
            stance = (k % 10 < 5) == (a in (0, 3)) if trot else True
            m.set_contact(k, a, stance)
            m.set_foot(k, a, np.array([0.0, 0.0, HEIGHT]) + HIPS[a] - com)
    return m


def forces(m):
    return np.array([[m.force(k, a) for a in range(m.feet)] for k in range(m.diagnostics["horizon"])])


@pytest.mark.parametrize("trot,vx,horizon", [(False, 0.0, 10), (True, 1.0, 10), (True, 0.5, 16)])
def test_condensed_equals_sparse(trot, vx, horizon):
    x0 = L.SrbState(position=[0.0, 0.0, HEIGHT - 0.01], linear_velocity=[0.1, -0.05, 0.0], angular_velocity=[0.05, 0.0, 0.1])
    c = make(L.MpcFormulation.Condensed, horizon, trot, vx)
    s = make(L.MpcFormulation.Sparse, horizon, trot, vx)
    assert c.solve(x0) == L.MpcStatus.Optimal
    assert s.solve(x0) == L.MpcStatus.Optimal
    fc, fs = forces(c), forces(s)
    assert np.abs(fc - fs).max() <= 1e-6 * np.abs(fc).max()
    assert s.diagnostics["equalities"] == 12 * horizon and c.diagnostics["equalities"] == 0


def test_standing_forces_share_the_weight():
    # at the reference with a vanishing force regularisation: m g / 4 per foot on every step but
    # the last (whose force reaches only the final state); with the published alpha the plan sags
    m = make(alpha=1e-9)
    assert m.solve(L.SrbState(position=[0.0, 0.0, HEIGHT])) == L.MpcStatus.Optimal
    f = forces(m)
    total = f[:, :, 2].sum(axis=1)
    assert np.all(np.abs(total[:-1] - MASS * G) < 1e-4 * MASS * G)
    assert np.abs(f[:, :, 2] - f[:, :1, 2]).max() < 1e-6 * MASS * G
    assert np.abs(f[:, :, :2]).max() < 1e-6 * MASS * G
    d = m.diagnostics
    assert d["status"] == L.MpcStatus.Optimal and d["qp_status"] == "solved" and d["variables"] == 120


def test_bad_input():
    m = make()
    assert m.solve(L.SrbState(position=[0.0, math.nan, HEIGHT])) == L.MpcStatus.InvalidInput
    assert np.all(forces(m) == 0.0)
    with pytest.raises(ValueError, match="foot"):
        m.set_contact(0, 4, True)
    with pytest.raises(ValueError, match="k must"):
        m.set_reference(10, np.zeros(12))
    o = L.ConvexMpcOptions()
    o.mu = -1.0
    with pytest.raises(ValueError, match="mu"):
        L.ConvexMpc(MASS, INERTIA, 4, o)
    with pytest.raises(ValueError, match="mass"):
        L.ConvexMpc(-1.0, INERTIA, 4)
