# SPDX-License-Identifier: BSD-3-Clause
"""Every file the `sinew` command writes, under a file-size limit (prlimit --fsize, as a full disk
would fail): one error line naming the file and the reason, exit 1, and neither the file nor a
temporary left behind. Without the limit the same command writes the file and no temporary."""
import os
import shutil
import subprocess

import pytest

CLI = os.environ["SINEW_CLI"]

# (name, arguments with {f} a file or {d} a directory, the file that must not appear)
CASES = [
    ("joint csv", ["joint", "--example", "--csv", "{f}"], "{f}"),
    ("impedance csv", ["impedance", "ur5", "--tip", "tool0", "--duration", "0.2", "--csv", "{f}"], "{f}"),
    ("workspace ply", ["workspace", "ur5", "--tip", "tool0", "--samples", "2000", "--ply", "{f}"], "{f}"),
    ("workspace csv", ["workspace", "ur5", "--tip", "tool0", "--samples", "2000", "--csv", "{f}"], "{f}"),
    ("demo trajectory", ["demo", "--out", "{d}"], "{d}/trajectory.csv"),
    ("report example", ["report-example", "--out", "{d}"], "{d}/report.html"),
    ("walk report", ["walk", "--steps", "2", "--out", "{d}"], "{d}/report.html"),
    ("sim csv", ["sim", "{scene}", "--duration", "1", "--csv", "{f}"], "{f}"),
    ("sim log", ["sim", "{scene}", "--duration", "1", "--log", "{f}"], "{f}"),
]


SCENE = os.path.join(os.path.dirname(__file__), "..", "..", "models", "scenes", "sliding_box.xml")


def expand(args, tmp):
    f, d = str(tmp / "out.file"), str(tmp / "outdir")
    return [a.format(f=f, d=d, scene=SCENE) for a in args]


@pytest.mark.skipif(shutil.which("prlimit") is None, reason="prlimit (util-linux) is missing")
@pytest.mark.parametrize("name,args,target", CASES, ids=[c[0] for c in CASES])
def test_a_failed_write_is_reported_and_leaves_no_file(tmp_path, name, args, target):
    (tmp_path / "outdir").mkdir()
    p = subprocess.run(["prlimit", "--fsize=1000", CLI, *expand(args, tmp_path)], capture_output=True, text=True,
                       timeout=300)
    assert p.returncode == 1, name + ": " + p.stderr
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("sinew: error: writing '"), p.stderr
    assert "File too large" in lines[0]
    final = target.format(f=str(tmp_path / "out.file"), d=str(tmp_path / "outdir"))
    assert not os.path.exists(final), name + ": a half file was left under the final name"
    left = [n for root, _, files in os.walk(tmp_path) for n in files if ".partial-" in n]
    assert not left, name + ": temporaries left: " + str(left)


@pytest.mark.parametrize("name,args,target", CASES[:3], ids=[c[0] for c in CASES[:3]])
def test_a_write_leaves_the_file_and_no_temporary(tmp_path, name, args, target):
    (tmp_path / "outdir").mkdir()
    p = subprocess.run([CLI, *expand(args, tmp_path)], capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    final = target.format(f=str(tmp_path / "out.file"), d=str(tmp_path / "outdir"))
    assert os.path.getsize(final) > 1000
    assert not [n for n in os.listdir(tmp_path) if ".partial-" in n]


def test_an_unwritable_directory_is_one_line(tmp_path):
    p = subprocess.run([CLI, "joint", "--example", "--csv", str(tmp_path / "missing" / "x.csv")], capture_output=True,
                       text=True, timeout=60)
    assert p.returncode == 1
    assert p.stderr.strip() == "sinew: error: cannot write '" + str(tmp_path / "missing" / "x.csv") + "': No such file or directory"


def test_usage_errors_are_one_line_with_exit_2():
    for args, part in [(["nosuchcmd"], "unknown subcommand 'nosuchcmd' (one of: info, fk"),
                       (["wbc", "push", "--push-force", "-1"], "--push-force: Value -1 not in range 0 to 10000 (sinew wbc --help)"),
                       (["fk"], "robot is required (sinew fk --help)"),
                       (["walk", "--steps", "x"], "(sinew walk --help)")]:
        p = subprocess.run([CLI, *args], capture_output=True, text=True, timeout=60)
        assert p.returncode == 2, args
        lines = p.stderr.strip().splitlines()
        assert len(lines) == 1 and lines[0].startswith("sinew: usage error: ") and part in lines[0], p.stderr
    p = subprocess.run([CLI, "--help"], capture_output=True, text=True, timeout=60)
    assert p.returncode == 0 and "Usage" in p.stdout
