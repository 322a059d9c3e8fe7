# SPDX-License-Identifier: BSD-3-Clause
"""`sinew wbc`: the JSON contract, the exit codes (0 passed, 3 failed, 2 usage), the pages."""
import json
import os
import subprocess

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
