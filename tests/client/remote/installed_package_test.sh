#!/usr/bin/env bash
# Builds the client examples against the INSTALLED gyrocomp package and runs
# them: the test station against a real gyrocomp-server on loopback, the
# navigation program offline from the exported file. Its output must equal,
# byte for byte, what `gyrocomp compensate` gets from the server.
#
#   installed_package_test.sh BUILD_DIR SOURCE_DIR SERVER_BIN CLI_BIN
set -euo pipefail
build_dir=$1 source_dir=$2 server_bin=$3 cli_bin=$4

work=$(mktemp -d "${TMPDIR:-/tmp}/gyrocomp-install-XXXXXX")
server_pid=
cleanup() {
  if [ -n "$server_pid" ]; then kill "$server_pid" 2>/dev/null || true; wait "$server_pid" 2>/dev/null || true; fi
  rm -rf "$work"
}
trap cleanup EXIT

echo "== install the gyrocomp_sdk component into $work/prefix"
cmake --install "$build_dir" --prefix "$work/prefix" --component gyrocomp_sdk >/dev/null
test -f "$work/prefix/lib/cmake/gyrocomp/gyrocompConfig.cmake" ||
  test -f "$work/prefix/lib/x86_64-linux-gnu/cmake/gyrocomp/gyrocompConfig.cmake"
test -f "$work/prefix/include/client/client.h"
test -f "$work/prefix/include/core/model/compensator.h"

for example in test_station navigation; do
  echo "== configure and build client/examples/$example against the installed package"
  # Only the installed package may be found: not the source or build tree.
  cmake -S "$source_dir/client/examples/$example" -B "$work/$example" -G Ninja \
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$work/prefix" \
    -DCMAKE_FIND_PACKAGE_NO_PACKAGE_REGISTRY=ON >/dev/null
  if grep -q -e "-I$source_dir" -e "$build_dir/" "$work/$example/build.ninja"; then
    echo "example $example refers to the build or source tree" >&2
    exit 1
  fi
  cmake --build "$work/$example" -j 2 >/dev/null
done

echo "== data: three simulated start-up records"
for seed in 1 2 3; do
  "$cli_bin" simulate --serial GYRO-PKG --scenario startup --seed "$seed" --out "$work/s$seed.csv" >/dev/null
done

echo "== gyrocomp-server on 127.0.0.1 with a temporary registry"
"$server_bin" --listen 127.0.0.1:0 --registry "$work/registry.db" --port-file "$work/port" \
  --log-level error &
server_pid=$!
for _ in $(seq 1 600); do [ -s "$work/port" ] && break; sleep 0.05; done
address="127.0.0.1:$(cat "$work/port")"

echo "== test station: train, evaluate, promote, export"
"$work/test_station/test_station" "$address" GYRO-PKG "$work/GYRO-PKG.gyroexp" \
  "$work/s3.csv" "$work/s1.csv" "$work/s2.csv"
test -s "$work/GYRO-PKG.gyroexp"

echo "== the server's compensation of s3.csv, for comparison"
"$cli_bin" compensate --server "$address" --serial GYRO-PKG "$work/s3.csv" --out "$work/server.csv"
kill "$server_pid"; wait "$server_pid" 2>/dev/null || true; server_pid=

echo "== navigation, offline (no server running)"
"$work/navigation/navigation" "$work/GYRO-PKG.gyroexp" "$work/s3.csv" "$work/nav.csv"

# server.csv: t_s,bias_hz,intensity_v,temperature_c,current_ma,compensated_bias_hz,predicted_drift_hz
cut -d, -f1,6,7 "$work/server.csv" | sed '1s/.*/t_s,compensated_bias_hz,predicted_drift_hz/' > "$work/server3.csv"
if ! cmp -s "$work/server3.csv" "$work/nav.csv"; then
  echo "navigation output differs from the server's:" >&2
  diff "$work/server3.csv" "$work/nav.csv" | head >&2
  exit 1
fi
echo "navigation output is identical to the server's ($(($(wc -l < "$work/nav.csv") - 1)) samples)"
echo "1 passed, 0 failed"
