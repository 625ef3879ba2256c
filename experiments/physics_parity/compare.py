#!/usr/bin/env python3
"""The physics parity table and curves (README.md here), from the training logs alone.

usage: compare.py   (run from anywhere; reads the logs named below, writes results.md and
                     parity_stairs.png here; the plot needs gnuplot)
Runs: old physics at seed 1 is the committed log (artifacts/policies/stairs_log.csv); every other
run is a log in logs/ named stairs_{old,new}_seedN_log.csv. Figures per run: the learning start
(first iteration whose 20-iteration mean lin_vel_error_mps is below 0.5 m/s, as the perception
issue measures it), and over the last 50 iterations the means of terrain_level,
lin_vel_error_mps, mean_step_reward and fall_rate. A new-physics run passes a figure when its
distance to the mean of the old-physics seeds is at most their spread (largest minus smallest);
a start never reached counts as one iteration past the budget. The curve check: the share of
iterations at which the new run's 20-iteration mean lies inside the old seeds' band (their
20-iteration means' minimum to maximum).
"""
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from training_logs import SMOOTH, START_MPS, learning_start, smooth  # noqa: E402
import training_logs  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
BUDGET = 750
WINDOW = 50
FIGURES = [("terrain_level", "terrain level"), ("lin_vel_error_mps", "v_xy error (m/s)"),
           ("mean_step_reward", "reward per step"), ("fall_rate", "fall rate")]
CURVES = [("lin_vel_error_mps", "v_{xy} error (m/s)"), ("terrain_level", "terrain level"),
          ("mean_step_reward", "reward per step")]


def read(path):
    return training_logs.read(path, BUDGET)


def runs():
    """(physics, seed, path) of every run: old physics first, then new, by seed."""
    found = [("old", 1, os.path.join(ROOT, "artifacts/policies/stairs_log.csv"))]
    logs = os.path.join(HERE, "logs")
    for name in sorted(os.listdir(logs)) if os.path.isdir(logs) else []:
        m = re.fullmatch(r"stairs_(old|new)_seed(\d+)_log\.csv", name)
        if m:
            found.append((m.group(1), int(m.group(2)), os.path.join(logs, name)))
    return sorted(found, key=lambda r: (r[0] != "old", r[1]))


def summary(rows):
    return learning_start(rows), {key: training_logs.tail_mean(rows, key, WINDOW)
                                  for key, _ in FIGURES}


def verdict(old, value):
    mean, spread = sum(old) / len(old), max(old) - min(old)
    return "yes" if abs(value - mean) <= spread else "no"


def inside_band(old_rows, new_rows, column):
    """Share of iterations at which the new run's smoothed curve is inside the old seeds' band."""
    old = [smooth([r[column] for r in rows]) for rows in old_rows]
    new = smooth([r[column] for r in new_rows])
    n = min(len(new), *(len(o) for o in old))
    inside = sum(min(o[i] for o in old) <= new[i] <= max(o[i] for o in old) for i in range(n))
    return inside / n if n else 0.0


def plot(data):
    training_logs.plot(os.path.join(HERE, "parity_stairs.png"), "stairs, quick", CURVES, data)


def main():
    available = [(f"{physics} physics, seed {seed}", physics, p) for physics, seed, p in runs()
                 if os.path.exists(p)]
    if sum(ph == "old" for _, ph, _ in available) < 2 or not any(ph == "new"
                                                                  for _, ph, _ in available):
        sys.exit("compare.py: needs two old-physics runs and a new-physics run "
                 f"(found {[n for n, _, _ in available]})")
    data = [(n, read(p)) for n, _, p in available]
    physics = [ph for _, ph, _ in available]
    stats = [summary(rows) for _, rows in data]
    lines = ["# Physics parity: results", "",
             "Written by `compare.py` from the training logs (quick stairs expert, "
             f"{BUDGET} iterations). Start: first iteration whose {SMOOTH}-iteration mean v_xy "
             f"error is below {START_MPS} m/s; other figures: means over the last {WINDOW} "
             "iterations. 'Within': distance to the mean of the old-physics seeds at most their "
             "spread (a start never reached counts as one past the budget). 'Inside the band': "
             f"share of iterations whose {SMOOTH}-iteration mean lies between the old seeds'.", "",
             "| run | start | " + " | ".join(label for _, label in FIGURES) + " |",
             "|---|---|" + "---|" * len(FIGURES)]
    for (name, _), (start, means) in zip(data, stats):
        lines.append(f"| {name} | {start if start else 'not reached'} | " +
                     " | ".join(f"{means[k]:.4g}" for k, _ in FIGURES) + " |")
    old = [st for st, ph in zip(stats, physics) if ph == "old"]
    old_rows = [rows for (_, rows), ph in zip(data, physics) if ph == "old"]
    never = BUDGET + 1
    bands = []
    for (name, rows), st, ph in zip(data, stats, physics):
        if ph != "new":
            continue
        checks = [verdict([never if o[0] is None else o[0] for o in old],
                          never if st[0] is None else st[0])]
        checks += [verdict([o[1][k] for o in old], st[1][k]) for k, _ in FIGURES]
        lines.append(f"| {name} within the old spread | " + " | ".join(checks) + " |")
        band = ", ".join(f"{label} {100 * inside_band(old_rows, rows, column):.0f} %"
                         for column, label in CURVES)
        bands += ["", f"{name}, inside the old seeds' band: {band}."]
    lines += bands
    lines += ["", "![stairs](parity_stairs.png)", ""]
    plot(data)
    with open(os.path.join(HERE, "results.md"), "w") as f:
        f.write("\n".join(lines))
    print("\n".join(lines))


if __name__ == "__main__":
    main()
