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
import csv
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
BUDGET = 750
WINDOW = 50
SMOOTH = 20
START_MPS = 0.5
FIGURES = [("terrain_level", "terrain level"), ("lin_vel_error_mps", "v_xy error (m/s)"),
           ("mean_step_reward", "reward per step"), ("fall_rate", "fall rate")]
CURVES = [("lin_vel_error_mps", "v_{xy} error (m/s)"), ("terrain_level", "terrain level"),
          ("mean_step_reward", "reward per step")]


def read(path):
    with open(path) as f:
        rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]
    return [r for r in rows if r["iteration"] <= BUDGET]


def smooth(values):
    return [sum(values[max(0, i - SMOOTH + 1):i + 1]) / len(values[max(0, i - SMOOTH + 1):i + 1])
            for i in range(len(values))]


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
    error = smooth([r["lin_vel_error_mps"] for r in rows])
    start = next((int(r["iteration"]) for r, e in zip(rows, error) if e < START_MPS), None)
    tail = rows[-WINDOW:]
    return start, {key: sum(r[key] for r in tail) / len(tail) for key, _ in FIGURES}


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
    script = ['set terminal pngcairo size 1500,420 font ",10"',
              f'set output "{os.path.join(HERE, "parity_stairs.png")}"',
              'set datafile separator ","', "set grid", "set multiplot layout 1,3",
              'set xlabel "iteration"']
    paths = []
    for column, label in CURVES:
        script.append(f'set title "stairs, quick: {label}, {SMOOTH}-iteration mean"')
        parts = []
        for name, rows in data:
            path = os.path.join(HERE, "logs", f".{column}_{re.sub(r'[^a-z0-9]+', '_', name)}.dat")
            paths.append(path)
            with open(path, "w") as f:
                f.writelines(f"{int(r['iteration'])},{v}\n"
                             for r, v in zip(rows, smooth([r[column] for r in rows])))
            parts.append(f'"{path}" using 1:2 with lines lw 2 title "{name}"')
        script.append("plot " + ", ".join(parts))
    script.append("unset multiplot")
    try:
        subprocess.run(["gnuplot"], input="\n".join(script), text=True, check=True)
    finally:
        for path in paths:
            if os.path.exists(path):
                os.remove(path)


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
