#!/usr/bin/env bash
# Builds the client examples against the INSTALLED gyrocomp package and runs
# them: the test station (gyrocomp::client) against a real gyrocomp-server on
# loopback, the navigation program (gyrocomp::local alone, no gRPC; built
# with CMake and with pkg-config) offline from the exported file. Its output must equal,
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

# The local library alone (no gRPC, no protobuf) in one prefix; everything
# in another.
echo "== install gyrocomp_local alone into $work/local"
cmake --install "$build_dir" --prefix "$work/local" --component gyrocomp_local >/dev/null
test -f "$work/local/include/gyrocomp/local/local_compensator.h"
test -f "$work/local/include/gyrocomp/core/model/model_file.h"
test ! -e "$work/local/include/gyrocomp/client"
pc_local=$(find "$work/local" -name gyrocomp-local.pc)
test -n "$pc_local"
if find "$work/local" -name 'libgyrocomp_client*' -o -name 'libgyrocomp_proto*' | grep -q .; then
  echo "the gyrocomp_local component installs the gRPC client" >&2
  exit 1
fi

echo "== install every component into $work/prefix"
for component in gyrocomp_local gyrocomp_client gyrocomp_programs gyrocomp_docs; do
  cmake --install "$build_dir" --prefix "$work/prefix" --component "$component" >/dev/null
done
test -f "$work/prefix/include/gyrocomp/client/client.h"
test -x "$work/prefix/bin/gyrocomp-server"
test -x "$work/prefix/bin/gyrocomp"
test -f "$work/prefix/share/doc/gyrocomp/README.md"
find "$work/prefix" -name gyrocomp-client.pc | grep -q .

build_example() {  # build_example EXAMPLE PREFIX
  local example=$1 prefix=$2
  echo "== configure and build client/examples/$example against $prefix"
  # Only the installed package may be found: not the source or build tree.
  cmake -S "$source_dir/client/examples/$example" -B "$work/$example" -G Ninja \
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" \
    -DCMAKE_FIND_PACKAGE_NO_PACKAGE_REGISTRY=ON >/dev/null
  if grep -q -e "-I$source_dir" -e "$build_dir/" "$work/$example/build.ninja"; then
    echo "example $example refers to the build or source tree" >&2
    exit 1
  fi
  cmake --build "$work/$example" -j 2 >/dev/null
}
build_example test_station "$work/prefix"
build_example navigation "$work/local"
if grep -qi -e grpc -e protobuf "$work/navigation/build.ninja"; then
  echo "navigation, built on gyrocomp::local, links gRPC or protobuf" >&2
  exit 1
fi

echo "== build navigation with pkg-config gyrocomp-local alone"
PKG_CONFIG_PATH=$(dirname "$pc_local") pkg-config --exists --print-errors gyrocomp-local
# shellcheck disable=SC2046  # pkg-config prints separate flags
c++ -std=c++20 -O2 -o "$work/navigation-pc" "$source_dir/client/examples/navigation/navigation.cc" \
  $(PKG_CONFIG_PATH=$(dirname "$pc_local") pkg-config --cflags --libs gyrocomp-local)

echo "== build test_station with pkg-config gyrocomp-client"
pc_client_dir=$(dirname "$(find "$work/prefix" -name gyrocomp-client.pc)")
# shellcheck disable=SC2046
c++ -std=c++20 -O1 -o "$work/test_station-pc" "$source_dir/client/examples/test_station/test_station.cc" \
  $(PKG_CONFIG_PATH=$pc_client_dir pkg-config --cflags --libs gyrocomp-client)
test -x "$work/test_station-pc"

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

echo "== navigation, offline (no server running), built with CMake and with pkg-config"
"$work/navigation/navigation" "$work/GYRO-PKG.gyroexp" "$work/s3.csv" "$work/nav.csv"
"$work/navigation-pc" "$work/GYRO-PKG.gyroexp" "$work/s3.csv" "$work/nav-pc.csv"

# server.csv: t_s,bias_hz,intensity_v,temperature_c,current_ma,compensated_bias_hz,predicted_drift_hz
cut -d, -f1,6,7 "$work/server.csv" | sed '1s/.*/t_s,compensated_bias_hz,predicted_drift_hz/' > "$work/server3.csv"
for nav in nav nav-pc; do
  if ! cmp -s "$work/server3.csv" "$work/$nav.csv"; then
    echo "$nav output differs from the server's:" >&2
    diff "$work/server3.csv" "$work/$nav.csv" | head >&2
    exit 1
  fi
done
echo "navigation output is identical to the server's ($(($(wc -l < "$work/nav.csv") - 1)) samples)"
echo "1 passed, 0 failed"
