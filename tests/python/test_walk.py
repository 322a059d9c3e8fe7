# SPDX-License-Identifier: BSD-3-Clause
"""sinew.locomotion.walk: TALOS walking in the simulator (footsteps, DCM, whole-body control): the
distance and the yaw against the command's closed form, pushes with and without step adjustment,
the time series against each other, the footsteps as walked, the pages and bad input."""
import os

import numpy as np
import pytest

import sinew

L = sinew.locomotion
MODELS = os.environ.get("SINEW_MODELS_DIR", "models")
T = 0.7  # the default step period: 0.6 s single + 0.1 s double support


@pytest.fixture(scope="module")
def forward():
    return L.walk(robot=os.path.join(MODELS, "talos_reduced.urdf"), speed=(0.3, 0.0, 0.0), steps=6)


def test_a_short_walk_covers_the_commands_distance(forward):
    r = forward
    assert r["success"] and not r["fell"], r["message"]
    assert r["steps_planned"] == r["steps_taken"] == 6 and r["steps_adjusted"] == 0 and r["qp_failures"] == 0
    # v T per step period; the first step and the one closing the stance add nothing
    assert r["distance"][0] == pytest.approx(0.3 * T * 5, rel=0.1)
    assert abs(r["distance"][1]) < 0.02 and abs(r["distance"][2]) < 0.02
    assert r["max_foot_slip"] < 5e-3 and r["zmp_margin_min"] > 0
    assert 0 < r["tick_us_p50"] <= r["tick_us_p99"] <= r["tick_us_max"]
    assert r["ticks"] == round(r["duration"] / 1e-3)


def test_the_footsteps_as_walked(forward):
    r = forward
    steps, sides, start = r["footsteps"], r["footstep_sides"], r["start_feet"]
    assert steps.shape == (6, 3) and start.shape == (2, 3)
    assert sides == ["left", "right", "left", "right", "left", "right"] or \
        sides == ["right", "left", "right", "left", "right", "left"]
    assert np.all(np.diff(steps[:, 0]) >= -1e-12)  # forward only
    # the plan ends with the feet side by side: the middle of the last two steps is `commanded` away
    last = {s: p for s, p in zip(sides, steps)}
    middle = 0.5 * (last["left"] + last["right"]) - 0.5 * (start[0] + start[1])
    assert np.allclose(middle[:2], r["commanded"][:2], atol=1e-9)
    assert abs(last["left"][1] - last["right"][1]) == pytest.approx(abs(start[0][1] - start[1][1]), abs=1e-9)


def test_the_time_series_agree(forward):
    r = forward
    t, com, dcm = r["t"], r["com"], r["dcm"]
    n = len(t)
    assert n == r["ticks"] // 10 and com.shape == (n, 3)
    for key in ("dcm", "dcm_ref", "zmp", "zmp_ref", "zmp_cmd", "contact"):
        assert r[key].shape == (n, 2), key
    assert np.allclose(np.diff(t), 0.01)
    # the DCM is the CoM plus its velocity over omega = sqrt(g / z) (the LIP of the start height),
    # the velocity by central differences over 10 ms (a 10 % error on omega would leave over 1 cm)
    omega = np.sqrt(9.81 / (com[0, 2] - r["ground_z"]))
    v = (com[2:, :2] - com[:-2, :2]) / (t[2:] - t[:-2])[:, None]
    predicted = com[1:-1, :2] + v / omega
    assert np.max(np.linalg.norm(predicted - dcm[1:-1], axis=1)) < 2e-3
    # the DCM follows its reference (max_dcm_error counts from the end of the 0.5 s hold), and moves
    # forward with the walk
    after_hold = t - 1e-3 > 0.5 + 1e-9  # t: the end of the tick that sampled the state
    assert np.max(np.linalg.norm(dcm - r["dcm_ref"], axis=1)[after_hold]) <= r["max_dcm_error"] + 1e-12
    assert dcm[-1, 0] - dcm[0, 0] == pytest.approx(r["distance"][0], abs=0.05)
    # the measured ZMP stays in the soles in contact (NaN while they carry under a fifth of the weight)
    valid = ~np.isnan(r["zmp"][:, 0])
    assert valid.sum() > 0.9 * n
    assert np.nanmin(r["zmp_margin"]) >= r["zmp_margin_min"] - 1e-12 and r["zmp_margin_min"] > 0
    # single supports: one contact at a time, as many lift-offs per sole as it has steps
    single = r["contact"].sum(axis=1) == 1
    assert single.any() and r["contact"][0].all() and r["contact"][-1].all()
    lifts = np.sum(np.diff(r["contact"].astype(int), axis=0) == -1, axis=0)
    assert list(lifts) == [r["footstep_sides"].count("left"), r["footstep_sides"].count("right")]


def test_a_turning_walk_turns_by_the_commands_yaw():
    r = L.walk(speed=(0.1, 0.0, 0.3), steps=6, record=False)
    assert r["success"], r["message"]
    # omega T per step period but the first one's and the closing one's
    assert r["distance"][2] == pytest.approx(0.3 * T * 5, rel=0.1)
    assert r["commanded"][2] == pytest.approx(0.3 * T * 5, rel=0.02)
    assert len(r["t"]) == 0 and r["com"].shape == (0, 3)  # nothing recorded


def test_segments_chain():
    r = L.walk(speed=[(0.2, 0.0, 0.0), (0.0, 0.1, 0.0)], steps=[4, 4], record=False)
    assert r["success"], r["message"]
    assert r["steps_planned"] == 8
    assert r["distance"][0] > 0.2 and r["distance"][1] > 0.1


@pytest.mark.parametrize("direction", [(0.0, 1.0), (0.0, -1.0)])
def test_step_adjustment_is_what_saves_a_180_n_push(direction):
    kw = dict(steps=10, push_force=180.0, push_direction=direction, record=False)
    with_ = L.walk(**kw)
    assert with_["success"] and not with_["fell"], with_["message"]
    assert with_["steps_adjusted"] >= 1
    without = L.walk(step_adjustment=False, **kw)
    assert without["fell"] and not without["success"]
    assert without["steps_adjusted"] == 0 and without["steps_taken"] < without["steps_planned"]


def test_out_writes_the_pages(tmp_path):
    r = L.walk(steps=2, record=False, out=tmp_path)
    assert r["success"], r["message"]
    assert sorted(os.path.basename(p) for p in r["outputs"]) == ["replay.html", "report.html"]
    for page in ("report.html", "replay.html"):
        assert (tmp_path / page).stat().st_size > 10000
    assert len(r["t"]) > 0  # the pages need the series: recorded whatever `record` says


@pytest.mark.parametrize("kwargs,name", [
    (dict(speed=(0.9, 0.0, 0.0)), "speed"),
    (dict(speed=(0.0, 0.0, 1.0)), "omega_z"),
    (dict(speed=(float("nan"), 0.0, 0.0)), "speed"),
    (dict(speed=(0.3, 0.0)), "speed"),
    (dict(speed=[(0.3, 0.0, 0.0)] * 2, steps=[2, 2, 2]), "speed and steps"),
    (dict(steps=0), "steps"),
    (dict(steps="six"), "steps"),
    (dict(step_time=0.15), "step_time"),
    (dict(step_time=0.5, double_support=0.45), "double_support"),
    (dict(step_height=0.5), "step_height"),
    (dict(push_force=-1.0), "push_force"),
    (dict(push_force=100.0, push_direction=(0.0, 0.0)), "push_direction"),
    (dict(push_direction=(1.0,)), "push_direction"),
    (dict(push_time=-1.0), "push_time"),
    (dict(push_duration=-0.1), "push_duration"),
    (dict(width=2.0), "width"),
    (dict(robot="no_such_robot"), "robot"),
    (dict(left_foot="no_such_sole"), "no_such_sole"),
])
def test_bad_input_raises_naming_the_argument(kwargs, name):
    with pytest.raises(ValueError, match=name) as e:
        L.walk(steps=kwargs.pop("steps", 2), record=False, **kwargs)
    assert isinstance(e.value, sinew.ArgumentError)
    assert "--" not in str(e.value)  # the keyword's name, not the command line's option


def test_docstring():
    doc = L.walk.__doc__
    for word in ("speed", "steps", "push_force", "step_adjustment", "record", "out", "ValueError"):
        assert word in doc
