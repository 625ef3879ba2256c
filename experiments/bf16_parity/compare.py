#!/usr/bin/env python3
"""The bf16 parity table and curves (README.md here), from the training logs alone.

usage: compare.py   (run from anywhere; reads the logs named below, writes results.md and
                     parity_{flat,bumpy}.png here; the plots need gnuplot)
Per policy and run: the milestone (first iteration whose lin_vel_error_mps < 0.2 m/s), and over
the last 50 iterations of the budget the means of terrain_level, lin_vel_error_mps,
mean_step_reward and learning_time_s. bf16 passes a figure when its distance to the mean of the
two float32 seeds is at most the distance between those seeds (their run-to-run spread).
"""
import csv
import os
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
    logs = os.path.join(HERE, "logs")
    return [("fp32, seed 1", os.path.join(ROOT, "artifacts/policies", f"{policy}_log.csv")),
            ("fp32, seed 2", os.path.join(logs, f"{policy}_fp32_seed2_log.csv")),
            ("bf16, seed 1", os.path.join(logs, f"{policy}_bf16_seed1_log.csv"))]


def summary(rows):
    milestone = next((int(r["iteration"]) for r in rows if r["lin_vel_error_mps"] < 0.2), None)
    tail = rows[-WINDOW:]
    means = {key: sum(r[key] for r in tail) / len(tail) for key, _ in FIGURES}
    return milestone, means


def verdict(fp32, bf16):
    if None in fp32 or bf16 is None:
        return "n/a"
    mean, spread = (fp32[0] + fp32[1]) / 2, abs(fp32[0] - fp32[1])
    return "yes" if abs(bf16 - mean) <= spread else "no"


def plot(policy, data):
    script = [f'set terminal pngcairo size 1000,420 font ",10"',
              f'set output "{os.path.join(HERE, "parity_" + policy + ".png")}"',
              'set datafile separator ","', "set key top right", "set grid",
              "set multiplot layout 1,2", 'set xlabel "iteration"']
    for column, label in [("lin_vel_error_mps", "v_xy error (m/s), 20-iteration mean"),
                          ("mean_step_reward", "reward per step, 20-iteration mean")]:
        script.append(f'set title "{policy}: {label}"')
        parts = []
        for name, rows in data:
            values = [r[column] for r in rows]
            smooth = [sum(values[max(0, i - 19):i + 1]) / len(values[max(0, i - 19):i + 1])
                      for i in range(len(values))]
            path = os.path.join(HERE, "logs", f".{policy}_{column}_{name[:4]}{name[-1]}.dat")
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
                path = os.path.join(HERE, "logs", f".{policy}_{column}_{name[:4]}{name[-1]}.dat")
                if os.path.exists(path):
                    os.remove(path)


def main():
    lines = ["# bf16 parity: results", "",
             "Written by `compare.py` from the training logs. Milestone: first iteration with "
             "v_xy error < 0.2 m/s; other figures: means over the last "
             f"{WINDOW} iterations of the budget. 'within' = bf16's distance to the mean of the "
             "two float32 seeds is at most the distance between them.", ""]
    for policy, budget in BUDGET.items():
        available = [(n, p) for n, p in runs(policy) if os.path.exists(p)]
        if len(available) < 3:
            print(f"compare.py: {policy}: missing logs, skipped", file=sys.stderr)
            continue
        data = [(n, read(p, budget)) for n, p in available]
        stats = [summary(rows) for _, rows in data]
        lines += [f"## {policy} ({budget} iterations, quick profile)", "",
                  "| run | milestone | " + " | ".join(label for _, label in FIGURES) + " |",
                  "|---|---|" + "---|" * len(FIGURES)]
        for (name, _), (milestone, means) in zip(data, stats):
            lines.append(f"| {name} | {milestone if milestone else 'not reached'} | " +
                         " | ".join(f"{means[k]:.4g}" for k, _ in FIGURES) + " |")
        checks = [verdict([stats[0][0], stats[1][0]], stats[2][0])]
        checks += ["(speed)" if k == "learning_time_s" else
                   verdict([stats[0][1][k], stats[1][1][k]], stats[2][1][k]) for k, _ in FIGURES]
        lines += ["| bf16 within the fp32 spread | " + " | ".join(checks) + " |", "",
                  f"![{policy}](parity_{policy}.png)", ""]
        plot(policy, data)
    with open(os.path.join(HERE, "results.md"), "w") as f:
        f.write("\n".join(lines))
    print("\n".join(lines))


if __name__ == "__main__":
    main()
