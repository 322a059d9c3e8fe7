#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Installs what is needed, builds the `sinew` command and the report pages, and runs the main job:
# `sinew demo`, a simulated arm inserting a peg by touch, written as a report and a 3-D replay.
# With --tour it then shows more of the command on bundled robots.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/bootstrap.sh
export CCACHE_DIR=${CCACHE_DIR:-$HOME/.cache/sinew-ccache}
bash scripts/build.sh sinew_cli
bash scripts/web.sh  # npm ci in web/ (when the lock changed) and the report / replay page bundles
SINEW=${SINEW_BUILD_DIR:-build}/apps/sinew
say() { printf '\n\033[1m== %s\033[0m\n$ %s\n' "$1" "$2"; }

# The main job: an arm that finds a hole by touch (simulated at 1 kHz), with a report and a replay.
say "The main job: a simulated Franka Panda finds a hole by touch and inserts a peg" "sinew demo --seed 1 --out sinew-out"
"$SINEW" demo --seed 1 --out sinew-out
echo
echo "Open sinew-out/report.html (plots, phases) and sinew-out/replay.html (3-D replay) in a browser."
[ "${1:-}" = "--tour" ] || { echo "scripts/demo.sh --tour shows more of the sinew command."; exit 0; }

say "A UR5 arm: its joints, sizes, mass and frames" "sinew info ur5"
"$SINEW" info ur5
say "Where is the UR5 tool flange with the elbow bent? (q in radians, model q order)" \
    "sinew fk ur5 --q 0 -1.57 1.57 0 1.57 0 --frame tool0 --frame wrist_1_link"
"$SINEW" fk ur5 --q 0 -1.57 1.57 0 1.57 0 --frame tool0 --frame wrist_1_link
say "The same as JSON, for scripts" "sinew fk ur5 --q 0 -1.57 1.57 0 1.57 0 --frame tool0 --json"
"$SINEW" fk ur5 --q 0 -1.57 1.57 0 1.57 0 --frame tool0 --json
say "A quadruped with a floating base: q starts with [x y z qx qy qz qw]" "sinew info solo12 --free-flyer --json | head"
"$SINEW" info solo12 --free-flyer --json | head -n 12 || true  # head closes the pipe early
say "Torques that hold the UR5 there against gravity, and its mass matrix" "sinew dyn ur5 --q 0 -1.57 1.57 0 1.57 0"
"$SINEW" dyn ur5 --q 0 -1.57 1.57 0 1.57 0
say "Back from the tool pose to joint angles (inverse kinematics, joint limits respected)" \
    "sinew ik ur5 --tip tool0 --target 0.47489 0.10922 0.41951 0.4998 0.5002 0.5002 0.4998"
"$SINEW" ik ur5 --tip tool0 --target 0.47489 0.10922 0.41951 0.4998 0.5002 0.5002 0.4998 --tolerance 1e-4
say "A joint-space step of a UR5 as a report and a replay too" "sinew report-example --out sinew-out/example"
"$SINEW" report-example --out sinew-out/example
echo
echo "Next: scripts/test.sh runs every test; 'build/apps/sinew bench kin panda' times sinew against KDL and MuJoCo."
