# SPDX-License-Identifier: BSD-3-Clause
"""The qp module from Python: numpy in and out, KKT conditions, warm start, statuses, hierarchy."""
import numpy as np
import pytest

import sinew

qp = sinew.qp


def random_qp(rng, n, me, mi):
    M = rng.standard_normal((n, n))
    H = M @ M.T + 1e-2 * np.eye(n)
    x0 = rng.standard_normal(n)
    A = rng.standard_normal((me, n))
    C = rng.standard_normal((mi, n))
    c0 = C @ x0
    return dict(H=H, g=rng.standard_normal(n), A=A, b=A @ x0, C=C, l=c0 - rng.random(mi), u=c0 + rng.random(mi),
                x_min=x0 - rng.random(n), x_max=x0 + rng.random(n))


def test_solve_qp_kkt():
    rng = np.random.default_rng(1)
    for n, me, mi in [(5, 1, 3), (20, 5, 30), (40, 10, 10)]:
        d = random_qp(rng, n, me, mi)
        r = qp.solve_qp(**d)
        assert r.status == qp.Status.SOLVED
        assert r.primal_residual <= 1e-9 and r.dual_residual <= 1e-9
        stat = d["H"] @ r.x + d["g"] + d["A"].T @ r.y + d["C"].T @ r.z + r.w
        assert np.abs(stat).max() <= 1e-9
        assert np.all(d["C"] @ r.x >= d["l"] - 1e-9) and np.all(d["C"] @ r.x <= d["u"] + 1e-9)
        assert r.active_in.shape == (mi,)


def test_known_solution_and_infeasible():
    # Nocedal and Wright, example 16.4: x* = (1.4, 1.7)
    r = qp.solve_qp(2 * np.eye(2), np.array([-2.0, -5.0]), C=np.array([[1.0, -2], [-1, -2], [-1, 2]]),
                    l=np.array([-2.0, -6, -2]), u=np.full(3, np.inf), x_min=np.zeros(2), x_max=np.full(2, np.inf))
    assert np.allclose(r.x, [1.4, 1.7], atol=1e-12)
    bad = qp.solve_qp(np.eye(2), np.zeros(2), A=np.array([[1.0, 1], [2, 2]]), b=np.array([1.0, 3]))
    assert bad.status == qp.Status.INFEASIBLE
    assert bad.status.name == "INFEASIBLE"


def test_solver_warm_start_and_sizes():
    rng = np.random.default_rng(2)
    d = random_qp(rng, 30, 8, 30)
    s = qp.Solver(30, 8, 30)
    first = s.solve(qp.Problem(**d))
    again = s.solve(qp.Problem(**d))
    assert again.iterations == 0 and again.refinements == 0 and np.allclose(first.x, again.x, atol=1e-10)
    assert first.refinements == -1
    s.settings.warm_start = False
    assert s.solve(qp.Problem(**d)).iterations > 0
    with pytest.raises(ValueError, match="does not fit"):
        qp.Solver(3).solve(qp.Problem(**d))
    with pytest.raises(ValueError, match="A is"):
        qp.Problem(np.eye(3), np.zeros(3), A=np.ones((1, 2)), b=np.ones(1))


def test_hierarchy_matches_nullspace_form():
    rng = np.random.default_rng(3)
    n = 8
    tasks = [(rng.standard_normal((3, n)), rng.standard_normal(3)), (rng.standard_normal((3, n)), rng.standard_normal(3)),
             (np.eye(n), np.zeros(n))]
    xn = qp.nullspace_hierarchy(tasks)
    x, status, objectives = qp.solve_hierarchy([(A, b, None, None, None) for A, b in tasks])
    assert status == qp.Status.SOLVED
    assert np.allclose(x, xn, atol=1e-6)
    assert objectives[0] <= 1e-12  # 3 rows in 8 variables: the first task is met exactly
