"""Summarises peer traces ("trainer,seed,epoch,cpu_s,mse" CSV files) as a
Markdown table: per trainer, how many initial networks reach the target MSE,
the median CPU time to get there, and the median MSE (as a multiple of the
noise floor) reached within equal CPU budgets.

  /usr/bin/python3 compare.py NOISE_VARIANCE TARGET_FACTOR TRACE.csv...
"""

import csv
import statistics
import sys
from collections import defaultdict

BUDGETS_S = (0.05, 0.2, 1.0, 3.0)


def load(paths):
    runs = defaultdict(list)  # (trainer, seed) -> [(cpu_s, mse)]
    for path in paths:
        with open(path) as f:
            for row in csv.DictReader(f):
                runs[(row["trainer"], row["seed"])].append((float(row["cpu_s"]), float(row["mse"])))
    return runs


def time_to(points, target):
    hits = [t for t, mse in points if mse <= target]
    return min(hits) if hits else None


def best_within(points, budget_s):
    inside = [mse for t, mse in points if t <= budget_s]
    return min(inside) if inside else None


def fmt(v, spec):
    return "-" if v is None else format(v, spec)


def main():
    floor, factor = float(sys.argv[1]), float(sys.argv[2])
    target = factor * floor
    runs = load(sys.argv[3:])
    trainers = sorted({trainer for trainer, _ in runs})
    print(f"target MSE {target:.6g} ({factor} x noise floor {floor:.6g}); "
          "times are CPU seconds, median over initial networks")
    print()
    header = "| trainer | reach target | time to target (s) | " + " | ".join(
        f"MSE/floor at {b:g} s" for b in BUDGETS_S) + " |"
    print(header)
    print("|" + "---|" * (3 + len(BUDGETS_S)))
    for trainer in trainers:
        seeds = [s for t, s in runs if t == trainer]
        times = [time_to(runs[(trainer, s)], target) for s in seeds]
        reached = [t for t in times if t is not None]
        # Unreached counts as slower than any reached time for the median.
        ranked = sorted(reached) + [float("inf")] * (len(times) - len(reached))
        median_time = statistics.median(ranked) if ranked else None
        cells = []
        for b in BUDGETS_S:
            values = [best_within(runs[(trainer, s)], b) for s in seeds]
            values = [float("inf") if v is None else v / floor for v in values]
            m = statistics.median(values)
            cells.append("-" if m == float("inf") else f"{m:.3f}")
        time_cell = "not reached" if median_time in (None, float("inf")) else f"{median_time:.3f}"
        print(f"| {trainer} | {len(reached)}/{len(times)} | {time_cell} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
