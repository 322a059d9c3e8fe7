#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Installs every dependency of sinew from Debian packages. Idempotent and non-interactive:
# it only calls apt-get when a package is missing, and runs `apt-get update` first then.
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build ccache pkg-config git
  libeigen3-dev liburdfdom-dev liburdfdom-headers-dev libtinyxml2-dev libconsole-bridge-dev
  libcli11-dev nlohmann-json3-dev libyaml-cpp-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  pybind11-dev python3-dev python3-numpy python3-pytest
  # references for tests and benchmarks only
  liborocos-kdl-dev libkdl-parser-dev libmujoco-dev
  # the humanoid scene of the simulator benchmark (/usr/share/mujoco/model/humanoid)
  libmujoco-samples
  # rt-check's reference (cyclictest) and the veth EtherCAT bus (ip netns)
  rt-tests iproute2
  # fuzzing (libFuzzer with ASan/UBSan)
  clang libclang-rt-14-dev
  # the browser test of the report and replay pages (headless, driven by playwright-core from npm)
  chromium chromium-driver
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

# node and npm bundle the report and replay pages (web/); a machine may have its own Node.js (whose
# package conflicts with Debian's npm), so Debian's are installed only when there is no node or npm.
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  missing+=(nodejs npm)
fi

if [ ${#missing[@]} -eq 0 ]; then
  echo "bootstrap: all ${#PACKAGES[@]} packages present"
  exit 0
fi

SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO="sudo"
echo "bootstrap: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "bootstrap: done"
