# SPDX-License-Identifier: BSD-3-Clause
"""`sinew sim`: the JSON summary fields, --set overrides, logs, a bundled robot, errors."""
import json
import os
import subprocess

import pytest

CLI = os.environ["SINEW_CLI"]
SCENES = os.path.join(os.environ["SINEW_MODELS_DIR"], "scenes")


def run(*args, check=True):
    p = subprocess.run([CLI, "sim", *args], capture_output=True, text=True, timeout=300)
    if check:
        assert p.returncode == 0, p.stderr
    return p


def scene(name):
    return os.path.join(SCENES, name)


def test_json_fields_exactly():
    out = json.loads(run(scene("resting_box.xml"), "--duration", "0.2", "--json").stdout)
    assert set(out) == {"time", "status", "steps", "wall_s", "max_penetration", "bodies"}
    assert out["status"] == "ok" and out["steps"] == 200 and abs(out["time"] - 0.2) < 1e-9
    assert out["max_penetration"] >= 0
    (box,) = out["bodies"]
    assert set(box) == {"name", "position", "quaternion", "linear_velocity", "angular_velocity"}
    assert box["name"] == "box" and abs(box["position"][2] - 0.05) < 2e-4
    assert abs(box["quaternion"][3] - 1) < 1e-9  # (x, y, z, w)


@pytest.mark.parametrize("solver", ["convex", "pgs", "lemke"])
def test_set_velocity_slides_the_box_to_the_coulomb_distance(solver):
    out = json.loads(run(scene("sliding_box.xml"), "--set", "box.linear_velocity=2,0,0", "--solver", solver,
                         "--duration", "1", "--json").stdout)
    x = out["bodies"][0]["position"][0]
    assert abs(x - 0.40775) < 0.01 * 0.40775  # v0^2 / (2 mu g)


def test_set_friction_changes_the_distance():
    out = json.loads(run(scene("sliding_box.xml"), "--set", "box.linear_velocity=2,0,0", "--set", "box.friction=1.0",
                         "--set", "floor.friction=1.0", "--solver", "pgs", "--duration", "1", "--json").stdout)
    assert abs(out["bodies"][0]["position"][0] - 0.2039) < 0.01 * 0.2039  # mu = 1


def test_bundled_robot_falls_and_comes_to_rest():
    out = json.loads(run("go2", "--solver", "pgs", "--duration", "3", "--json").stdout)
    base = next(b for b in out["bodies"] if b["name"] == "base")
    assert out["status"] == "ok"
    assert 0 < base["position"][2] < 0.5
    assert max(abs(x) for x in base["linear_velocity"] + base["angular_velocity"]) < 1e-6


def test_human_summary_and_logs(tmp_path):
    csv, log = tmp_path / "t.csv", tmp_path / "t.bin"
    p = run(scene("bouncing_ball.xml"), "--duration", "0.1", "--csv", str(csv), "--log", str(log), "--log-every", "10")
    assert "ok: t = 0.1000 s after 100 steps" in p.stdout and "ball" in p.stdout
    lines = csv.read_text().splitlines()
    assert lines[0].startswith("t,q0,") and len(lines) == 1 + 11  # the initial state and every 10th step
    data = log.read_bytes()
    assert data[:8] == b"SINEWSIM" and int.from_bytes(data[8:12], "little") == 1


def test_rk4_on_the_double_pendulum():
    out = json.loads(run(scene("double_pendulum.xml"), "--integrator", "rk4", "--duration", "0.5", "--json").stdout)
    assert out["status"] == "ok" and len(out["bodies"]) == 2


@pytest.mark.parametrize("args, words", [
    (["box.velocity=1"], ["unknown field 'velocity'"]),
    (["crate.linear_velocity=1,0,0"], ["no body 'crate'"]),
    (["box.linear_velocity=1,0"], ["three comma-separated numbers"]),
    (["floor.friction=x"], ["'x' is not a number"]),
    (["nodot"], ["NAME.FIELD=VALUE"]),
])
def test_bad_set_names_the_problem(args, words):
    p = run(scene("sliding_box.xml"), "--set", *args, check=False)
    assert p.returncode == 1
    assert len(p.stderr.strip().splitlines()) == 1
    for w in words:
        assert w in p.stderr


def test_errors():
    p = run(scene("sliding_box.xml"), "--integrator", "rk4", check=False)
    assert p.returncode == 1 and "contact-free" in p.stderr
    p = run(scene("sliding_box.xml"), "--solver", "magic", check=False)
    assert p.returncode == 1 and "unknown solver 'magic'" in p.stderr
    p = run("/nonexistent.xml", check=False)
    assert p.returncode == 1
