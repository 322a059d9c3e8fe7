# SPDX-License-Identifier: BSD-3-Clause
"""sinew.locomotion from Python: the ZMP preview controller (gains, window, bad input) and the
acceptance walk of `sinew zmp-preview`."""
import numpy as np
import pytest

import sinew

loc = sinew.locomotion


def test_gains_follow_the_parameters():
    c = loc.PreviewController(dt=0.005, com_height=0.814, qe=1.0, qx=0.0, r=1e-6, preview_time=1.6)
    assert c.preview_steps == 320 and c.gp.shape == (320,) and c.gx.shape == (3,)
    assert c.gp[0] == pytest.approx(-c.gi, rel=1e-12)
    assert c.riccati_residual < 1e-9 and c.spectral_radius < 1.0
    gi = c.gi
    c.set_parameters(dt=0.01)
    assert c.preview_steps == 160 and c.dt == 0.01
    assert abs(c.gi - gi) > 1e-3 * abs(gi)
    c.set_parameters(qx=np.eye(3) * 0.1)  # a 3x3 weight: other gains again
    assert c.preview_steps == 160 and c.riccati_residual < 1e-9


def test_riccati_solution_from_python():
    # the DARE written out with numpy from the cart-table model
    T, zc, g, r = 0.005, 0.814, 9.81, 1e-6
    c = loc.PreviewController(dt=T, com_height=zc, r=r)
    A = np.array([[1, T, T * T / 2], [0, 1, T], [0, 0, 1]])
    B = np.array([T ** 3 / 6, T * T / 2, T])
    C = np.array([1, 0, -zc / g])
    At = np.zeros((4, 4))
    At[0, 0], At[0, 1:], At[1:, 1:] = 1, C @ A, A
    Bt = np.concatenate(([C @ B], B))
    Q = np.diag([1.0, 0, 0, 0])
    P = c.riccati
    PB = P @ Bt
    dare = At.T @ P @ At - np.outer(At.T @ PB, PB @ At) / (r + Bt @ PB) + Q
    assert np.linalg.norm(dare - P) < 1e-9 * np.linalg.norm(P)
    K = (PB @ At) / (r + Bt @ PB)
    assert K[0] == pytest.approx(c.gi, rel=1e-9) and np.allclose(K[1:], c.gx, rtol=1e-9)


def test_acceptance_walk():
    r = loc.zmp_preview()
    assert r["success"], r["message"]
    assert r["preview_steps"] == 320
    assert r["max_zmp_error"] < 0.1
    for k in ("final_zmp_error", "final_com_error", "final_com_velocity_error"):
        assert r[k] < 1e-2
    zmp, ref = r["zmp"], r["zmp_ref"]
    assert zmp.shape == ref.shape == (r["ticks"], 2)
    assert np.max(np.linalg.norm(zmp - ref, axis=1)) == pytest.approx(r["max_zmp_error"], rel=1e-12)
    assert np.allclose(r["final_point"], [1.2, 0.0])
    assert r["com"][-1] == pytest.approx(r["final_point"], abs=1e-2)
    # the CoM swings less than the ZMP (the cart-table filters the steps)
    assert np.ptp(r["com"][:, 1]) < np.ptp(ref[:, 1])
    shorter = loc.zmp_preview(preview_time=0.8)
    assert shorter["preview_steps"] == 160 and shorter["max_zmp_error"] > r["max_zmp_error"]


def test_stepping_by_hand_matches_the_walk():
    c = loc.PreviewController()
    ref = loc.walk_zmp_reference(dt=0.005, padding=c.preview_steps)
    s, n = ref["samples"], ref["ticks"]
    c.reset([0.0, 0.0])
    err = 0.0
    for k in range(n):
        err = max(err, np.linalg.norm(c.zmp - s[k]))
        c.step(s[k:k + c.preview_steps + 1])
    assert err == pytest.approx(loc.zmp_preview()["max_zmp_error"], rel=1e-9)


@pytest.mark.parametrize("kwargs, name", [
    ({"com_height": 0.0}, "com_height"), ({"dt": -0.005}, "dt"), ({"dt": float("nan")}, "dt"),
    ({"r": 0.0}, "r"), ({"qe": -1.0}, "qe"), ({"preview_time": 0.001}, "preview_time"),
    ({"qx": np.ones((2, 2))}, "qx"),
])
def test_bad_parameters_raise_naming_them(kwargs, name):
    with pytest.raises(sinew.ArgumentError, match=name + " must be"):
        loc.PreviewController(**kwargs)


def test_bad_walk_raises():
    with pytest.raises(sinew.ArgumentError, match="ssp must be"):
        loc.zmp_preview(ssp=0.0)
    with pytest.raises(sinew.ArgumentError, match="steps must be"):
        loc.walk_zmp_reference(steps=0)
