# SPDX-License-Identifier: BSD-3-Clause
"""`sinew zmp-preview`: the JSON fields, the verdict's exit codes (0 passed, 3 failed), one-line
errors for bad values (1) and usage errors (2)."""
import json
import os
import subprocess

import pytest

CLI = os.environ["SINEW_CLI"]


def run(*args):
    return subprocess.run([CLI, "zmp-preview", *args], capture_output=True, text=True, timeout=120)


def test_acceptance_json():
    p = run("--json")
    assert p.returncode == 0, p.stderr + p.stdout
    r = json.loads(p.stdout)
    assert {"max_zmp_error", "final_zmp_error", "final_com_error", "final_com_velocity_error", "preview_steps",
            "gains"} <= set(r)
    assert r["success"] and r["preview_steps"] == 320
    assert 0 < r["max_zmp_error"] < 0.1
    assert max(r["final_zmp_error"], r["final_com_error"], r["final_com_velocity_error"]) < 1e-2
    g = r["gains"]
    assert len(g["gx"]) == 3 and len(g["gp"]) == 320
    assert g["gp"][0] == pytest.approx(-g["gi"], rel=1e-12)
    assert abs(g["gp"][-1]) < 0.05 * abs(g["gp"][0])


def test_another_period_and_a_shorter_preview():
    r10 = json.loads(run("--dt", "0.01", "--json").stdout)
    assert r10["preview_steps"] == 160 and r10["success"]
    r5 = json.loads(run("--json").stdout)
    assert r10["gains"]["gi"] != pytest.approx(r5["gains"]["gi"], rel=1e-3)
    short = json.loads(run("--preview", "0.8", "--json").stdout)
    assert short["preview_steps"] == 160 and short["max_zmp_error"] > r5["max_zmp_error"]


def test_a_failed_verdict_exits_3():
    p = run("--preview", "0.3", "--json")
    assert p.returncode == 3, p.stderr + p.stdout
    r = json.loads(p.stdout)
    assert not r["success"] and r["max_zmp_error"] >= 0.1


def test_text_summary():
    p = run()
    assert p.returncode == 0 and "SUCCESS" in p.stdout and "G_i" in p.stdout


@pytest.mark.parametrize("option, value", [
    ("--zc", "0"), ("--zc", "-0.8"), ("--dt", "0"), ("--dt", "nan"), ("--r", "0"), ("--qe", "-1"),
    ("--preview", "0.001"), ("--ssp", "0"), ("--dsp", "-0.2"), ("--steps", "0"), ("--stride", "inf"),
])
def test_bad_values_are_one_line_errors(option, value):
    p = run(option, value)
    assert p.returncode == 1, p.stderr + p.stdout
    assert p.stderr.count("\n") == 1 and option + " must be" in p.stderr


def test_usage_errors_exit_2():
    assert run("--steps", "two").returncode == 2
    assert run("--no-such-option").returncode == 2
    assert run("extra").returncode == 2
