# SPDX-License-Identifier: BSD-3-Clause
"""`sinew trot`: the JSON contract, the exit codes (0 tracked, 3 fell or missed the command, 1 bad
input, 2 usage), the one-line messages naming the option, the pages of --out. Runs of 2-3 s."""
import json
import os
import subprocess

import pytest

CLI = os.environ["SINEW_CLI"]
FIELDS = {"success", "fell", "gait", "mean_velocity", "velocity_error", "distance", "mpc_us_p50", "mpc_us_p99",
          "wbc_us_p50", "wbc_us_p99", "horizon_shortened", "message"}


def run(*args):
    return subprocess.run([CLI, "trot", *args], capture_output=True, text=True, timeout=300)


@pytest.fixture(scope="module")
def trot3():
    return run("--speed", "0.5,0,0", "--duration", "3", "--json")


def test_a_3s_trot_at_half_a_metre_per_second(trot3):
    p = trot3
    assert p.returncode == 0, p.stderr + p.stdout
    r = json.loads(p.stdout)
    assert FIELDS <= set(r)
    assert r["success"] is True and r["fell"] is False and r["gait"] == "trot"
    assert r["velocity_error"] < 0.1
    # velocity_error: the largest component of mean velocity - command
    err = max(abs(a - b) for a, b in zip(r["mean_velocity"], r["commanded"]))
    assert r["velocity_error"] == pytest.approx(err)
    # 0.5 s standing, the 1 s ramp to 0.5 m/s (0.25 m), 2 s at it (1 m)
    assert r["distance"][0] == pytest.approx(1.25, abs=0.15)
    assert abs(r["distance"][1]) < 0.1 and abs(r["distance"][2]) < 0.1
    assert 0 < r["mpc_us_p50"] <= r["mpc_us_p99"] and 0 < r["wbc_us_p50"] <= r["wbc_us_p99"]
    assert isinstance(r["horizon_shortened"], int) and r["horizon_shortened"] >= 0
    assert r["message"].startswith("tracked") and r["outputs"] == []


def test_the_summary_without_json(trot3):
    p = run("--speed", "0.5,0,0", "--duration", "2")
    assert p.returncode == 0, p.stderr + p.stdout
    assert "SUCCESS" in p.stdout and "MPC" in p.stdout and "WBC" in p.stdout


def test_a_missed_command_exits_3():
    # no walk tracks to exactly zero error: with --tolerance 0 the run completes and fails
    p = run("--speed", "0,0.3,0", "--duration", "2", "--tolerance", "0", "--json")
    assert p.returncode == 3, p.stderr + p.stdout
    r = json.loads(p.stdout)
    assert r["success"] is False and r["fell"] is False and r["velocity_error"] > 0


def test_a_push_that_fells_it_exits_3():
    # 400 N for 0.2 s sideways in the middle of the run (100 N is recovered from; 200 N already fells it)
    p = run("--speed", "0.5,0,0", "--duration", "3", "--push-force", "400", "--push-duration", "0.2", "--json")
    assert p.returncode == 3, p.stderr + p.stdout
    r = json.loads(p.stdout)
    assert r["fell"] is True and r["success"] is False and "fell" in r["message"]
    assert r["duration"] < 3.5


def test_quiet_prints_nothing():
    p = run("--speed", "0.3,0,0", "--duration", "1", "--quiet")
    assert p.returncode in (0, 3) and p.stdout == "" and p.stderr == ""


def one_line_error(p, code, *names):
    assert p.returncode == code, p.stderr + p.stdout
    assert p.stdout == "" and p.stderr.count("\n") == 1, p.stderr
    for n in names:
        assert n in p.stderr, p.stderr


# Bad values found after parsing (by the scenario or the controller): exit 1, one line naming the
# option, as `sinew walk` does; malformed arguments CLI11 rejects: exit 2 (usage).
@pytest.mark.parametrize("args, names", [
    (("--gait", "gallop"), ("gallop", "gait", "trot, pace")),
    (("--feet", "FL_foot,FR_foot,RL_foot,XX_foot"), ("--feet", "XX_foot")),
    (("--feet", "FL_foot,FR_foot,RL_foot"), ("--feet", "four")),
    (("--height", "2"), ("--height",)),
    (("--speed", "9,0,0"), ("--speed", "at most")),
    (("--no-mpc", "--no-wbc"), ("--no-mpc", "--no-wbc")),
])
def test_bad_input_is_a_one_line_error(args, names):
    one_line_error(run("--duration", "0.5", *args), 1, *names)


@pytest.mark.parametrize("args, names", [
    (("--speed", "1,2"), ("--speed",)),
    (("--duration", "0"), ("--duration",)),
    (("--height", "9"), ("--height",)),
    (("--horizon", "1"), ("--horizon",)),
    (("--bogus",), ("--bogus",)),
])
def test_usage_errors_exit_2(args, names):
    one_line_error(run(*args), 2, *names)


def test_out_writes_the_report_and_the_replay(tmp_path):
    p = run("--speed", "0.4,0,0", "--duration", "2", "--json", "--out", str(tmp_path))
    assert p.returncode == 0, p.stderr + p.stdout
    r = json.loads(p.stdout)
    assert sorted(os.path.basename(o) for o in r["outputs"]) == ["replay.html", "report.html"]
    for page in ("report.html", "replay.html"):
        assert (tmp_path / page).stat().st_size > 10000
