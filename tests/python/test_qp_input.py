# SPDX-License-Identifier: BSD-3-Clause
"""sinew.qp input checks from Python: ValueError naming the defect (Problem, Solver.solve,
Solver sizes), the UNBOUNDED status, and infinite sides that stay allowed."""
import math

import numpy as np
import pytest

import sinew

qp = sinew.qp
NAN, INF = math.nan, math.inf


def small(**over):
    d = dict(H=np.diag([2.0, 1.0, 3.0]), g=np.array([1.0, -1.0, 0.5]), A=np.array([[1.0, 1.0, 1.0]]), b=np.array([1.0]),
             C=np.array([[1.0, -1.0, 0.0], [0.0, 1.0, 1.0]]), l=np.array([-1.0, -INF]), u=np.array([1.0, 2.0]),
             x_min=np.full(3, -5.0), x_max=np.full(3, 5.0))
    d.update(over)
    return d


@pytest.mark.parametrize("over,needle", [
    (dict(l=np.array([NAN, -INF])), "l is not finite (NaN or +inf"),
    (dict(l=np.array([INF, -INF])), "l is not finite"),
    (dict(u=np.array([1.0, -INF])), "u is not finite (NaN or -inf"),
    (dict(l=np.array([2.0, -INF])), "l > u (row 0)"),
    (dict(x_min=np.array([-5.0, 6.0, -5.0])), "x_min > x_max (entry 1)"),
    (dict(x_min=np.array([-5.0, NAN, -5.0])), "x_min is not finite"),
    (dict(g=np.array([1.0, INF, 0.0])), "g has a NaN or infinite entry (entry 1)"),
    (dict(b=np.array([NAN])), "b has a NaN or infinite entry"),
    (dict(H=np.diag([2.0, NAN, 3.0])), "H has a NaN or infinite entry (row 1)"),
    (dict(A=np.array([[1.0, INF, 1.0]])), "A has a NaN or infinite entry"),
    (dict(C=np.array([[1.0, -1.0, 0.0], [0.0, NAN, 1.0]])), "C has a NaN or infinite entry (row 1)"),
    (dict(H=np.array([[2.0, 0.5, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 3.0]])), "H is not symmetric: H(0, 1) - H(1, 0)"),
])
def test_problem_refuses_bad_values(over, needle):
    with pytest.raises(ValueError, match="qp problem: ") as e:
        qp.Problem(**small(**over))
    assert needle in str(e.value)
    with pytest.raises(ValueError):
        qp.solve_qp(**small(**over))


def test_nan_in_l_is_not_reported_as_crossed_sides():
    with pytest.raises(ValueError) as e:
        qp.Problem(**small(l=np.array([NAN, -INF])))
    assert "l > u" not in str(e.value)


def test_solver_solve_checks_a_problem_spoilt_after_construction():
    p = qp.Problem(**small())
    s = qp.Solver(3, 1, 2)
    assert s.solve(p).status == qp.Status.SOLVED
    p.g = np.array([NAN, 0.0, 0.0])
    with pytest.raises(ValueError, match="g has a NaN or infinite entry"):
        s.solve(p)


def test_infinite_sides_and_lower_triangle_storage_are_allowed():
    d = small(l=np.array([-INF, -INF]), u=np.array([INF, 2.0]), x_min=np.array([-INF, -5.0, -INF]),
              x_max=np.array([INF, INF, 5.0]))
    r = qp.solve_qp(**d)
    assert r.status == qp.Status.SOLVED and r.input_error is None
    full = np.array([[2.0, 0.5, 0.0], [0.5, 1.0, 0.0], [0.0, 0.0, 3.0]])
    lower = np.tril(full)
    a, b = qp.solve_qp(**small(H=full)), qp.solve_qp(**small(H=lower))
    assert a.status == b.status == qp.Status.SOLVED
    assert np.array_equal(a.x, b.x)


@pytest.mark.parametrize("args,needle", [
    ((-1,), "qp::Solver: n = -1 is out of range [1, 2147483647]"),
    ((0,), "n = 0 is out of range"),
    ((3, -1, 0), "m_eq = -1 is out of range [0, 2147483647]"),
    ((3, 0, -4), "m_in = -4 is out of range"),
])
def test_solver_sizes_raise_value_error(args, needle):
    with pytest.raises(ValueError) as e:
        qp.Solver(*args)
    assert needle in str(e.value)


def test_unbounded_status():
    r = qp.solve_qp(H=np.zeros((2, 2)), g=np.array([1.0, -1.0]))
    assert r.status == qp.Status.UNBOUNDED
    assert r.prox_iterations < 5
    # with x >= 0 and x1 <= 3 the same cost is bounded: x = (0, 3)
    r = qp.solve_qp(H=np.zeros((2, 2)), g=np.array([1.0, -1.0]), x_min=np.zeros(2), x_max=np.array([INF, 3.0]))
    assert r.status == qp.Status.SOLVED
    assert abs(r.x[0]) < 1e-7 and abs(r.x[1] - 3.0) < 1e-7
