#!/usr/bin/env bash
# Compensate load on the default recipe's model beside a 3x5x1 one, in one
# run: simulates three mode-hop records, trains BENCH-OE (recipe oe: 12
# anchored 3x20x1 members, hop tracking; OE_RECIPE=spec for another, e.g.
# oe:ensemble=30:restarts=30) and BENCH-PAPER (recipe paper,
# 3x5x1) on them through a fresh gyrocomp-server, then drives each serial
# with gyrocomp-loadgen, alternately, REPS times: 4 streams of 1,000-sample
# batches, and 1 stream of single-sample batches (lock-step round trip).
# BENCH-OE is trained twice (v1 production, v2 candidate), and its
# 1,000-sample load runs a third time with v2 as every stream's shadow
# (the shadow's cost over RPC). Prints every loadgen summary and the load
# average before and after.
#
#   bench/loadgen/run_default_model.sh [BUILD_DIR] [SECONDS] [REPS]
#
# GYROCOMP_SERVER=path runs another gyrocomp-server binary (before/after).
set -euo pipefail
build=${1:-build}
seconds=${2:-10}
reps=${3:-2}
# shellcheck source=bench/loadgen/server_lib.sh
source "$(dirname "$0")/server_lib.sh"

cli="$build/client/gyrocomp"
for seed in 1 2 3; do
  "$cli" simulate --serial BENCH-OE --scenario modehop --seed "$seed" --out "$work/r$seed.csv" >/dev/null
done
start_server "${GYROCOMP_SERVER:-$build/server/gyrocomp-server}"
for model in "BENCH-OE:${OE_RECIPE:-oe}" BENCH-PAPER:paper; do
  "$cli" train --server "$target" --serial "${model%%:*}" --recipe "${model#*:}" --alias production \
    --timeout 600 "$work"/r*.csv | tail -1
done
"$cli" train --server "$target" --serial BENCH-OE --recipe "${OE_RECIPE:-oe}" --alias candidate \
  --timeout 600 "$work"/r*.csv | tail -1

echo "load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"
for _ in $(seq "$reps"); do
  for serial in BENCH-OE BENCH-PAPER; do
    loads=("--streams 4 --batch 1000" "--streams 1 --batch 1")
    [ "$serial" = BENCH-OE ] && loads+=("--streams 4 --batch 1000 --shadow candidate")
    for load in "${loads[@]}"; do
      echo "== $serial compensate $load"
      # shellcheck disable=SC2086
      "$build/bench/loadgen/gyrocomp-loadgen" --target "$target" --serial "$serial" \
        --duration-s "$seconds" compensate $load
    done
  done
done
echo "load average at end: $(cut -d' ' -f1-3 /proc/loadavg)"
