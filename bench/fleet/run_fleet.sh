#!/usr/bin/env bash
# Registry at fleet scale: seeds GYROS x VERSIONS (default 10,000 x 10) into
# a fresh SQLite registry (kept in WORK_DIR for reruns), measures
# gyrocomp-server's start time on it (exec to listening port, three starts),
# then runs gyrocomp-registry-fleet against it (ListModels, GetModel
# cold/warm, SetAlias, Compensate open cold/warm, memory per cached model
# and per open stream).
#
#   bench/fleet/run_fleet.sh [BUILD_DIR] [WORK_DIR] [GYROS] [VERSIONS]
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
stop_server() { [ -n "$server_pid" ] && kill "$server_pid" 2>/dev/null && wait "$server_pid" 2>/dev/null; server_pid=; }
trap stop_server EXIT
start_server() {  # prints seconds from exec to the port file
  rm -f "$work/port"
  local t0 t1
  t0=$(date +%s.%N)
  "$build/server/gyrocomp-server" --listen 127.0.0.1:0 --registry "$db" --port-file "$work/port" \
    --model-cache 2000 --log-level warn &
  server_pid=$!
  until [ -f "$work/port" ]; do sleep 0.002; done
  t1=$(date +%s.%N)
  echo "$t1 - $t0" | bc -l
}
for run in 1 2 3; do
  printf "server start %d: %.3f s\n" "$run" "$(start_server)"
  stop_server
done
start_server >/dev/null
"$build/bench/fleet/gyrocomp-registry-fleet" --target "127.0.0.1:$(cat "$work/port")" \
  --gyros "$gyros" --versions "$versions" --server-pid "$server_pid" \
  --cached-models 1000 --open-streams 1000
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
