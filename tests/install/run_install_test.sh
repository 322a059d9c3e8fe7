#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# The install as a user meets it: install to a scratch prefix, check it (layers of the exported
# targets, no KDL or benchmark code linked, no build or source path inside), move the prefix
# elsewhere, then from another directory: build a downstream project against it with the default
# flags and with -march=native (the layout of sinew's types must agree with the library's), build
# the same program with pkg-config, run the installed command and import the installed Python
# module. With NATIVE=1 the dynamics layers are also built with -march=native in a scratch build
# and the baseline program is linked against them (the other flag combination).
#   run_install_test.sh BINARY_DIR SOURCE_DIR WORK_DIR GENERATOR PYTHON NATIVE
set -euo pipefail
binary=$1 source=$2 work=$3 generator=$4 python=$5 native=$6
rm -rf "$work"
mkdir -p "$work"
cmake --install "$binary" --prefix "$work/prefix" >/dev/null
"$python" "$source/tests/architecture/check_layers.py" install "$work/prefix" "$source" "$binary"
mv "$work/prefix" "$work/moved"
prefix=$work/moved
cd "$work"
urdf=$prefix/share/sinew/models/ur5_robot.urdf
for flags in "" "-march=native"; do
  dir=$work/downstream${flags:+-native}
  cmake -S "$source/tests/install/downstream" -B "$dir" -G "$generator" -DCMAKE_PREFIX_PATH="$prefix" \
        -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS="$flags" >/dev/null
  cmake --build "$dir" >/dev/null
  out=$("$dir/downstream" "$urdf")
  echo "downstream ${flags:-(default flags)}: $out"
  grep -q "tool0 at" <<<"$out" && grep -q "layout ok" <<<"$out"
done
# pkg-config
export PKG_CONFIG_PATH=$prefix/lib/pkgconfig
c++ -std=c++20 -O2 "$source/tests/install/downstream/main.cpp" -o "$work/downstream-pc" \
    $(pkg-config --cflags --libs sinew)
out=$("$work/downstream-pc" "$urdf")
echo "downstream (pkg-config): $out"
grep -q "layout ok" <<<"$out"
# the command and the Python module, from the moved prefix, finding the bundled models there
out=$("$prefix/bin/sinew" info ur5 --json)
grep -q '"nv": 6' <<<"$out" || { echo "sinew info ur5 from the moved prefix: $out"; exit 1; }
out=$("$prefix/bin/sinew" bench kin ur5 2>&1 || true)
grep -q "no benchmarks beside this sinew" <<<"$out" || { echo "installed sinew bench: $out"; exit 1; }
PYTHONPATH=$prefix/lib/python3/dist-packages "$python" -c "
import sinew, os
m = sinew.load_urdf(os.path.join('$prefix', 'share', 'sinew', 'models', 'ur5_robot.urdf'))
assert m.nv == 6, m.nv
print('python module from the moved prefix: ok,', sinew.__file__)"
if [ "$native" = 1 ]; then
  nb=$work/native-build
  cmake -S "$source" -B "$nb" -G "$generator" -DCMAKE_BUILD_TYPE=Release -DSINEW_NATIVE=ON \
        -DSINEW_BUILD_TESTS=OFF -DSINEW_BUILD_PYTHON=OFF -DSINEW_BUILD_BENCH=OFF >/dev/null
  cmake --build "$nb" --target sinew_dynamics >/dev/null
  c++ -std=c++20 -O2 "$source/tests/install/downstream/main.cpp" -o "$work/downstream-on-native" \
      $(pkg-config --cflags sinew) -L"$nb/lib" -Wl,-rpath,"$nb/lib" \
      -lsinew_dynamics -lsinew_kinematics -lsinew_model -lsinew_spatial
  out=$("$work/downstream-on-native" "$urdf")
  echo "downstream (default flags) on a -march=native sinew: $out"
  grep -q "layout ok" <<<"$out"
fi
echo "install test: ok"
