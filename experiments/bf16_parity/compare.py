#!/usr/bin/env python3
"""The bf16 parity table and curves (README.md here), from the training logs alone.

usage: compare.py   (run from anywhere; reads the logs named below, writes results.md and
                     parity_{flat,bumpy}.png here; the plots need gnuplot)
Per policy and run (float32 at seed 1 is the committed log; every other run is a log in logs/
named POLICY_PRECISION_seedN_log.csv): the milestone (first iteration whose lin_vel_error_mps <
0.2 m/s), and over the last 50 iterations of the budget the means of terrain_level,
lin_vel_error_mps, mean_step_reward and learning_time_s. A bf16 run passes a figure when its
distance to the mean of the float32 seeds is at most their spread (largest minus smallest); a
milestone never reached counts as one iteration past the budget.
"""
import csv
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
BUDGET = {"flat": 1000, "bumpy": 750}
WINDOW = 50
FIGURES = [("terrain_level", "terrain level"), ("lin_vel_error_mps", "v_xy error (m/s)"),
           ("mean_step_reward", "reward per step"), ("learning_time_s", "learning s / iteration")]


def read(path, budget):
    with open(path) as f:
        rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]
    return [r for r in rows if r["iteration"] <= budget]


def runs(policy):
    """(precision, seed, path) of every run of `policy`: fp32 first, then bf16, by seed."""
    found = [("fp32", 1, os.path.join(ROOT, "artifacts/policies", f"{policy}_log.csv"))]
    logs = os.path.join(HERE, "logs")
    for name in sorted(os.listdir(logs)) if os.path.isdir(logs) else []:
        m = re.fullmatch(rf"{policy}_(fp32|bf16)_seed(\d+)_log\.csv", name)
        if m:
            found.append((m.group(1), int(m.group(2)), os.path.join(logs, name)))
    return sorted(found, key=lambda r: (r[0] != "fp32", r[1]))


def summary(rows):
    milestone = next((int(r["iteration"]) for r in rows if r["lin_vel_error_mps"] < 0.2), None)
    tail = rows[-WINDOW:]
    means = {key: sum(r[key] for r in tail) / len(tail) for key, _ in FIGURES}
    return milestone, means


def verdict(fp32, bf16, never):
    """Whether bf16's distance to the mean of the fp32 values is at most their spread (max - min);
    a milestone never reached counts as `never` (one past the budget)."""
    values = [never if v is None else v for v in fp32]
    value = never if bf16 is None else bf16
    mean, spread = sum(values) / len(values), max(values) - min(values)
    return "yes" if abs(value - mean) <= spread else "no"


def Slug(name):
    return re.sub(r"[^a-z0-9]+", "_", name.lower())


def plot(policy, data):
    script = [f'set terminal pngcairo size 1000,420 font ",10"',
              f'set output "{os.path.join(HERE, "parity_" + policy + ".png")}"',
              'set datafile separator ","', "set key top right", "set grid",
              "set multiplot layout 1,2", 'set xlabel "iteration"']
    for column, label, key in [("lin_vel_error_mps", "v_{xy} error (m/s), 20-iteration mean",
                                "top right"),
                               ("mean_step_reward", "reward per step, 20-iteration mean",
                                "bottom right")]:
        script.append(f'set title "{policy}: {label}"')
        script.append(f"set key {key}")
        parts = []
        for name, rows in data:
            values = [r[column] for r in rows]
            smooth = [sum(values[max(0, i - 19):i + 1]) / len(values[max(0, i - 19):i + 1])
                      for i in range(len(values))]
            path = os.path.join(HERE, "logs", f".{policy}_{column}_{Slug(name)}.dat")
            with open(path, "w") as f:
                f.writelines(f"{int(r['iteration'])},{v}\n" for r, v in zip(rows, smooth))
            parts.append(f'"{path}" using 1:2 with lines lw 2 title "{name}"')
        script.append("plot " + ", ".join(parts))
    script.append("unset multiplot")
    try:
        subprocess.run(["gnuplot"], input="\n".join(script), text=True, check=True)
    finally:
        for name, _ in data:
            for column in ("lin_vel_error_mps", "mean_step_reward"):
                path = os.path.join(HERE, "logs", f".{policy}_{column}_{Slug(name)}.dat")
                if os.path.exists(path):
                    os.remove(path)


def main():
    lines = ["# bf16 parity: results", "",
             "Written by `compare.py` from the training logs. Milestone: first iteration with "
             "v_xy error < 0.2 m/s; other figures: means over the last "
             f"{WINDOW} iterations of the budget. A bf16 run is 'within' the spread when its "
             "distance to the mean of the float32 seeds is at most their spread (largest minus "
             "smallest; a milestone never reached counts as one past the budget).", ""]
    for policy, budget in BUDGET.items():
        available = [(f"{prec}, seed {seed}", prec, p) for prec, seed, p in runs(policy)
                     if os.path.exists(p)]
        if not any(prec == "bf16" for _, prec, _ in available) or \
                sum(prec == "fp32" for _, prec, _ in available) < 2:
            print(f"compare.py: {policy}: needs two fp32 runs and a bf16 run, skipped",
                  file=sys.stderr)
            continue
        data = [(n, read(p, budget)) for n, _, p in available]
        precisions = [prec for _, prec, _ in available]
        stats = [summary(rows) for _, rows in data]
        lines += [f"## {policy} ({budget} iterations, quick profile)", "",
                  "| run | milestone | " + " | ".join(label for _, label in FIGURES) + " |",
                  "|---|---|" + "---|" * len(FIGURES)]
        for (name, _), (milestone, means) in zip(data, stats):
            lines.append(f"| {name} | {milestone if milestone else 'not reached'} | " +
                         " | ".join(f"{means[k]:.4g}" for k, _ in FIGURES) + " |")
        fp32 = [st for st, prec in zip(stats, precisions) if prec == "fp32"]
        for (name, _), st, prec in zip(data, stats, precisions):
            if prec != "bf16":
                continue
            checks = [verdict([f[0] for f in fp32], st[0], budget + 1)]
            checks += ["(speed)" if k == "learning_time_s" else
                       verdict([f[1][k] for f in fp32], st[1][k], None) for k, _ in FIGURES]
            lines.append(f"| {name} within the fp32 spread | " + " | ".join(checks) + " |")
        lines += ["", f"![{policy}](parity_{policy}.png)", ""]
        plot(policy, data)
    with open(os.path.join(HERE, "results.md"), "w") as f:
        f.write("\n".join(lines))
    print("\n".join(lines))


if __name__ == "__main__":
    main()
