# SPDX-License-Identifier: BSD-3-Clause
"""sinew.sim inputs checked where they enter: materials, run durations, set_state, log headers."""
import math
import os
import struct

import numpy as np
import pytest

import sinew

SCENES = os.path.join(os.environ["SINEW_MODELS_DIR"], "scenes")


def scene(name):
    return sinew.sim.load_mjcf(os.path.join(SCENES, name))


@pytest.mark.parametrize("setter", ["set_friction", "set_restitution"])
@pytest.mark.parametrize("value", [-1.0, math.nan, math.inf])
def test_material_setters_refuse_negative_and_non_finite(setter, value):
    s = scene("sliding_box.xml")
    with pytest.raises(sinew.ArgumentError, match=rf"{setter}\('box', .*\): expected a finite number >= 0"):
        getattr(s, setter)("box", value)


def test_material_setters_accept_a_valid_value():
    s = scene("sliding_box.xml")
    s.set_friction("box", 1.0)
    s.set_restitution("box", 0.5)
    sinew.sim.Simulator(s)


@pytest.mark.parametrize("duration", [-1.0, math.nan, math.inf, 1e30])
def test_run_refuses_a_bad_duration_before_any_step(duration):
    sim = sinew.sim.Simulator(scene("bouncing_ball.xml"))
    with pytest.raises(sinew.ArgumentError, match="Simulator::run: duration"):
        sim.run(duration)
    assert sim.steps == 0


def test_set_state_names_the_entry():
    sim = sinew.sim.Simulator(scene("bouncing_ball.xml"))
    q, v = np.array(sim.q), np.array(sim.v)
    bad = q.copy()
    bad[2] = math.nan
    with pytest.raises(sinew.ArgumentError, match=r"q\[2\] is nan \(joint 'ball'\)"):
        sim.set_state(bad, v)
    bad = q.copy()
    bad[3:7] = 0
    with pytest.raises(sinew.ArgumentError, match=r"the quaternion of joint 'ball', has norm 0"):
        sim.set_state(bad, v)
    bad = v.copy()
    bad[0] = math.inf
    with pytest.raises(sinew.ArgumentError, match=r"v\[0\] is inf"):
        sim.set_state(q, bad)


def test_deep_penetration_status():
    s = scene("bouncing_ball.xml")
    s.dt = 1.0
    sim = sinew.sim.Simulator(s)
    assert sim.run(3.0) == "deep penetration"
    assert "geoms 'floor' and 'ball' overlap" in sim.status_message


def test_read_log_refuses_a_header_that_contradicts_the_record_size(tmp_path):
    sim = sinew.sim.Simulator(scene("bouncing_ball.xml"))
    log = sinew.sim.TrajectoryLog(sim, 0)
    sim.step()
    log.record(sim)
    path = tmp_path / "x.bin"
    log.write_binary(str(path))
    assert sinew.sim.read_log(str(path))["nq"] == 7
    data = bytearray(path.read_bytes())
    data[16:20] = struct.pack("<I", 9)  # nq
    path.write_bytes(bytes(data))
    with pytest.raises(sinew.Error, match="header field record_size = 176 contradicts nq = 9"):
        sinew.sim.read_log(str(path))
