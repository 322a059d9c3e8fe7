# SPDX-License-Identifier: BSD-3-Clause
"""sinew.contact from Python: collision of geoms, contact dicts, filters, friction cones."""
import math

import numpy as np
import pytest

import sinew

ct = sinew.contact


def identity():
    return sinew.SE3(np.eye(3), np.zeros(3))


def at(x, y, z):
    return sinew.SE3(np.eye(3), np.array([x, y, z]))


def test_box_on_plane_gives_four_corners():
    ground = ct.Geom(ct.Shape.PLANE)
    box = ct.Geom(ct.Shape.BOX, [0.05, 0.05, 0.05], body=1)
    w = ct.CollisionWorld([ground, box], max_contacts=16)
    cs = w.detect_poses([identity(), at(0.1, 0.0, 0.049)])
    assert len(cs) == 4
    for c in cs:
        assert c["depth"] == pytest.approx(0.001, abs=1e-12)
        np.testing.assert_allclose(c["normal"], [0, 0, 1], atol=1e-12)
        assert abs(abs(c["position"][0] - 0.1) - 0.05) < 1e-12
        assert c["position"][2] == pytest.approx(-0.0005, abs=1e-12)
        f = c["frame"]
        np.testing.assert_allclose(f.T @ f, np.eye(3), atol=1e-12)
        assert np.linalg.det(f) == pytest.approx(1.0)
    assert not w.overflowed


def test_overflow_and_exclusion():
    ground = ct.Geom(ct.Shape.PLANE)
    boxes = [ct.Geom(ct.Shape.BOX, [0.05, 0.05, 0.05], body=k + 1) for k in range(3)]
    poses = [identity()] + [at(0.2 * k, 0, 0.049) for k in range(3)]
    w = ct.CollisionWorld([ground] + boxes, max_contacts=5)
    assert len(w.detect_poses(poses)) == 5 and w.overflowed
    w2 = ct.CollisionWorld([ground] + boxes, max_contacts=64)
    w2.exclude_body_pair(0, 2)
    assert len(w2.detect_poses(poses)) == 8
    with pytest.raises(ValueError):
        ct.CollisionWorld([ct.Geom(ct.Shape.SPHERE, [-1.0, 0, 0])])


def test_convex_mesh_against_box():
    v = np.array([[sx, sy, sz] for sx in (-0.05, 0.05) for sy in (-0.05, 0.05) for sz in (-0.05, 0.05)])
    mesh = ct.ConvexMesh("cube", v)
    table = ct.Geom(ct.Shape.BOX, [0.3, 0.3, 0.05], body=1)
    cube = ct.Geom(ct.Shape.CONVEX, body=2, mesh=0)
    w = ct.CollisionWorld([table, cube], [mesh])
    cs = w.detect_poses([identity(), identity(), at(0.0, 0.0, 0.098)])
    assert len(cs) == 4
    assert max(c["depth"] for c in cs) == pytest.approx(0.002, abs=1e-9)


def test_friction_cones():
    mu = 0.5
    p = ct.friction_pyramid(mu, 4)
    g, a = p["generators"], p["facet_normals"]
    assert g.shape == (4, 3) and a.shape == (4, 3)
    np.testing.assert_allclose(np.linalg.norm(a, axis=1), 1.0)
    for i in range(4):
        assert np.hypot(g[i, 1], g[i, 2]) == pytest.approx(mu * g[i, 0])
        assert a[i] @ g[i] == pytest.approx(0.0, abs=1e-14)
    assert ct.inscribed_friction(mu, 4) == pytest.approx(mu / math.sqrt(2))
    circ = ct.friction_pyramid(mu, 8, ct.PyramidFit.CIRCUMSCRIBED)
    assert circ["inscribed_mu"] == pytest.approx(mu)
    f = ct.project_friction_cone(np.array([0.0, 1.0, 0.0]), 1.0)
    np.testing.assert_allclose(f, [0.5, 0.5, 0.0], atol=1e-15)
    U = ct.contact_wrench_cone(0.1, 0.05, 0.7)
    assert U.shape == (16, 6)
    # a force at the centre is inside, a force beyond an edge is not
    assert (U @ np.array([0, 0, 1.0, 0, 0, 0])).max() <= 0
    assert (U @ np.array([0, 0, 1.0, 0.0, -0.11, 0])).max() > 0
