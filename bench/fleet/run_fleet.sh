#!/usr/bin/env bash
# Registry at fleet scale: seeds GYROS x VERSIONS (default 10,000 x 10) into
# a fresh SQLite registry (kept in WORK_DIR for reruns), measures
# gyrocomp-server's start time on it (exec to listening port, three starts),
# then runs gyrocomp-registry-fleet against it (ListModels, GetModel
# cold/warm, SetAlias, Compensate open cold/warm, memory per cached model
# and per open stream).
#
#   bench/fleet/run_fleet.sh [BUILD_DIR] [WORK_DIR] [GYROS] [VERSIONS]
#
# GYROCOMP_SERVER=path runs another gyrocomp-server binary (before/after);
# CALLS, CACHED_MODELS and OPEN_STREAMS size the phases (2000, 1000, 1000).
set -euo pipefail
build=${1:-build}
work=${2:-/tmp/gyrocomp-fleet}
gyros=${3:-10000}
versions=${4:-10}
mkdir -p "$work"
db="$work/registry-${gyros}x${versions}.db"
if [ ! -f "$db" ]; then
  "$build/bench/fleet/gyrocomp-seed-registry" --registry "$db" --gyros "$gyros" --versions "$versions"
fi
ls -l "$db" | awk '{printf "registry file: %.1f MiB\n", $5 / 1048576}'

server_pid=
stop_server() {
  if [ -n "$server_pid" ]; then kill "$server_pid" 2>/dev/null || true; wait "$server_pid" 2>/dev/null || true; fi
  server_pid=
}
trap stop_server EXIT
start_server() {  # sets server_pid and start_s (exec to port file written)
  rm -f "$work/port"
  local t0 t1
  t0=$(date +%s.%N)
  "${GYROCOMP_SERVER:-$build/server/gyrocomp-server}" --listen 127.0.0.1:0 --registry "$db" --port-file "$work/port" \
    --model-cache 2000 --log-level error >"$work/server.log" 2>&1 &
  server_pid=$!
  until [ -f "$work/port" ]; do sleep 0.002; done
  t1=$(date +%s.%N)
  start_s=$(awk -v a="$t0" -v b="$t1" 'BEGIN {print b - a}')
}
for run in 1 2 3; do
  start_server
  printf "server start %d: %.3f s\n" "$run" "$start_s"
  stop_server
done
start_server
"$build/bench/fleet/gyrocomp-registry-fleet" --target "127.0.0.1:$(cat "$work/port")" \
  --gyros "$gyros" --versions "$versions" --server-pid "$server_pid" \
  --cached-models "${CACHED_MODELS:-1000}" --open-streams "${OPEN_STREAMS:-1000}" \
  --calls "${CALLS:-2000}"
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
