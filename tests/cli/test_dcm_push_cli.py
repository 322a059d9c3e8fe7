# SPDX-License-Identifier: BSD-3-Clause
"""`sinew dcm-push`: the JSON fields, the exit codes (0 passed, 3 failed, 1 bad input, 2 usage)."""
import json
import os
import subprocess

CLI = os.environ["SINEW_CLI"]
FIELDS = {"fell", "dcm_error_final", "overshoots", "settle_time", "steps_adjusted", "max_dcm_error",
          "max_zmp_fraction", "success", "force", "duration", "time", "direction"}


def run(*args):
    return subprocess.run([CLI, "dcm-push", *args], capture_output=True, text=True, timeout=120)


def test_standing_push_settles():
    p = run("--json")
    assert p.returncode == 0, p.stderr + p.stdout
    r = json.loads(p.stdout)
    assert FIELDS <= set(r)
    assert r["success"] and not r["fell"]
    assert r["dcm_error_final"] < 0.005 and r["settle_time"] <= 3.0 and r["overshoots"] <= 1
    assert 0.5 <= r["max_zmp_fraction"] <= 0.9


def test_walking_push_with_step_adjustment():
    p = run("--walking", "--json")
    assert p.returncode == 0, p.stderr + p.stdout
    r = json.loads(p.stdout)
    assert not r["fell"] and r["steps_adjusted"] >= 1 and r["force"] == 150.0


def test_walking_push_without_step_adjustment_falls_and_exits_3():
    p = run("--walking", "--no-step-adjustment", "--json")
    assert p.returncode == 3, p.stderr + p.stdout
    r = json.loads(p.stdout)
    assert r["fell"] and not r["success"] and r["steps_adjusted"] == 0 and r["settle_time"] is None


def test_other_pushes():
    p = run("--walking", "--direction", "0,-1", "--phase", "0.6", "--json")
    assert p.returncode == 0, p.stderr + p.stdout
    p = run("--direction", "-1,1", "--force", "60", "--duration", "0.1", "--time", "1", "--json")
    assert p.returncode == 0, p.stderr + p.stdout
    assert json.loads(p.stdout)["direction"][0] < 0


def test_standing_fall_exits_3():
    p = run("--force", "500", "--duration", "0.2", "--json")
    assert p.returncode == 3
    assert json.loads(p.stdout)["fell"]


def test_bad_input_is_one_line_naming_the_option():
    for args, option in [(("--force", "-1"), "--force"), (("--force", "nan"), "--force"),
                         (("--duration", "-0.1"), "--duration"), (("--height", "0"), "--height"),
                         (("--walking", "--time", "100"), "--time")]:
        p = run(*args)
        assert p.returncode == 1, args
        assert p.stderr.count("\n") == 1 and p.stderr.startswith("sinew: error: " + option), p.stderr


def test_usage_errors_exit_2():
    assert run("--bogus").returncode == 2
    assert run("--direction", "1").returncode == 2
    assert run("--force", "lots").returncode == 2
