# SPDX-License-Identifier: BSD-3-Clause
"""sinew.report from Python: a report and a replay from numpy arrays, written as pages that are
self-contained (no http(s) src or href, no external script) and hold the data."""
import base64
import json
import os
import re

import numpy as np
import pytest

import sinew

rep = sinew.report
MODELS = os.environ.get("SINEW_MODELS_DIR", os.path.join(os.path.dirname(__file__), "..", "..", "models"))


@pytest.fixture
def web_dir(tmp_path, monkeypatch):
    """A fake bundle (the browser test runs the real one), so the pages are checked without node."""
    d = tmp_path / "web"
    d.mkdir()
    for name in ("report.bundle.js", "replay.bundle.js"):
        (d / name).write_text("window.sinewFake = 1;")
    monkeypatch.setenv("SINEW_WEB_DIR", str(d))
    return d


def page_data(html):
    m = re.search(r'<script type="application/json" id="sinew-data">(.*?)</script>', html, re.S)
    assert m, "no data block"
    return json.loads(m.group(1))


def decode(b64, dtype):
    return np.frombuffer(base64.b64decode(b64), dtype=dtype)


def assert_self_contained(html):
    assert not re.search(r"""(src|href)\s*=\s*["']?\s*(https?:)?//""", html, re.I), "external src/href"
    assert len(re.findall(r"<script", html)) == 2  # the data and the inlined bundle
    assert "window.sinewFake = 1;" in html


def test_report_from_numpy_is_self_contained_and_holds_the_data(web_dir, tmp_path):
    t = np.linspace(0.0, 1.0, 101)
    q = np.column_stack([np.sin(t), np.cos(t)])
    r = rep.Report("joint step")
    r.add_plot("Joint positions", "rad", ["q1", "q2"], t, q)
    r.add_plot("Force", "N", ["f"], t, 2.0 * t)  # 1-D: one series
    r.add_phase("approach", 0.0, 0.4)
    r.add_summary("success", "yes")
    r.add_summary("peak force", 2.0, "N")
    path = tmp_path / "report.html"
    r.write(str(path))
    html = path.read_text()
    assert_self_contained(html)
    d = page_data(html)
    assert d["title"] == "joint step" and [p["title"] for p in d["plots"]] == ["Joint positions", "Force"]
    np.testing.assert_array_equal(decode(d["plots"][0]["t"], "<f8"), t)
    np.testing.assert_allclose(decode(d["plots"][0]["series"][1]["values"], "<f4"), q[:, 1], rtol=1e-6)
    np.testing.assert_allclose(decode(d["plots"][1]["series"][0]["values"], "<f4"), 2.0 * t, rtol=1e-6)
    assert d["phases"] == [{"name": "approach", "t_start": 0.0, "t_end": 0.4}]
    assert d["summary"] == [["success", "yes"], ["peak force", "2 N"]]


def test_report_refuses_mismatched_arrays(web_dir):
    r = rep.Report("bad")
    with pytest.raises(ValueError, match="values is 3 x 2"):
        r.add_plot("p", "m", ["a", "b"], np.zeros(2), np.zeros((3, 2)))
    with pytest.raises(ValueError):
        r.add_phase("backwards", 1.0, 0.0)


def test_missing_bundle_is_an_error_naming_it(monkeypatch, tmp_path):
    monkeypatch.setenv("SINEW_WEB_DIR", str(tmp_path / "none"))
    with pytest.raises(sinew.Error, match="report.bundle.js"):
        rep.Report("x").html()


def test_replay_from_numpy_and_a_robot(web_dir, tmp_path):
    m = sinew.load_urdf(os.path.join(MODELS, "ur5_robot.urdf"))
    d = sinew.Data(m)
    r = rep.Replay("ur5", 60.0)
    first = rep.add_robot(r, m)
    ball = r.add_body("ball")
    s = rep.Shape.sphere(0.05, ball, sinew.SE3(), "#ff0000")
    s.opacity = 0.5
    r.add_shape(s)
    r.add_shape(rep.Shape.box(np.array([0.2, 0.2, 0.01])))
    q = np.zeros(m.nq)
    for k in range(1001):  # 1 s at 1 kHz
        q[1] = -0.001 * k
        sinew.forward_kinematics(m, d, q)
        ball_pose = sinew.SE3(np.eye(3), np.array([0.5, 0.0, 0.001 * k]))
        r.add_frame(1e-3 * k, list(d.oMi) + [ball_pose])  # one SE3 per body
    assert r.nframes <= 62
    path = tmp_path / "replay.html"
    r.write(str(path))
    html = path.read_text()
    assert_self_contained(html)
    data = page_data(html)
    assert len(data["bodies"]) == m.njoints + 1
    assert data["shapes"][-2]["color"] == "#ff0000" and data["shapes"][-2]["opacity"] == 0.5
    assert data["shapes"][-1]["body"] == -1
    t = decode(data["t"], "<f8")
    p = decode(data["poses"], "<f4").reshape(len(t), r.nbodies, 7)
    assert t[0] == 0.0 and t[-1] == pytest.approx(1.0)
    np.testing.assert_allclose(p[:, ball, 2], t, atol=1e-6)
    with pytest.raises(ValueError):
        r.add_frame(2.0, np.zeros((r.nbodies, 6)))


def test_replay_add_frames_in_bulk_and_se3_frames(web_dir):
    r = rep.Replay("bulk")
    a = r.add_body("a")
    r.add_shape(rep.Shape.cylinder(0.02, 0.3, a))
    t = np.arange(0.0, 0.5, 0.01)
    poses = np.zeros((len(t), 1, 7))
    poses[:, 0, 0] = t
    poses[:, 0, 6] = 1.0
    r.add_frames(t, poses)
    r.add_frame(0.6, [sinew.SE3()])
    r.add_phase("move", 0.0, 0.6)
    data = page_data(r.html())
    assert data["phases"] == [{"name": "move", "t_start": 0.0, "t_end": 0.6}]
    p = decode(data["poses"], "<f4").reshape(-1, 7)
    assert r.nframes == len(p) and p[-1, 6] == 1.0
    with pytest.raises(ValueError):
        r.add_frames(t, np.zeros((len(t), 2, 7)))
