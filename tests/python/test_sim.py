# SPDX-License-Identifier: BSD-3-Clause
"""sinew.sim from Python: load a scene, step, read the state and contacts, logs."""
import math
import os

import numpy as np
import pytest

import sinew

SCENES = os.path.join(os.environ["SINEW_MODELS_DIR"], "scenes")


def scene(name, **kw):
    return sinew.sim.load_mjcf(os.path.join(SCENES, name), **kw)


def test_free_fall_is_exact_semi_implicit_euler():
    s = scene("bouncing_ball.xml")
    assert s.body_names == ["ball"] and s.nq == 7 and s.nv == 6
    sim = sinew.sim.Simulator(s)
    for _ in range(200):
        assert sim.step() == "running"
    n, dt = 200, 1e-3
    st = sim.body_state("ball")
    assert st["position"][2] == pytest.approx(1.05 - 9.81 * dt * dt * n * (n + 1) / 2, abs=1e-12)
    assert st["linear_velocity"][2] == pytest.approx(-9.81 * n * dt, abs=1e-12)
    np.testing.assert_allclose(st["quaternion"], [0, 0, 0, 1])
    assert sim.time == pytest.approx(0.2)


def test_sliding_box_stops_at_the_coulomb_distance():
    s = scene("sliding_box.xml")
    s.solver = "pgs"
    s.set_body_velocity("box", [2.0, 0, 0], [0, 0, 0])
    sim = sinew.sim.Simulator(s)
    assert sim.run(1.0) == "running"
    x = sim.body_state(0)["position"][0]
    assert x == pytest.approx(4.0 / (2 * 0.5 * 9.81), rel=0.01)
    cs = sim.contacts
    assert len(cs) == 4
    total = sum(c["force"] for c in cs)
    assert total[2] == pytest.approx(9.81, rel=1e-6)  # at rest: the contacts carry the weight


def test_keyframe_actuators_and_energy():
    s = scene("go2_collision.xml", keyframe="home")
    assert s.q0[2] == pytest.approx(0.27)
    assert len(s.actuator_names) == 12
    s.contacts_enabled = False
    sim = sinew.sim.Simulator(s)
    sim.step(np.zeros(12))
    with pytest.raises(ValueError):
        sim.step(np.zeros(3))
    p = sinew.sim.Simulator(scene("double_pendulum.xml"))
    e0 = p.energy()
    assert e0 == pytest.approx(39.24)
    p.run(1.0)
    assert abs(p.energy() - e0) < 0.05 * 14.715


def test_divergence_status_and_errors():
    sim = sinew.sim.Simulator(scene("double_pendulum.xml"))
    sim.joint_torque = np.array([math.nan, 0.0])
    assert sim.step() == "non-finite state"
    assert "step 1" in sim.status_message
    with pytest.raises(ValueError):
        sim.body_state("nobody")
    s = scene("sliding_box.xml")
    with pytest.raises(ValueError):
        s.solver = "magic"
    with pytest.raises(Exception, match="tendon|No such|not"):
        sinew.sim.load_mjcf("/nonexistent.xml")


def test_binary_log_round_trip(tmp_path):
    sim = sinew.sim.Simulator(scene("resting_box.xml"))
    log = sinew.sim.TrajectoryLog(sim, 4)
    for _ in range(10):
        sim.step()
        log.record(sim)
    assert len(log) == 10
    path = str(tmp_path / "t.bin")
    log.write_binary(path)
    f = sinew.sim.read_log(path)
    assert f["version"] == 1 and f["nq"] == 7 and f["bodies"] == ["box"]
    assert f["records"].shape == (10, 1 + 7 + 6 + 7 + 1 + 9 * 4)
    assert f["records"][-1, 0] == pytest.approx(0.01)
    np.testing.assert_array_equal(f["records"][-1, 1:8], sim.q)


def test_urdf_scene():
    s = sinew.sim.scene_from_urdf(os.path.join(os.environ["SINEW_MODELS_DIR"], "go2.urdf"), height=0.4)
    assert s.geom_names[0] == "ground" and s.q0[2] == pytest.approx(0.4)
    assert s.warnings  # meshes approximated
