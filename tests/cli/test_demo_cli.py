# SPDX-License-Identifier: BSD-3-Clause
"""`sinew demo`: the JSON summary has the fields and says success; a hole out of reach
exits with code 3 and says failure; the outputs are written."""
import json
import os
import subprocess

CLI = os.environ["SINEW_CLI"]


def run(*args):
    return subprocess.run([CLI, *args], capture_output=True, text=True, timeout=300)


def test_demo_json_summary_and_outputs(tmp_path):
    p = run("demo", "--seed", "2", "--out", str(tmp_path), "--json")
    assert p.returncode == 0, p.stderr
    d = json.loads(p.stdout)
    for k in ["success", "insertion_depth", "peak_force", "final_force", "tick_us_p50", "tick_us_p99",
              "real_time_factor", "phases", "outputs"]:
        assert k in d, k
    assert d["success"] is True and d["insertion_depth"] >= 0.025
    assert [ph["name"] for ph in d["phases"]][:2] == ["approach", "descend"]
    assert all(os.path.getsize(o) > 1000 for o in d["outputs"])
    assert d["tick_us_p50"] > 0 and d["real_time_factor"] > 0


def test_demo_reports_failure_when_the_hole_is_out_of_reach(tmp_path):
    p = run("demo", "--hole", "1.2,0", "--out", str(tmp_path), "--json")
    assert p.returncode == 3
    d = json.loads(p.stdout)
    assert d["success"] is False and "out of reach" in d["message"]
    q = run("demo", "--hole", "1.2,0", "--no-outputs")
    assert q.returncode == 3 and "FAILURE" in q.stdout
