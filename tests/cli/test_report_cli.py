# SPDX-License-Identifier: BSD-3-Clause
"""`sinew report-example`: writes report.html and replay.html into --out, JSON fields, one-line errors
(without the page bundles too: the error names the missing bundle). Pages with a fake bundle here;
the real ones are opened in Chromium by the web_browser test."""
import json
import os
import subprocess

CLI = os.environ["SINEW_CLI"]


def run(args, env_web):
    env = dict(os.environ, SINEW_WEB_DIR=str(env_web))
    return subprocess.run([CLI, "report-example", *args], capture_output=True, text=True, timeout=120, env=env)


def test_writes_both_pages_and_json(tmp_path):
    web = tmp_path / "web"
    web.mkdir()
    for name in ("report.bundle.js", "replay.bundle.js"):
        (web / name).write_text("/* fake */")
    out = tmp_path / "out"
    p = run(["--out", str(out), "--json"], web)
    assert p.returncode == 0, p.stderr
    r = json.loads(p.stdout)
    assert os.path.isfile(r["report"]) and os.path.isfile(r["replay"])
    assert os.path.dirname(r["report"]) == str(out)
    assert r["final_joint_error"] < 1e-3 and r["final_tool_error"] < 1e-3
    assert r["peak_torque"] > 0 and 0 < r["replay_frames"] <= 122
    text = subprocess.run([CLI, "report-example", "--out", str(out)], capture_output=True, text=True,
                          env=dict(os.environ, SINEW_WEB_DIR=str(web))).stdout
    assert "report: " in text and "replay: " in text


def test_missing_bundle_and_bad_duration_are_one_line_errors(tmp_path):
    p = run(["--out", str(tmp_path / "o")], tmp_path / "no-web")
    assert p.returncode == 1
    assert "report.bundle.js" in p.stderr and "sinew_web" in p.stderr and p.stderr.count("\n") == 1
    p = run(["--out", str(tmp_path / "o"), "--duration", "-1"], tmp_path)
    assert p.returncode == 1 and "duration" in p.stderr
