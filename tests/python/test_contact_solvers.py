# SPDX-License-Identifier: BSD-3-Clause
"""sinew.contact solvers: the physical-units softness mapping, Lemke's method, the hard-contact LCP solvers."""
import numpy as np
import pytest

import sinew

c = sinew.contact


def test_softness_from_spring_maps_to_mujocos_stiffness_form():
    k, damping, m, d = 2e4, 150.0, 0.5, 0.01
    s = c.softness_from_spring(k, damping, m, d)
    assert s.time_constant < 0 and s.damping_ratio < 0
    assert s.imp_min == s.imp_max == d
    K, B = c.reference_gains(s, 1e-3)
    # one contact moves as a = (1 - d) (a0 - (k / m) r - (c / m) v): d^2 K = (1 - d) k / m, d B = (1 - d) c / m
    assert d * d * K == pytest.approx((1 - d) * k / m, rel=1e-12)
    assert d * B == pytest.approx((1 - d) * damping / m, rel=1e-12)
    assert c.impedance(s, 0.0) == pytest.approx(d)


def test_softness_from_penetration():
    s = c.softness_from_penetration(9.81, 1e-3, 1.0, 1.0)
    t = c.softness_from_spring(9.81 / 1e-3, 2.0 * np.sqrt(9.81 / 1e-3), 1.0)
    assert s.time_constant == pytest.approx(t.time_constant)
    assert s.damping_ratio == pytest.approx(t.damping_ratio)
    with pytest.raises(ValueError, match="penetration"):
        c.softness_from_penetration(9.81, 0.0, 1.0, 1.0)
    with pytest.raises(ValueError, match="stiffness"):
        c.softness_from_spring(-1.0, 0.0, 1.0)


def test_mujoco_impedance_defaults():
    s = c.Softness()
    assert (s.time_constant, s.damping_ratio) == (0.02, 1.0)
    assert c.impedance(s, 0.0) == pytest.approx(0.9)
    assert c.impedance(s, 0.0005) == pytest.approx(0.925)
    assert c.impedance(s, 1.0) == pytest.approx(0.95)


def test_lemke_solves_random_positive_definite_lcps():
    rng = np.random.default_rng(5)
    for n in (1, 3, 8, 20):
        G = rng.normal(size=(n, n + 2))
        M = G @ G.T / n + 0.1 * np.eye(n)
        q = rng.normal(size=n)
        status, z = c.lemke(M, q)
        assert status == "converged"
        w = M @ z + q
        assert z.min() >= 0 and w.min() >= -1e-10
        assert abs(z @ w) < 1e-10


def test_lemke_reports_an_infeasible_lcp():
    status, z = c.lemke(np.array([[-1.0]]), np.array([-1.0]))
    assert status == "infeasible"
    assert z[0] == 0
    with pytest.raises(ValueError):
        c.lemke(np.eye(2), np.zeros(3))


def test_sliding_contact_gets_coulomb_friction_against_the_slip():
    # one contact, unit Delassus operator, pressed (normal velocity -1) and sliding along t1 at 2
    A = np.eye(3)
    c_free = np.array([-1.0, 2.0, 0.0])
    for solver in ("pgs", "lemke"):
        r = c.solve_delassus(A, c_free, np.array([0.5]), np.array([0.0]), solver)
        assert r["status"] == "converged"
        lam = r["lambda"]
        assert lam[0] == pytest.approx(1.0, abs=1e-9)  # stops the approach
        assert lam[1] == pytest.approx(-0.5, abs=1e-9)  # mu lambda_n against the slip
        assert r["velocity"][1] == pytest.approx(1.5, abs=1e-9)
    # sticking: friction inside the cone cancels the slip
    r = c.solve_delassus(A, np.array([-1.0, 0.2, 0.0]), np.array([0.5]), np.array([0.0]), "pgs")
    assert r["velocity"][1] == pytest.approx(0.0, abs=1e-9)


def test_pgs_and_lemke_agree_on_frictionless_contacts():
    rng = np.random.default_rng(11)
    nc = 5
    G = rng.normal(size=(3 * nc, 3 * nc + 3))
    A = G @ G.T / (3 * nc) + 0.05 * np.eye(3 * nc)
    c_free = rng.normal(size=3 * nc)
    opts = c.SolverOptions()
    opts.pgs_tolerance = 1e-14
    opts.max_sweeps = 200000
    a = c.solve_delassus(A, c_free, np.zeros(nc), np.zeros(nc), "pgs", opts)
    b = c.solve_delassus(A, c_free, np.zeros(nc), np.zeros(nc), "lemke")
    assert a["status"] == b["status"] == "converged"
    np.testing.assert_allclose(a["lambda"][0::3], b["lambda"][0::3], atol=1e-8)
    with pytest.raises(ValueError, match="convex"):
        c.solve_delassus(A, c_free, np.zeros(nc), np.zeros(nc), "convex")
    with pytest.raises(ValueError, match="unknown contact solver"):
        c.solve_delassus(A, c_free, np.zeros(nc), np.zeros(nc), "dantzig")


def test_solver_options_expose_the_convex_and_pgs_settings():
    o = c.SolverOptions()
    assert o.impratio == 10.0 and o.rest_min_impedance == 0.9 and o.pgs_tolerance == 1e-8
    assert o.joint_friction and not o.exact_regularizer
    o.exact_regularizer, o.joint_friction = True, False
    assert o.exact_regularizer and not o.joint_friction
