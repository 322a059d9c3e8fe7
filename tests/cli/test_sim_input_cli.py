# SPDX-License-Identifier: BSD-3-Clause
"""`sinew sim`: every input checked where it enters. Each reproducer's exact exit code and its
one-line message: durations and steps, deep penetration (exit 3), non-finite scene data and
--set values, per-joint solreflimit (a warning on stderr) and <size nconmax>."""
import json
import os
import subprocess

import pytest

CLI = os.environ["SINEW_CLI"]
SCENES = os.path.join(os.environ["SINEW_MODELS_DIR"], "scenes")


def sim(*args, cwd=None):
    return subprocess.run([CLI, "sim", *args], capture_output=True, text=True, timeout=300, cwd=cwd)


def scene(name):
    return os.path.join(SCENES, name)


def one_line_error(p, code, message):
    """The run exited with `code` and printed exactly `message` (after "sinew: error: ") on stderr."""
    assert p.returncode == code, (p.returncode, p.stdout, p.stderr)
    lines = p.stderr.strip().splitlines()
    assert lines == ["sinew: error: " + message], p.stderr


@pytest.mark.parametrize("args, message", [
    (["--duration", "inf"], "--duration inf: expected a finite number of seconds >= 0"),
    (["--duration", "-1"], "--duration -1: expected a finite number of seconds >= 0"),
    (["--duration", "nan"], "--duration nan: expected a finite number of seconds >= 0"),
    (["--duration", "1e30"], "--duration 1e+30 at --dt 0.001 is 1e+33 steps: at most 1e+09 (sim::kMaxRunSteps)"),
    (["--dt", "1e-300", "--duration", "1e-6"],
     "--duration 1e-06 at --dt 1e-300 is 1e+294 steps: at most 1e+09 (sim::kMaxRunSteps)"),
    (["--dt", "0"], "--dt 0: expected a finite number of seconds > 0"),
    (["--dt", "-0.001"], "--dt -0.001: expected a finite number of seconds > 0"),
    (["--dt", "nan"], "--dt nan: expected a finite number of seconds > 0"),
    (["--dt", "inf"], "--dt inf: expected a finite number of seconds > 0"),
])
def test_bad_duration_or_step(args, message):
    p = sim(scene("bouncing_ball.xml"), *args)
    one_line_error(p, 1, message)
    assert p.stdout == ""


def test_a_short_step_within_the_bound_runs():
    out = json.loads(sim(scene("bouncing_ball.xml"), "--dt", "1e-5", "--duration", "0.01", "--json").stdout)
    assert out["status"] == "ok" and out["steps"] == 1000


def test_ball_at_a_one_second_step_is_deep_penetration():
    p = sim(scene("bouncing_ball.xml"), "--dt", "1", "--duration", "3", "--json")
    one_line_error(p, 3, "simulation stopped: deep penetration at step 2 (t = 2 s): geoms 'floor' and 'ball' overlap "
                         "by 8.81 m (bound 0.1 m: SimOptions::max_penetration_ratio 2 of 0.05 m)")
    out = json.loads(p.stdout)  # the summary is still a single JSON document
    assert out["status"].startswith("deep penetration at step 2") and out["steps"] == 1


def test_box_thrown_at_a_million_metres_per_second_is_deep_penetration():
    p = sim(scene("resting_box.xml"), "--set", "box.linear_velocity=0,0,-1e6", "--duration", "0.01")
    one_line_error(p, 3, "simulation stopped: deep penetration at step 2 (t = 0.002 s): geoms 'floor' and 'box' overlap "
                         "by 1000 m (bound 0.1 m: SimOptions::max_penetration_ratio 2 of 0.05 m)")


@pytest.mark.parametrize("name", sorted(f for f in os.listdir(SCENES) if f.endswith(".xml")))
def test_every_bundled_scene_runs_at_its_own_settings(name):
    out = json.loads(sim(scene(name), "--duration", "3", "--json").stdout)
    assert out["status"] == "ok", out["status"]
    assert out["max_penetration"] < 0.044  # below the smallest bound of every scene (the Go2's 22 mm feet, x 2)


BALL = """<mujoco><worldbody><geom name="floor" type="plane" size="0 0 1"/>
  <body name="ball" pos="{pos}"><freejoint/><geom name="ball" type="sphere" size="0.05"/></body></worldbody></mujoco>"""


def test_non_finite_mjcf_number_is_refused_and_stdout_stays_clean(tmp_path):
    f = tmp_path / "nan_ball.xml"
    f.write_text(BALL.format(pos="nan 0 0"))
    p = sim(str(f), "--json", cwd=tmp_path)
    one_line_error(p, 1, f"{f}: <body> 'ball' (line 2): pos=\"nan 0 0\": 'nan' is not a finite number")
    assert p.stdout == ""  # no MuJoCo warning on stdout
    assert not (tmp_path / "MUJOCO_LOG.TXT").exists()  # nor in MuJoCo's log file in the working directory


def test_mujoco_compiler_error_is_one_line(tmp_path):
    f = tmp_path / "bad_pos.xml"
    f.write_text(BALL.format(pos="0 0 1nan"))  # not a number at all: MuJoCo's own refusal
    one_line_error(sim(str(f), cwd=tmp_path), 1,
                   f"{f}: MuJoCo compiler: XML Error: problem reading attribute 'pos' Element 'body', line 2")


@pytest.mark.parametrize("setting, message", [
    ("box.friction=nan", "--set box.friction: 'nan' is not a finite number"),
    ("box.friction=-1", "--set box.friction: expected one finite number >= 0, got '-1'"),
    ("box.restitution=nan", "--set box.restitution: 'nan' is not a finite number"),
    ("box.restitution=1e999", "--set box.restitution: '1e999' is not a finite number"),
    ("box.solref=inf,inf", "--set box.solref: 'inf' is not a finite number"),
    ("box.linear_velocity=nan,0,0", "--set box.linear_velocity: 'nan' is not a finite number"),
])
def test_non_finite_set_is_refused(setting, message):
    one_line_error(sim(scene("sliding_box.xml"), "--set", setting), 1, message)


HINGE = """<mujoco><option><flag contact="disable"/></option><worldbody>
  <body name="arm"><joint name="{j1}" axis="0 1 0" limited="true" range="-0.1 0.1" {attrs}/>
    <geom type="capsule" fromto="0 0 0 0.5 0 0" size="0.02" mass="1"/>
    <body pos="0.5 0 0"><joint name="{j2}" axis="0 1 0" limited="true" range="-0.1 0.1" {attrs}/>
      <geom type="capsule" fromto="0 0 0 0.5 0 0" size="0.02" mass="1"/></body></body></worldbody></mujoco>"""


def test_solreflimit_is_warned_once_per_joint_on_stderr(tmp_path):
    f = tmp_path / "hinge.xml"
    f.write_text(HINGE.format(j1="a", j2="b", attrs='solreflimit="0.5 1"'))
    p = sim(str(f), "--duration", "0.1", "--json")
    assert p.returncode == 0, p.stderr
    assert p.stderr.strip().splitlines() == [
        f"sinew: warning: {f}: joint '{j}' of body '{b}': solreflimit is not supported and is ignored (solreflimit 0.5 1): "
        "limits use SimOptions::limit_time_constant 0.02 and limit_damping_ratio 1" for j, b in (("a", "arm"), ("b", "body2"))]
    json.loads(p.stdout)
    f.write_text(HINGE.format(j1="a", j2="b", attrs=""))
    p = sim(str(f), "--duration", "0.1", "--json")
    assert p.returncode == 0 and p.stderr == ""


def stack(n, size=""):
    bodies = "".join(f'<body name="b{k}" pos="0 0 {0.05 + 0.1 * k:.2f}"><freejoint/>'
                     f'<geom type="box" size="0.05 0.05 0.05" mass="1"/></body>' for k in range(n))
    return f'<mujoco>{size}<worldbody><geom name="floor" type="plane" size="0 0 1"/>{bodies}</worldbody></mujoco>'


def test_nconmax_raises_the_contact_capacity(tmp_path):
    f = tmp_path / "stack30.xml"
    f.write_text(stack(30))
    p = sim(str(f), "--duration", "0.02")
    one_line_error(p, 1, "simulation stopped: too many contacts at step 8 (t = 0.016 s) (beyond SimOptions::max_contacts)")
    f.write_text(stack(30, '<size nconmax="200"/>'))
    out = json.loads(sim(str(f), "--duration", "0.02", "--json").stdout)
    assert out["status"] == "ok" and out["steps"] == 10  # MuJoCo's default step, 2 ms
