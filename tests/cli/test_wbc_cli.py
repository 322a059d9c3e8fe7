# SPDX-License-Identifier: BSD-3-Clause
"""`sinew wbc`: the JSON contract, the exit codes (0 passed, 3 failed, 2 usage), the pages."""
import base64
import json
import os
import re
import struct
import subprocess

import pytest

CLI = os.environ["SINEW_CLI"]
FIELDS = {"scenario", "robot", "success", "fell", "ticks", "qp_failures", "fallbacks", "max_foot_slip",
          "com_error_final", "zmp_margin_min", "max_dtau", "tick_us_p50", "tick_us_p99", "levels", "message"}


def run(*args):
    return subprocess.run([CLI, "wbc", *args], capture_output=True, text=True, timeout=600)


def test_stand_json_and_pages(tmp_path):
    p = run("stand", "--duration", "1", "--json", "--out", str(tmp_path))
    assert p.returncode == 0, p.stderr + p.stdout
    r = json.loads(p.stdout)
    assert FIELDS <= set(r)
    assert r["success"] and not r["fell"] and r["ticks"] == 1000 and r["qp_failures"] == 0
    assert r["max_foot_slip"] < 1e-4 and r["zmp_margin_min"] > 0
    for page in ("report.html", "replay.html"):
        assert (tmp_path / page).stat().st_size > 10000
    html = (tmp_path / "report.html").read_text()
    data = json.loads(re.search(r'<script type="application/json" id="sinew-data">(.*?)</script>', html, re.S).group(1))
    (errors,) = [p for p in data["plots"] if p["title"].startswith("Task errors")]
    assert [s["name"] for s in errors["series"]] == ["com", "posture"]


def test_com_shift_with_the_hierarchy_and_another_offset():
    p = run("com-shift", "--solver", "hierarchy", "--com-offset", "0.02,-0.06,0", "--json")
    assert p.returncode == 0, p.stderr + p.stdout
    r = json.loads(p.stdout)
    assert r["levels"] == 2 and r["com_error_final"] < 5e-3  # CoM, then posture with the regularisation


def test_a_fall_exits_3():
    p = run("push", "--push-force", "4000", "--push-duration", "0.3", "--json")
    assert p.returncode == 3, p.stderr + p.stdout
    r = json.loads(p.stdout)
    assert not r["success"] and r["fell"]


def test_usage_errors_exit_2():
    assert run("dance").returncode == 2
    assert run("push", "--push-duration", "-1").returncode == 2
    assert run("stand", "--solver", "magic").returncode == 2


def test_a_bad_robot_is_one_line_error():
    p = run("stand", "--robot", "no_such_robot")
    assert p.returncode == 1
    assert p.stderr.count("\n") == 1 and "no_such_robot" in p.stderr


def test_a_bad_frame_is_one_line_error():
    p = run("stand", "--left-foot", "no_such_sole", "--duration", "0.1")
    assert p.returncode == 1
    assert p.stderr.count("\n") == 1 and "no_such_sole" in p.stderr
    assert run("stand", "--sole", "0.005,0.05").returncode == 1  # smaller than the CoP margin


# ---- the MuJoCo humanoid (Debian's libmujoco-samples): the same scenarios on another robot ----
HUMANOID = "/usr/share/mujoco/model/humanoid/humanoid.xml"
needs_humanoid = pytest.mark.skipif(not os.path.exists(HUMANOID),
                                    reason=HUMANOID + " is absent (Debian package libmujoco-samples)")


def humanoid(scenario, *args):
    p = run(scenario, "--robot", HUMANOID, "--json", *args)
    assert p.returncode in (0, 3), p.stderr + p.stdout
    return p.returncode, json.loads(p.stdout)


@needs_humanoid
def test_humanoid_soles_come_from_its_capsule_feet_and_limits_from_its_motors():
    code, r = humanoid("stand", "--duration", "2")
    assert code == 0 and r["success"], r["message"]
    # each foot: two capsules from x = -0.07 to 0.14, y over 0.06 (axis ends, body frame): 0.105 x 0.03
    for sole, name in zip(r["soles"], ("left_foot_sole", "right_foot_sole")):
        assert sole["frame"] == name
        assert abs(sole["half"][0] - 0.105) < 1e-9 and abs(sole["half"][1] - 0.03) < 1e-9
    assert 38.0 < r["mass"] < 44.0 and abs(r["push_force"] - r["mass"] * 9.81 / 6) < 1e-9
    assert 0.0 < r["torque_ratio_max"] <= 1.0 + 1e-12  # the 20 Nm ankles among them
    assert r["crouch"] == 0.05  # its knees start straight: bent first
    p = run("stand", "--duration", "0.1", "--json")
    assert json.loads(p.stdout)["crouch"] == 0.0  # TALOS's half_sitting is kept as it is


@needs_humanoid
def test_humanoid_stand():
    code, r = humanoid("stand")  # the whole 10 s (under a second of wall time)
    assert code == 0, r["message"]
    assert r["ticks"] == 10000 and r["qp_failures"] == 0 and r["fallbacks"] == 0
    assert r["max_foot_slip"] < 1e-4 and r["com_error_max"] < 1e-3 and r["zmp_margin_min"] > 0


@needs_humanoid
@pytest.mark.parametrize("offset", [None, "0.02,-0.05,0"])
def test_humanoid_com_shift(offset):
    code, r = humanoid("com-shift", *(["--com-offset", offset] if offset else []))
    assert code == 0, r["message"]
    assert r["qp_failures"] == 0 and r["max_foot_slip"] < 1e-3 and r["com_error_final"] < 5e-3
    if offset is None:  # 3/4 of the way to over the left sole, about 0.1 m away on this robot
        assert 0.06 < r["com_offset"][1] < 0.09


@needs_humanoid
def test_humanoid_lift_foot():
    code, r = humanoid("lift-foot")
    assert code == 0, r["message"]
    assert r["qp_failures"] == 0 and r["max_dtau"] < 20.0 and r["max_foot_slip"] < 1e-3
    assert r["release_monotonic"] and abs(r["foot_lift_height"] - 0.05) < 5e-3
    assert r["torque_ratio_max"] <= 1.0 + 1e-12


@needs_humanoid
@pytest.mark.parametrize("direction", ["0,1", "1,1", "0,-1"])
def test_humanoid_push(direction):
    code, r = humanoid("push", "--push-direction", direction)
    assert code == 0, r["message"]
    assert not r["fell"] and r["zmp_margin_min"] > 0 and r["com_error_final"] < 5e-3


# Along x the humanoid's 20 Nm ankles take less: from about 30 N the measured ZMP sits on the toe
# or heel edge of the soles (margin of a micrometre: the feet about to roll), 20 N leaves 4-7 cm.
@needs_humanoid
@pytest.mark.parametrize("direction", ["1,0", "-1,0"])
def test_humanoid_push_along_x_at_20_n(direction):
    code, r = humanoid("push", "--push-direction", direction, "--push-force", "20")
    assert code == 0, r["message"]
    assert not r["fell"] and r["zmp_margin_min"] > 0.01 and r["com_error_final"] < 5e-3


@needs_humanoid
@pytest.mark.xfail(strict=True, reason="pushed along -x with the default force (a sixth of the weight, 67 N) the measured "
                                       "ZMP reaches the heel edge of the soles (micrometres outside)")
def test_humanoid_push_along_x_with_the_default_force():
    code, r = humanoid("push", "--push-direction", "-1,0")
    assert code == 0, r["message"]


@needs_humanoid
def test_humanoid_reach():
    code, r = humanoid("reach")
    assert code == 0, r["message"]
    assert r["levels"] == 3 and r["level_residual_max"][0] < 1e-12 and r["com_error_max"] < 1e-3
    assert r["hand_error_final"] > 0.5  # out of reach


@needs_humanoid
def test_humanoid_by_its_short_name_and_its_report(tmp_path):
    p = run("com-shift", "--robot", "mujoco-humanoid", "--duration", "1.5", "--json", "--out", str(tmp_path))
    assert p.returncode in (0, 3), p.stderr
    html = (tmp_path / "report.html").read_text()
    data = json.loads(re.search(r'<script type="application/json" id="sinew-data">(.*?)</script>', html, re.S).group(1))
    (xy,) = data["xy_plots"]
    assert "CoM, ZMP and support polygon" in xy["title"] and xy["unit"] == "mm"
    curves = {c["name"]: c for c in xy["curves"]}
    assert {"left_foot_sole", "right_foot_sole", "support polygon (both soles)", "CoM", "ZMP"} <= set(curves)
    assert curves["support polygon (both soles)"]["closed"] and not curves["CoM"]["closed"]
    com_y = struct.unpack("<%dd" % (len(base64.b64decode(curves["CoM"]["y"])) // 8), base64.b64decode(curves["CoM"]["y"]))
    assert len(com_y) == 150 and com_y[-1] - com_y[0] > 50  # mm: the shift towards the left sole
    assert "0.5 mm per N" in (tmp_path / "replay.html").read_text()


@needs_humanoid
@pytest.mark.parametrize("option,body", [("--left-foot", "torso"), ("--right-foot", "right_hand")])
def test_a_contact_that_does_not_touch_the_ground_is_one_line_error(option, body):
    p = run("stand", "--robot", HUMANOID, option, body, "--duration", "0.1")
    # one error line (the scene's own warnings, such as its unsupported solimplimit, aside)
    errors = [line for line in p.stderr.splitlines() if not line.startswith("sinew: warning:")]
    assert p.returncode == 1 and len(errors) == 1, p.stderr
    assert f"{option}: body '{body}' is " in p.stderr and " m above the ground" in p.stderr
    height = float(re.search(r"is ([0-9.]+) m above", p.stderr).group(1))
    assert 0.9 < height < 1.5


def test_a_urdf_contact_that_does_not_touch_the_ground_is_one_line_error():
    p = run("stand", "--left-foot", "arm_left_7_link", "--duration", "0.1")
    assert p.returncode == 1 and p.stderr.count("\n") == 1, p.stderr
    assert "body 'arm_left_7_link' is 0.8" in p.stderr and "above the ground" in p.stderr


@needs_humanoid
def test_mjcf_soles_are_not_given():
    p = run("stand", "--robot", HUMANOID, "--sole", "0.1,0.05")
    assert p.returncode == 1 and p.stderr.count("\n") == 1 and "--sole" in p.stderr


def test_the_same_body_for_both_feet_is_one_line_error():
    p = run("stand", "--left-foot", "right_sole_link", "--duration", "0.1")
    assert p.returncode == 1 and p.stderr.count("\n") == 1 and "--left-foot and --right-foot" in p.stderr, p.stderr
