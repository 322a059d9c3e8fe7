# SPDX-License-Identifier: BSD-3-Clause
"""The Python module: same results as the C++ API, numpy in and out, errors as exceptions."""
import os

import numpy as np
import pytest

import sinew

MODELS = os.environ.get("SINEW_MODELS_DIR", os.path.join(os.path.dirname(__file__), "..", "..", "models"))


def model(name, **kw):
    return sinew.load_urdf(os.path.join(MODELS, name), **kw)


def test_load_and_sizes():
    m = model("panda.urdf")
    assert (m.nq, m.nv) == (9, 9)
    assert m.joint_names[0] == "universe"
    assert "panda_hand" in m.frame_names
    ff = model("solo12.urdf", free_flyer=True)
    assert (ff.nq, ff.nv) == (19, 18)
    assert ff.joints[1].type == "free_flyer"
    assert m.mimics == [("panda_finger_joint2", "panda_finger_joint1", 1.0, 0.0)]


def test_forward_kinematics_matches_poe_product():
    """FK of the tool frame equals the product of exponentials built from the model's own screws."""
    m = model("ur5_robot.urdf")
    d = sinew.Data(m)
    screws, home = sinew.poe_from_model(m, "tool0")
    rng = np.random.default_rng(0)
    for _ in range(20):
        q = rng.uniform(-np.pi, np.pi, 6)
        sinew.forward_kinematics(m, d, q)
        M = sinew.frame_placement(m, d, "tool0")
        T = np.eye(4)
        for S, qi in zip(screws, q):
            T = T @ sinew.exp6(S * qi).homogeneous()
        T = T @ home.homogeneous()
        np.testing.assert_allclose(M.homogeneous(), T, atol=1e-12)


def test_jacobian_against_finite_differences():
    m = model("talos_reduced.urdf", free_flyer=True)
    d = sinew.Data(m)
    q = sinew.random_configuration(m, 3)
    sinew.compute_joint_jacobians(m, d, q)
    f = m.frame_id("left_sole_link")
    J = sinew.frame_jacobian(m, d, f, sinew.ReferenceFrame.LOCAL)
    assert J.shape == (6, m.nv)
    sinew.forward_kinematics(m, d, q)
    M0 = sinew.frame_placement(m, d, f)
    h = 1e-6
    for k in range(m.nv):
        e = np.zeros(m.nv)
        e[k] = h
        sinew.forward_kinematics(m, d, sinew.integrate(m, q, e))
        Mp = sinew.frame_placement(m, d, f)
        sinew.forward_kinematics(m, d, sinew.integrate(m, q, -e))
        Mm = sinew.frame_placement(m, d, f)
        fd = (sinew.log6(M0.inverse() * Mp) - sinew.log6(M0.inverse() * Mm)) / (2 * h)
        np.testing.assert_allclose(J[:, k], fd, atol=1e-7)
    Jc = sinew.compute_frame_jacobian(m, sinew.Data(m), q, f, sinew.ReferenceFrame.LOCAL)
    np.testing.assert_allclose(Jc, J, atol=1e-13)


def test_configuration_space_roundtrip():
    m = model("go2.urdf", free_flyer=True)
    q0 = sinew.random_configuration(m, 1)
    v = np.linspace(-1, 1, m.nv)
    q1 = sinew.integrate(m, q0, v)
    np.testing.assert_allclose(sinew.difference(m, q0, q1), v, atol=1e-10)
    assert sinew.is_normalized(m, q1)
    np.testing.assert_allclose(np.linalg.norm(q1[3:7]), 1.0, atol=1e-14)
    assert sinew.neutral(m)[6] == 1.0  # quaternion (x, y, z, w): w last


def test_center_of_mass_velocity_and_jacobian():
    m = model("simple_humanoid_classical.urdf", free_flyer=True)
    d = sinew.Data(m)
    q = sinew.random_configuration(m, 5)
    v = np.cos(np.arange(m.nv))
    c = sinew.center_of_mass(m, d, q, v)
    vc = d.vcom
    Jc = sinew.jacobian_center_of_mass(m, d, q)
    np.testing.assert_allclose(Jc @ v, vc, atol=1e-12)
    assert c.shape == (3,)


def test_analysis():
    J = np.random.default_rng(1).normal(size=(6, 7))
    s = np.linalg.svd(J, compute_uv=False)
    assert sinew.manipulability(J) == pytest.approx(np.prod(s), rel=1e-10)
    assert sinew.condition_number(J) == pytest.approx(s[0] / s[-1], rel=1e-8)
    axes, lengths = sinew.manipulability_ellipsoid(J)
    np.testing.assert_allclose(lengths, s, rtol=1e-8)
    m = model("ur5_robot.urdf")
    d = sinew.Data(m)
    sinew.compute_joint_jacobians(m, d, np.array([0.3, -0.7, 0.0, -0.9, 1.2, 0.4]))
    assert sinew.classify_singularity(m, d, "tool0")["type"] == "boundary"


def test_spatial_functions():
    w = np.array([0.3, -0.2, 0.9])
    np.testing.assert_allclose(sinew.log3(sinew.exp3(w)), w, atol=1e-14)
    xi = np.array([0.1, 0.2, 0.3, 0.4, -0.5, 0.6])
    np.testing.assert_allclose(sinew.log6(sinew.exp6(xi)), xi, atol=1e-13)
    R = sinew.exp3(w)
    q = sinew.quaternion_from_matrix(R)
    np.testing.assert_allclose(sinew.matrix_from_quaternion(q), R, atol=1e-14)
    np.testing.assert_allclose(sinew.xyzw_to_wxyz(q)[0], q[3])


def test_errors_are_python_exceptions():
    m = model("ur5_robot.urdf")
    d = sinew.Data(m)
    with pytest.raises(ValueError, match="nq = 6"):
        sinew.forward_kinematics(m, d, np.zeros(5))
    with pytest.raises(ValueError, match="unknown frame 'nope'"):
        sinew.frame_placement(m, d, "nope")
    with pytest.raises(sinew.ModelError, match="missing.urdf"):
        sinew.load_urdf("/tmp/missing.urdf")
    with pytest.raises(sinew.ModelError, match="joint 'j'"):
        sinew.load_urdf_string('<robot name="r"><link name="a"/><link name="b"/>'
                               '<joint name="j" type="revolute"><parent link="a"/><child link="b"/>'
                               '<axis xyz="0 0 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint></robot>')
    with pytest.raises(ValueError):
        sinew.forward_kinematics(m, sinew.Data(model("panda.urdf")), np.zeros(6))


def test_dh_builder_from_python():
    pi = np.pi
    rows = [[0, pi / 2, 0.089159, 0], [-0.425, 0, 0, 0], [-0.39225, 0, 0, 0],
            [0, pi / 2, 0.10915, 0], [0, -pi / 2, 0.09465, 0], [0, 0, 0.0823, 0]]
    dh = sinew.build_dh(rows, sinew.DHConvention.STANDARD)
    d = sinew.Data(dh)
    sinew.forward_kinematics(dh, d, np.zeros(6))
    # UR5 home pose of the flange in DH: x = a2 + a3, y = -(d4 + d6), z = d1 - d5
    np.testing.assert_allclose(sinew.frame_placement(dh, d, "flange").translation,
                               [-0.425 - 0.39225, -(0.10915 + 0.0823), 0.089159 - 0.09465], atol=1e-12)
