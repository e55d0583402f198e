#!/usr/bin/env bash
# Trains the 3x5x1 tanh/linear net on the same data from the same initial
# networks with gyrocomp (traingdx, trainlm), FANN (RPROP, batch), PyTorch
# (SGD with momentum and traingdx's adaptive rate, LBFGS) and scikit-learn
# (MLPRegressor lbfgs), one after another, each pinned to one core, and
# prints the comparison table (compare.py). Traces stay in OUT_DIR.
#
#   bench/peers/run_peers.sh [BUILD_DIR] [OUT_DIR] [MAX_CPU_S] [SEEDS]
#
# Needs libfann-dev, python3-torch and python3-sklearn (Debian packages):
# installs them first (scripts/setup peers) unless PEERS_SETUP=0.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
[ "${PEERS_SETUP:-1}" = 0 ] || "$here/../../scripts/setup" peers >&2
build=${1:-build}
out=${2:-/tmp/gyrocomp-peers}
max_cpu_s=${3:-3}
seeds=${4:-5}
py=/usr/bin/python3
mkdir -p "$out"
# One core, one thread for everyone (the shared machine keeps its other core).
core=$(($(nproc) - 1))
pin=(taskset -c "$core" env OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 MKL_NUM_THREADS=1)

floor=$("$build/bench/peers/gyrocomp-peer-data" --out "$out" --seeds "$seeds" | sed 's/noise_variance=//')
cc -O2 -Wall -o "$out/fann_peer" "$here/fann_peer.c" -ldoublefann -lm

run() {  # name command...
  echo "peers: $1" >&2
  "${pin[@]}" "${@:2}" > "$out/$1.csv"
}
run gyrocomp-lm "$build/bench/peers/gyrocomp-peer-train" --dir "$out" --trainer lm --max-cpu-s "$max_cpu_s"
run gyrocomp-gdx "$build/bench/peers/gyrocomp-peer-train" --dir "$out" --trainer gdx --max-cpu-s "$max_cpu_s"
run fann-rprop "$out/fann_peer" "$out" rprop "$max_cpu_s"
run fann-batch "$out/fann_peer" "$out" batch "$max_cpu_s"
run torch-gdx "$py" "$here/torch_peer.py" "$out" gdx "$max_cpu_s"
run torch-lbfgs "$py" "$here/torch_peer.py" "$out" lbfgs "$max_cpu_s"
run sklearn-lbfgs "$py" "$here/sklearn_peer.py" "$out" "$max_cpu_s"

echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
for factor in 1.02 1.10; do
  echo
  "$py" "$here/compare.py" "$floor" "$factor" "$out"/*-*.csv
done
