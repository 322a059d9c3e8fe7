#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Before / after: two builds of `sinew` (say the last release and this tree) timed alternately in
one session on the same robots (`sinew bench kin` and `sinew bench dyn`, the median of each row over
the rounds), so that the machine's state is shared. MuJoCo is timed in every run too: its ratio
after / before says how much of a difference is the machine's drift rather than sinew's.

  compare.py --before SINEW_A --after SINEW_B [--rounds 3] [--seconds 0.2] --out FILE.md
"""
import argparse
import json
import statistics
import subprocess
import sys

ROBOTS = [("ur5", []), ("panda", []), ("solo12", ["--free-flyer"]), ("talos_reduced", ["--free-flyer"])]


def run(sinew, kind, robot, extra, seconds):
    cmd = [sinew, "bench", kind, robot, *extra, "--seconds", str(seconds), "--json"]
    out = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
    return {r["algorithm"]: (r["sinew_ns"], r["mujoco_ns"]) for r in json.loads(out)["rows"]}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--before", required=True)
    ap.add_argument("--after", required=True)
    ap.add_argument("--label-before", default="before")
    ap.add_argument("--label-after", default="after")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--seconds", type=float, default=0.2)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    samples = {}  # (kind, robot, algorithm) -> {"before": [...], "after": [...], "mj_before": [...], ...}
    total = a.rounds * len(ROBOTS) * 2 * 2
    done = 0
    for rnd in range(a.rounds):
        for robot, extra in ROBOTS:
            for kind in ("kin", "dyn"):
                for side, exe in (("before", a.before), ("after", a.after)) if rnd % 2 == 0 else \
                                 (("after", a.after), ("before", a.before)):
                    rows = run(exe, kind, robot, extra, a.seconds)
                    done += 1
                    print(f"\r[{done}/{total}] round {rnd + 1} {kind} {robot} {side}   ", end="", file=sys.stderr)
                    for alg, (ns, mj) in rows.items():
                        d = samples.setdefault((kind, robot, alg), {})
                        d.setdefault(side, []).append(ns)
                        if mj is not None:
                            d.setdefault("mj_" + side, []).append(mj)
    print(file=sys.stderr)
    lines = [f"# Before / after: {a.label_before} against {a.label_after}", "",
             f"`sinew bench kin|dyn`, median of {a.rounds} alternating rounds, {a.seconds} s per case.", "",
             "| bench | robot | row | before ns | after ns | after / before | MuJoCo after / before |",
             "| --- | --- | --- | ---: | ---: | ---: | ---: |"]
    worst = 0.0
    for (kind, robot, alg), d in sorted(samples.items()):
        if "before" not in d or "after" not in d:
            continue
        b, f = statistics.median(d["before"]), statistics.median(d["after"])
        mj = ""
        if d.get("mj_before") and d.get("mj_after"):
            mj = f"{statistics.median(d['mj_after']) / statistics.median(d['mj_before']):.3f}"
        worst = max(worst, f / b)
        lines.append(f"| {kind} | {robot} | {alg} | {b:.1f} | {f:.1f} | {f / b:.3f} | {mj} |")
    lines += ["", f"Largest after / before: {worst:.3f}."]
    open(a.out, "w").write("\n".join(lines) + "\n")
    print("\n".join(lines))
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
