# SPDX-License-Identifier: BSD-3-Clause
"""`sinew walk`: the JSON contract, the exit codes (0 walked, 3 fell or missed the command, 1 bad
input, 2 usage), the pages of --out."""
import base64
import json
import os
import re
import struct
import subprocess

import pytest

CLI = os.environ["SINEW_CLI"]
FIELDS = {"success", "fell", "steps_taken", "distance", "mean_speed", "max_foot_slip", "zmp_margin_min",
          "tick_us_p50", "tick_us_p99", "message"}


def run(*args):
    return subprocess.run([CLI, "walk", *args], capture_output=True, text=True, timeout=300)


def doubles(b64):
    raw = base64.b64decode(b64)
    return struct.unpack("<%dd" % (len(raw) // 8), raw)


def test_six_steps_json():
    p = run("--steps", "6", "--json")
    assert p.returncode == 0, p.stderr + p.stdout
    r = json.loads(p.stdout)
    assert FIELDS <= set(r)
    assert r["success"] is True and r["fell"] is False and r["steps_taken"] == r["steps_planned"] == 6
    assert len(r["distance"]) == 3
    assert abs(r["distance"][0] - 0.3 * 0.7 * 5) < 0.1 * 0.3 * 0.7 * 5  # v T per step but the first and the closing one
    assert 0.1 < r["mean_speed"] < 0.35 and r["max_foot_slip"] < 5e-3 and r["zmp_margin_min"] > 0
    assert 0 < r["tick_us_p50"] <= r["tick_us_p99"]
    assert isinstance(r["message"], str) and r["outputs"] == []


def test_a_push_without_step_adjustment_falls_and_exits_3():
    p = run("--push-force", "180", "--push-direction", "0,1", "--steps", "10", "--no-step-adjustment", "--json")
    assert p.returncode == 3, p.stderr + p.stdout
    r = json.loads(p.stdout)
    assert r["fell"] is True and r["success"] is False and r["steps_adjusted"] == 0
    assert r["steps_taken"] < r["steps_planned"] and "fell" in r["message"]


def test_a_speed_out_of_the_step_limits_is_one_line_error():
    p = run("--speed", "0.9,0,0")
    assert p.returncode == 1, p.stderr + p.stdout
    assert p.stderr.count("\n") == 1 and "--speed" in p.stderr and p.stdout == "", p.stderr


def test_usage_errors_exit_2():
    assert run("--bogus").returncode == 2
    assert run("--steps", "0").returncode == 2
    assert run("--speed", "0.3,0").returncode == 2
    assert run("--speed", "0.3,0,0,0.1").returncode == 2
    assert run("--push-direction", "1").returncode == 2
    assert run("--step-time", "fast").returncode == 2


def test_out_writes_the_report_and_the_replay(tmp_path):
    p = run("--steps", "3", "--json", "--out", str(tmp_path))
    assert p.returncode == 0, p.stderr + p.stdout
    r = json.loads(p.stdout)
    assert sorted(os.path.basename(o) for o in r["outputs"]) == ["replay.html", "report.html"]
    for page in ("report.html", "replay.html"):
        assert (tmp_path / page).stat().st_size > 10000
    html = (tmp_path / "report.html").read_text()
    data = json.loads(re.search(r'<script type="application/json" id="sinew-data">(.*?)</script>', html, re.S).group(1))
    (xy,) = data["xy_plots"]
    assert xy["unit"] == "mm"
    curves = {c["name"]: c for c in xy["curves"]}
    assert {"left sole, start", "right sole, start", "footsteps (as walked)", "CoM", "DCM", "DCM reference",
            "ZMP reference", "ZMP (measured)"} <= set(curves)
    com_x = doubles(curves["CoM"]["x"])
    assert com_x[-1] - com_x[0] == pytest.approx(1e3 * r["distance"][0], abs=50)  # mm
    assert "footsteps as walked" in (tmp_path / "replay.html").read_text()
