#!/usr/bin/env bash
# Compensate against the gRPC floor: starts gyrocomp-server (registry with one
# 3x5x1 gyro, BENCH-00000) and gyrocomp-echo on loopback, drives both with
# gyrocomp-compensate-driver at batch sizes 1 .. 10,000 (4 streams, 8
# batches in flight per stream), alternating server and echo, REPS times
# each, and prints the median samples/s of each and their ratio; then the
# lock-step single-sample round trip (1 and 4 streams).
#
#   bench/rpc/run_floor.sh [BUILD_DIR] [SECONDS] [REPS] [SHAPE]
#
# SHAPE is the model: paper (3x5x1, default) or oe (the default recipe: 12 anchored 3x20x1).
# GYROCOMP_SERVER=path runs another gyrocomp-server binary (e.g. an older
# build, for before/after comparisons); BATCHES overrides the batch sizes;
# WARMUP_S the unmeasured seconds before each run (default 1).
set -euo pipefail
build=${1:-build}
seconds=${2:-3}
reps=${3:-3}
shape=${4:-paper}
work=$(mktemp -d)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  rm -rf "$work"
}
trap cleanup EXIT

"$build/bench/fleet/gyrocomp-seed-registry" --registry "$work/registry.db" --gyros 1 --shape "$shape" >/dev/null
"${GYROCOMP_SERVER:-$build/server/gyrocomp-server}" --listen 127.0.0.1:0 --registry "$work/registry.db" \
  --port-file "$work/server.port" --log-level warn &
pids+=($!)
server_pid=$!
"$build/bench/echo/gyrocomp-echo" --listen 127.0.0.1:0 --port-file "$work/echo.port" 2>/dev/null &
pids+=($!)
echo_pid=$!
for _ in $(seq 100); do
  [ -f "$work/server.port" ] && [ -f "$work/echo.port" ] && break
  sleep 0.1
done
server="127.0.0.1:$(cat "$work/server.port")"
echo_target="127.0.0.1:$(cat "$work/echo.port")"

drive() {  # target pid label args...
  "$build/bench/rpc/gyrocomp-compensate-driver" --target "$1" --server-pid "$2" --label "$3" \
    --seconds "$seconds" --warmup-s "${WARMUP_S:-1}" "${@:4}"
}
field() { sed -n "s/.* $1=\([^ ]*\).*/\1/p"; }
median() { sort -g | awk '{v[NR]=$1} END {print v[int((NR+1)/2)]}'; }

echo "load average at start: $(cut -d' ' -f1-3 /proc/loadavg); model shape: $shape"
printf "| batch | gyrocomp samples/s | echo samples/s | ratio | gyrocomp server CPU ns/sample | echo server CPU ns/sample |\n"
printf "|---|---|---|---|---|---|\n"
for batch in ${BATCHES:-1 10 100 1000 10000}; do
  : >"$work/g" && : >"$work/e"
  for _ in $(seq "$reps"); do
    drive "$server" "$server_pid" gyrocomp --streams 4 --window 8 --batch "$batch" >>"$work/g"
    drive "$echo_target" "$echo_pid" echo --streams 4 --window 8 --batch "$batch" >>"$work/e"
  done
  g=$(field samples_per_s <"$work/g" | median)
  e=$(field samples_per_s <"$work/e" | median)
  gc=$(field server_cpu_ns_per_sample <"$work/g" | median)
  ec=$(field server_cpu_ns_per_sample <"$work/e" | median)
  printf "| %d | %.0f | %.0f | %.0f %% | %s | %s |\n" "$batch" "$g" "$e" \
    "$(awk -v g="$g" -v e="$e" 'BEGIN {print 100 * g / e}')" "$gc" "$ec"
done
echo
echo "lock-step round trip, 1-sample batches (window 1):"
for streams in 1 4; do
  for label in gyrocomp echo; do
    if [ "$label" = gyrocomp ]; then t=$server p=$server_pid; else t=$echo_target p=$echo_pid; fi
    drive "$t" "$p" "$label" --streams "$streams" --window 1 --batch 1 |
      awk -v s="$streams" '{printf "  %s streams=%s %s %s %s %s\n", $1, s, $11, $12, $13, $6}'
  done
done
echo "load average at end: $(cut -d' ' -f1-3 /proc/loadavg)"
