#!/usr/bin/python3
"""A test station: train on CSV records, compensate a bench run live, evaluate.

    station.py --server 127.0.0.1:50051 --serial GYRO-17 --live run3.csv run1.csv run2.csv

Trains a new version of the gyro on the training CSV files and points the
alias "candidate" at it, then streams the live run to it batch by batch as a
bench would (here read from a CSV file), then scores the candidate on that
run. The token, when the server needs one, comes from $GYROCOMP_TOKEN
(docs/PYTHON.md walks through it).
"""

import argparse
import os
import sys
from typing import Iterator

import numpy as np

import gyrocomp


def bench(path: str, batch_samples: int) -> Iterator[gyrocomp.Batch]:
    """Stands in for the bench's acquisition loop: one batch at a time."""
    [record] = gyrocomp.read_csv(path)
    for start in range(0, len(record), batch_samples):
        part = record.slice(start, start + batch_samples)
        yield gyrocomp.Batch(part.t_s, part.bias_hz, part.intensity_v, name=record.name)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--server", default="127.0.0.1:50051")
    parser.add_argument("--serial", required=True)
    parser.add_argument("--live", required=True, help="CSV file played as the live run")
    parser.add_argument("--batch-samples", type=int, default=10)
    parser.add_argument("training", nargs="+", help="training CSV files")
    args = parser.parse_args()

    with gyrocomp.Client(args.server, token=os.environ.get("GYROCOMP_TOKEN")) as client:
        # 1. Train: one new version per call; the server reports progress.
        phases = []

        def on_progress(p: gyrocomp.TrainProgress) -> None:
            if not phases or phases[-1] != p.phase:
                phases.append(p.phase)
                print(f"  training: {p.phase}")

        result = client.train(args.serial, args.training, on_progress=on_progress,
                              station_id="bench-03", set_alias="candidate")
        print(f"trained {result.serial} version {result.version}: {result.recipe} "
              f"{result.selected or result.architecture}, held-out std ratio "
              f"{result.heldout_ratio:.3f}")

        # 2. Compensate live: the answers arrive while the bench still sends.
        compensated, flagged = [], 0
        with client.compensate(args.serial, bench(args.live, args.batch_samples),
                               selector="candidate") as stream:
            print(f"compensating with version {stream.info.version} "
                  f"({stream.info.resolved_from})")
            for out in stream:
                compensated.append(out.compensated_bias_hz)
                # Any flag but warm-up asks for a look (gyrocomp.SampleFlag).
                look = out.flags & ~np.uint32(gyrocomp.SampleFlag.WARM_UP)
                flagged += int(np.count_nonzero(look))
        compensated = np.concatenate(compensated)
        print(f"compensated {len(compensated)} samples, {flagged} flagged, "
              f"std {np.std(compensated, ddof=1):.4g} Hz")

        # 3. Evaluate the candidate on the run: std, stability, Allan deviation.
        overall = client.evaluate(args.serial, [args.live], selector="candidate").overall
        print(f"evaluated: std {overall.std_before_hz:.4g} -> {overall.std_after_hz:.4g} Hz "
              f"(ratio {overall.ratio:.3f})")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except gyrocomp.Error as e:
        print(f"station: {e}", file=sys.stderr)  # e.g. "NOT_FOUND: no gyro with serial ..."
        sys.exit(1)
