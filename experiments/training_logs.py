"""Shared readers of training logs (`*_log.csv`, one row per iteration) for the experiments'
summary scripts: the learning start as the perception issue measures it, tail means, and curves
drawn with gnuplot.
"""
import csv
import os
import re
import subprocess

SMOOTH = 20       # iterations of the running mean
START_MPS = 0.5   # walking: the running mean of lin_vel_error_mps below this
COLORS = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2",
          "#7f7f7f", "#bcbd22", "#17becf", "#000000", "#aec7e8", "#ffbb78", "#98df8a"]


def read(path, budget=None):
    with open(path) as f:
        rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]
    return [r for r in rows if budget is None or r["iteration"] <= budget]


def smooth(values, window=SMOOTH):
    return [sum(values[max(0, i - window + 1):i + 1]) / len(values[max(0, i - window + 1):i + 1])
            for i in range(len(values))]


def learning_start(rows):
    """First iteration whose SMOOTH-iteration mean v_xy error is below START_MPS, else None."""
    error = smooth([r["lin_vel_error_mps"] for r in rows])
    return next((int(r["iteration"]) for r, e in zip(rows, error) if e < START_MPS), None)


def steady_start(rows, min_episode_steps=400):
    """First iteration whose SMOOTH-iteration means have v_xy error below START_MPS and episodes
    of at least min_episode_steps (8 s at 50 Hz), else None: robots that lurch forward and fall
    can track the command's speed for a few seconds without walking."""
    error = smooth([r["lin_vel_error_mps"] for r in rows])
    length = smooth([r["mean_episode_length"] for r in rows])
    return next((int(r["iteration"]) for r, e, n in zip(rows, error, length)
                 if e < START_MPS and n >= min_episode_steps), None)


def tail_mean(rows, key, window):
    tail = rows[-window:]
    return sum(r[key] for r in tail) / len(tail)


def plot(png, title, curves, series, width=1500):
    """One panel per (column, label) of `curves`; `series` is [(name, rows)]. Needs gnuplot."""
    script = [f'set terminal pngcairo size {width},420 font ",10"', f'set output "{png}"',
              'set datafile separator ","', "set grid", f"set multiplot layout 1,{len(curves)}",
              'set xlabel "iteration"']
    paths = []
    folder = os.path.dirname(png)
    for column, label in curves:
        script.append(f'set title "{title}: {label}, {SMOOTH}-iteration mean"')
        parts = []
        for name, rows in series:
            path = os.path.join(folder, f".{column}_{re.sub(r'[^a-z0-9]+', '_', name)}.dat")
            paths.append(path)
            with open(path, "w") as f:
                f.writelines(f"{int(r['iteration'])},{v}\n"
                             for r, v in zip(rows, smooth([r[column] for r in rows])))
            color = COLORS[len(parts) % len(COLORS)]
            parts.append(f'"{path}" using 1:2 with lines lw 2 lc rgb "{color}" '
                         f'title "{name}" noenhanced')
        script.append("plot " + ", ".join(parts))
    script.append("unset multiplot")
    try:
        subprocess.run(["gnuplot"], input="\n".join(script), text=True, check=True)
    finally:
        for path in paths:
            if os.path.exists(path):
                os.remove(path)
