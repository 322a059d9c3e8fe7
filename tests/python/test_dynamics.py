# SPDX-License-Identifier: BSD-3-Clause
"""Dynamics from Python: identities between the algorithms, against numpy, and error handling."""
import os

import numpy as np
import pytest

import sinew

MODELS = os.environ.get("SINEW_MODELS_DIR", os.path.join(os.path.dirname(__file__), "..", "..", "models"))


def load(name, **kw):
    return sinew.load_urdf(os.path.join(MODELS, name), **kw)


@pytest.mark.parametrize("name,ff", [("panda.urdf", False), ("solo12.urdf", True), ("talos_reduced.urdf", True)])
def test_identities(name, ff):
    m = load(name, free_flyer=ff)
    d = sinew.Data(m)
    rng = np.random.default_rng(3)
    q = sinew.random_configuration(m, 5)
    v, a = rng.uniform(-1, 1, m.nv), rng.uniform(-1, 1, m.nv)
    tau = sinew.rnea(m, d, q, v, a)
    M = sinew.crba(m, d, q)
    h = sinew.nonlinear_effects(m, d, q, v)
    assert M.shape == (m.nv, m.nv) and np.allclose(M, M.T, atol=1e-13)
    np.testing.assert_allclose(M @ a + h, tau, atol=1e-10)
    np.testing.assert_allclose(sinew.aba(m, d, q, v, tau), a, atol=1e-8)
    np.testing.assert_allclose(sinew.forward_dynamics_crba(m, d, q, v, tau), a, atol=1e-8)
    np.testing.assert_allclose(sinew.compute_minverse(m, d, q) @ M, np.eye(m.nv), atol=1e-8)
    np.testing.assert_allclose(sinew.mass_matrix_solve(m, d, q, tau - h), np.linalg.solve(M, tau - h), atol=1e-8)
    g = sinew.generalized_gravity(m, d, q)
    np.testing.assert_allclose(sinew.coriolis_matrix(m, d, q, v) @ v, h - g, atol=1e-10)
    Md = sinew.mass_matrix_time_derivative(m, d, q, v)
    C = sinew.coriolis_matrix(m, d, q, v)
    np.testing.assert_allclose(Md - 2 * C, -(Md - 2 * C).T, atol=1e-10)
    assert sinew.kinetic_energy(m, d, q, v) == pytest.approx(0.5 * v @ M @ v, rel=1e-12)
    Ag, hg, Ig = sinew.centroidal_momentum_matrix(m, d, q, v)
    np.testing.assert_allclose(Ag @ v, hg, atol=1e-12)
    assert Ig.shape == (6, 6) and sinew.centroidal_momentum_time_variation(m, d, q, v).shape == (6,)


def test_external_wrenches_and_static_torque():
    m = load("ur5_robot.urdf")
    d = sinew.Data(m)
    q = sinew.random_configuration(m, 2)
    z = np.zeros(m.nv)
    f = np.zeros((m.njoints, 6))
    f[-1] = [0, 0, 10.0, 0, 0, 0]
    J = sinew.compute_joint_jacobians(m, d, q)
    Jl = sinew.joint_jacobian(m, d, m.njoints - 1, sinew.ReferenceFrame.LOCAL)
    expected = sinew.generalized_gravity(m, d, q) - Jl.T @ f[-1]
    np.testing.assert_allclose(sinew.static_torque(m, d, q, f), expected, atol=1e-12)
    np.testing.assert_allclose(sinew.rnea(m, d, q, z, z, f), expected, atol=1e-12)
    assert J.shape == (6, m.nv)
    with pytest.raises(ValueError, match="one row per joint"):
        sinew.rnea(m, d, q, z, z, np.zeros((2, 6)))


def test_sizes_raise_and_nan_propagates():
    m = load("panda.urdf")
    d = sinew.Data(m)
    q = sinew.neutral(m)
    with pytest.raises(ValueError):
        sinew.rnea(m, d, q, np.zeros(3), np.zeros(m.nv))
    with pytest.raises(ValueError):
        sinew.aba(m, d, q[:-1], np.zeros(m.nv), np.zeros(m.nv))
    other = sinew.Data(load("ur5_robot.urdf"))
    with pytest.raises(ValueError, match="not made for"):
        sinew.crba(m, other, q)
    qn = q.copy()
    qn[0] = np.nan
    assert not np.isfinite(sinew.rnea(m, d, qn, np.zeros(m.nv), np.zeros(m.nv))).all()
    assert not np.isfinite(sinew.aba(m, d, qn, np.zeros(m.nv), np.zeros(m.nv))).all()


def test_friction_and_armature():
    m = load("talos_reduced.urdf")
    v = np.linspace(-1, 1, m.nv)
    tf = sinew.joint_friction_torque(m, v)
    np.testing.assert_allclose(tf, -m.damping * v - m.friction * np.sign(v))
    ts = sinew.joint_friction_torque(m, v, 1e-3)
    np.testing.assert_allclose(ts, -m.damping * v - m.friction * np.tanh(v / 1e-3))
    arm = load("ur5_robot.urdf")
    sinew.set_armature(arm, 2, 100.0, 5e-5)
    assert arm.armature[2] == pytest.approx(0.5)
    d = sinew.Data(arm)
    q = sinew.random_configuration(arm, 1)
    M = sinew.crba(arm, d, q)
    plain = load("ur5_robot.urdf")
    M0 = sinew.crba(plain, sinew.Data(plain), q)
    np.testing.assert_allclose(M - M0, np.diag([0, 0, 0.5, 0, 0, 0]), atol=1e-12)
    ff = load("solo12.urdf", free_flyer=True)
    with pytest.raises(ValueError, match="1-dof"):
        sinew.set_armature(ff, 0, 10.0, 1e-4)


def test_derivatives_against_finite_differences():
    m = load("solo12.urdf", free_flyer=True)
    d = sinew.Data(m)
    rng = np.random.default_rng(8)
    q = sinew.random_configuration(m, 3)
    v, a = rng.uniform(-1, 1, m.nv), rng.uniform(-1, 1, m.nv)
    dq, dv, da = sinew.rnea_derivatives(m, d, q, v, a)
    eps = 1e-6
    fd = np.zeros((m.nv, m.nv))
    for k in range(m.nv):
        e = np.zeros(m.nv)
        e[k] = eps
        fd[:, k] = (sinew.rnea(m, d, sinew.integrate(m, q, e), v, a) - sinew.rnea(m, d, sinew.integrate(m, q, -e), v, a)) / (2 * eps)
    np.testing.assert_allclose(dq, fd, atol=1e-5 * (1 + abs(fd).max()))
    np.testing.assert_allclose(da, sinew.crba(m, d, q), atol=1e-12)
    tau = sinew.rnea(m, d, q, v, a)
    fq, fv, ftau = sinew.aba_derivatives(m, d, q, v, tau)
    np.testing.assert_allclose(fq, -np.linalg.solve(da, dq), atol=1e-7 * (1 + abs(fq).max()))
    np.testing.assert_allclose(fv, -np.linalg.solve(da, dv), atol=1e-7 * (1 + abs(fv).max()))
    np.testing.assert_allclose(ftau, np.linalg.inv(da), atol=1e-8)


def test_contact_and_impulse_dynamics():
    m = load("solo12.urdf", free_flyer=True)
    d = sinew.Data(m)
    q = sinew.random_configuration(m, 4)
    rng = np.random.default_rng(1)
    v, tau = rng.uniform(-1, 1, m.nv), rng.uniform(-2, 2, m.nv)
    feet = ["FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"]
    qdd, f, J = sinew.contact_forward_dynamics(m, d, q, v, tau, feet)
    assert f.shape == (12,) and J.shape == (12, m.nv)
    M = sinew.crba(m, d, q)
    np.testing.assert_allclose(M @ qdd + sinew.nonlinear_effects(m, d, q, v), tau + J.T @ f, atol=1e-8)
    vp, imp = sinew.impulse_dynamics(m, d, q, v, feet, restitution=0.0)
    np.testing.assert_allclose(J @ vp, 0, atol=1e-10)
    with pytest.raises(ValueError, match="contact type"):
        sinew.contact_forward_dynamics(m, d, q, v, tau, feet, type="plane")


def test_flexible_joint_energy_exchange():
    """A motor and a link joined by a spring and no damping exchange energy without loss."""
    fj = sinew.FlexibleJoint(stiffness=400.0, damping=0.0, motor_inertia=0.5)
    J_link, dt = 0.2, 1e-5
    theta, thetad, q, qd = 0.1, 0.0, 0.0, 0.0
    def energy():
        return 0.5 * fj.motor_inertia * thetad**2 + 0.5 * J_link * qd**2 + 0.5 * fj.stiffness * (theta - q) ** 2
    E0 = energy()
    for _ in range(20000):  # symplectic Euler
        ts = fj.spring_torque(theta, thetad, q, qd)
        thetad += dt * fj.motor_acceleration(0.0, ts)
        qd += dt * ts / J_link
        theta += dt * thetad
        q += dt * qd
    assert abs(energy() - E0) < 1e-3 * E0
    assert fj.spring_torque(1.0, 0.0, 0.5, 0.0) == pytest.approx(200.0)


def test_derivative_buffers_are_made_on_request():
    m = sinew.load_urdf(os.path.join(MODELS, "ur5_robot.urdf"))
    d = sinew.Data(m)
    assert not d.has_derivatives
    q = sinew.neutral(m)
    z = np.zeros(m.nv)
    fq, fv, M = sinew.rnea_derivatives(m, d, q, z, z)
    assert d.has_derivatives and fq.shape == (m.nv, m.nv)
    d2 = sinew.Data(m)
    d2.reserve_derivatives(m)
    assert d2.has_derivatives
    np.testing.assert_array_equal(sinew.forward_dynamics_derivatives(m, d2, q, z, z)[2],
                                  sinew.aba_derivatives(m, d2, q, z, z)[2])
    assert m.dof_parent[0] == -1 and all(m.dof_parent[k] < k for k in range(m.nv))
