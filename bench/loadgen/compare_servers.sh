#!/usr/bin/env bash
# Compensate throughput of two gyrocomp-server binaries, before/after, in one
# run: for each of ROUNDS rounds and each server in turn, starts the server
# on a fresh SQLite registry, trains BENCH-CMP (RECIPE) on three simulated
# mode-hop records and drives it with gyrocomp-loadgen (4 streams of
# 1,000-sample batches, SECONDS each, twice). Alternating the servers keeps
# the load of the machine from favouring one. Prints each loadgen summary
# under the server's name and the load average.
#
#   bench/loadgen/compare_servers.sh OLD_SERVER NEW_SERVER [RECIPE] [SECONDS] [ROUNDS]
#
# BUILD_DIR (default build) gives the gyrocomp CLI and the loadgen.
set -euo pipefail
old=$1
new=$2
recipe=${3:-paper}
seconds=${4:-10}
rounds=${5:-2}
build=${BUILD_DIR:-build}
cli="$build/client/gyrocomp"
# shellcheck source=bench/loadgen/server_lib.sh
source "$(dirname "$0")/server_lib.sh"
for seed in 1 2 3; do
  "$cli" simulate --serial BENCH-CMP --scenario modehop --seed "$seed" --out "$work/r$seed.csv" >/dev/null
done
for _ in $(seq "$rounds"); do
  for server in "$old" "$new"; do
    start_server "$server"
    "$cli" train --server "$target" --serial BENCH-CMP --recipe "$recipe" --alias production \
      --timeout 600 "$work"/r*.csv >/dev/null 2>"$work/train.log" || {
      cat "$work/train.log" >&2
      exit 1
    }
    echo "== $server (load average $(cut -d' ' -f1 /proc/loadavg))"
    for _ in 1 2; do
      "$build/bench/loadgen/gyrocomp-loadgen" --target "$target" --serial BENCH-CMP \
        --duration-s "$seconds" compensate --streams 4 --batch 1000 | grep "samples/s"
    done
    stop_server
  done
done
