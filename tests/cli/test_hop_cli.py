# SPDX-License-Identifier: BSD-3-Clause
"""`sinew hop`: the JSON contract, the exit codes (0 hopped and tracked, 3 fell or missed a speed,
2 usage), the one-line messages naming the option and its range, the pages of --out; the Python
binding returns the same fields."""
import json
import math
import os
import re
import subprocess

import pytest

CLI = os.environ["SINEW_CLI"]
FIELDS = {"stable", "hops", "segments", "pitch_max", "height_error", "lowest_trackable_speed"}
SEGMENT_FIELDS = {"speed_command", "speed_mean", "hops_to_track"}


def run(*args):
    return subprocess.run([CLI, "hop", *args], capture_output=True, text=True, timeout=300)


def test_speed_steps_json_fields_and_acceptance():
    p = run("--speeds", "0,0.5,1.0", "--segment", "10", "--json")
    assert p.returncode == 0, p.stderr + p.stdout
    r = json.loads(p.stdout)
    assert FIELDS <= set(r)
    assert r["stable"] is True and r["hops"] > 20
    assert [s["speed_command"] for s in r["segments"]] == [0.0, 0.5, 1.0]
    for s in r["segments"]:
        assert SEGMENT_FIELDS <= set(s)
        assert 1 <= s["hops_to_track"] <= 10
        assert abs(s["speed_mean"] - s["speed_command"]) <= 0.2
    assert 0 <= r["pitch_max"] <= 0.1
    assert 0 <= r["height_error"] <= 0.1
    # the sweep ran: the lowest trackable speed is one of its speeds, and every swept speed from it up tracked
    v = r["lowest_trackable_speed"]
    assert v is not None and 0.05 <= v <= 0.5
    assert all(p["tracked"] for p in r["sweep"] if p["speed"] >= v - 1e-9)


def test_in_place_other_height_and_segment():
    p = run("--speeds", "0", "--segment", "20", "--height", "0.25", "--no-sweep", "--json")
    assert p.returncode == 0, p.stderr + p.stdout
    r = json.loads(p.stdout)
    assert r["stable"] and r["lowest_trackable_speed"] is None and r["sweep"] == []
    assert abs(r["segments"][0]["speed_mean"]) < 0.05
    assert r["height_error"] <= 0.1 and abs(r["height_mean"] - 0.25) < 0.025
    # a hop lasts the stance and the flight of 2 sqrt(2 h / g)
    assert r["hops"] == pytest.approx(20 / (0.42 + 2 * math.sqrt(2 * 0.25 / 9.81)), rel=0.2)


def test_a_fall_exits_3():
    p = run("--speeds", "2", "--height", "0.4", "--no-sweep", "--json")
    assert p.returncode == 3, p.stderr + p.stdout
    r = json.loads(p.stdout)
    assert r["stable"] is False and "fell" in r["message"]


@pytest.mark.parametrize("args,option", [
    (["--speeds", "-0.1"], "--speeds"),
    (["--speeds", "0,nan"], "--speeds"),
    (["--speeds", "inf"], "--speeds"),
    (["--speeds", "0,2.5"], "--speeds"),
    (["--segment", "0"], "--segment"),
    (["--segment", "-3"], "--segment"),
    (["--segment", "nan"], "--segment"),
    (["--height", "0.01"], "--height"),
    (["--height", "0.9"], "--height"),
    (["--height", "nan"], "--height"),
])
def test_bad_values_are_one_line_usage_errors(args, option):
    p = run(*args, "--no-sweep")
    assert p.returncode == 2, p.stderr + p.stdout
    assert p.stdout == "" and p.stderr.count("\n") == 1, p.stderr
    assert option in p.stderr and re.search(r"[\[(][-0-9.]+, [0-9.]+\]", p.stderr), p.stderr


def test_usage_errors_exit_2():
    assert run("--bogus").returncode == 2
    assert run("--speeds", "fast").returncode == 2
    assert run("--height").returncode == 2


def test_out_writes_the_report_and_the_replay(tmp_path):
    p = run("--speeds", "0,0.5", "--segment", "8", "--no-sweep", "--json", "--out", str(tmp_path))
    assert p.returncode == 0, p.stderr + p.stdout
    r = json.loads(p.stdout)
    assert sorted(os.path.basename(o) for o in r["outputs"]) == ["replay.html", "report.html"]
    for page in ("report.html", "replay.html"):
        assert (tmp_path / page).stat().st_size > 10000
    html = (tmp_path / "report.html").read_text()
    data = json.loads(re.search(r'<script type="application/json" id="sinew-data">(.*?)</script>', html, re.S).group(1))
    titles = " ".join(p["title"] for p in data["plots"])
    assert "Ground force on the foot" in titles and "Gait diagram" in titles
    (xy,) = data["xy_plots"]
    assert {c["name"] for c in xy["curves"]} >= {"body centre of mass", "footholds"}
    assert len(data["phases"]) == r["hops"]  # one stance band per hop


def test_python_binding_returns_the_same_fields():
    sinew = pytest.importorskip("sinew")
    r = sinew.locomotion.hop(speeds=[0.0, 0.5], segment=6.0, height=0.15, sweep=False)
    assert FIELDS <= set(r) and r["stable"]
    p = json.loads(run("--speeds", "0,0.5", "--segment", "6", "--no-sweep", "--json").stdout)
    assert r["hops"] == p["hops"] and r["pitch_max"] == pytest.approx(p["pitch_max"], abs=1e-12)
    assert [s["hops_to_track"] for s in r["segments"]] == [s["hops_to_track"] for s in p["segments"]]
    with pytest.raises(ValueError, match="speeds"):
        sinew.locomotion.hop(speeds=[-1.0], sweep=False)
    with pytest.raises(ValueError, match="HopperOptions::height"):
        o = sinew.locomotion.HopperOptions()
        o.height = -1.0
        sinew.locomotion.RaibertHopper(o)
