#!/usr/bin/env bash
# Smoke runs of the server-level benchmark scripts with tiny sizes: each
# must run to the end and print its table (no timing is asserted).
#   tests/bench/bench_smoke_test.sh floor|fleet|peers BUILD_DIR
set -euo pipefail
src=$(cd "$(dirname "$0")/../.." && pwd)
what=$1
build=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

case "$what" in
  floor)
    out=$(BATCHES="1 1000" WARMUP_S=0.1 "$src/bench/rpc/run_floor.sh" "$build" 0.2 1)
    echo "$out"
    echo "$out" | grep -Eq '^\| 1000 \| [0-9]+ \| [0-9]+ \| [0-9]+ % \|'
    [ "$(echo "$out" | grep -c 'rtt_p99_us=')" -eq 4 ]
    ;;
  fleet)
    out=$(CALLS=50 CACHED_MODELS=20 OPEN_STREAMS=30 "$src/bench/fleet/run_fleet.sh" "$build" "$work" 20 3)
    echo "$out"
    [ "$(echo "$out" | grep -c 'failures=0')" -eq 6 ]
    echo "$out" | grep -q '^open streams .* n=30$'
    ;;
  peers)
    # The peer trainers are an optional layer (README.md, "Set-up in
    # layers"); scripts/test installs it. Without it: skipped, and says so.
    if [ ! -f /usr/include/doublefann.h ] || ! /usr/bin/python3 -c 'import torch, sklearn' 2>/dev/null; then
      echo "bench_smoke_peers: skipped: FANN, PyTorch or scikit-learn missing (scripts/setup peers)"
      exit 77
    fi
    out=$(PEERS_SETUP=0 "$src/bench/peers/run_peers.sh" "$build" "$work" 0.05 1)
    echo "$out"
    for trainer in gyrocomp-lm gyrocomp-gdx fann-rprop fann-batch torch-gdx torch-lbfgs sklearn-lbfgs; do
      echo "$out" | grep -q "^| $trainer | "
    done
    ;;
  *)
    echo "unknown smoke test $what" >&2
    exit 2
    ;;
esac
