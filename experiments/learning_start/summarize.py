#!/usr/bin/env python3
"""The learning-start table and curves (README.md here), from the training logs alone.

usage: summarize.py   (run from anywhere; reads logs/*_log.csv and the reference logs named
                       below, writes results.md and learning_start_<curriculum>.png here; the
                       plots need gnuplot)
Per run: the learning start (first iteration whose 20-iteration mean lin_vel_error_mps is below
0.5 m/s), the policy steps until then (512 robots x 24 steps per iteration at the quick profile),
the steady start (the same with 20-iteration mean episodes of at least 400 steps, 8 s: added
after the std 1.0 runs tracked the speed while every episode ended in a fall),
the terrain level and fall rate as means of iterations 351-400 and, for runs that reached 750,
of iterations 701-750. Per variant: the starts' median and range over its seeds (a start not
reached counts as 'not by' the run's length). Reference rows: the blind runs of the committed
quick policy (old physics) and of experiments/physics_parity (blind, new physics).
"""
import os
import re
import statistics
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.dirname(HERE))
import training_logs  # noqa: E402

STEPS_PER_ITERATION = 512 * 24
TARGET_ITERATION = 244  # 3 million policy steps
WINDOWS = [(400, "351-400"), (750, "701-750")]
CURVES = [("lin_vel_error_mps", "v_{xy} error (m/s)"), ("mean_episode_length", "episode length"),
          ("terrain_level", "terrain level"), ("action_std", "action std")]
REFERENCES = {
    "stairs": [("pd_blind_oldphysics", 1, "artifacts/policies/stairs_log.csv"),
               ("pd_blind", 1, "experiments/physics_parity/logs/stairs_new_seed1_log.csv"),
               ("pd_blind", 2, "experiments/physics_parity/logs/stairs_new_seed2_log.csv")],
    "generalist": [("pd_blind_oldphysics", 1, "artifacts/policies/generalist_log.csv")],
}


def runs():
    """(curriculum, variant, seed, path) of every log, references first."""
    found = [(c, v, s, os.path.join(ROOT, p)) for c, refs in REFERENCES.items()
             for v, s, p in refs]
    logs = os.path.join(HERE, "logs")
    for name in sorted(os.listdir(logs)) if os.path.isdir(logs) else []:
        m = re.fullmatch(r"(stairs|generalist)_([a-z0-9_]+)_seed(\d+)_log\.csv", name)
        if m:
            found.append((m.group(1), m.group(2), int(m.group(3)), os.path.join(logs, name)))
    return [r for r in found if os.path.exists(r[3])]


def window_mean(rows, end, key):
    if not rows or rows[-1]["iteration"] < end:
        return None
    return training_logs.tail_mean([r for r in rows if r["iteration"] <= end], key, 50)


def fmt(v, digits=2):
    return "-" if v is None else f"{v:.{digits}f}"


def main():
    found = runs()
    if not found:
        sys.exit("summarize.py: no training logs found")
    lines = ["# Learning start: results", "",
             "Written by `summarize.py` from the training logs (quick profile, 512 robots). "
             "Start: first iteration whose 20-iteration mean v_xy error is below 0.5 m/s "
             f"(the target: by iteration {TARGET_ITERATION}, 3 million policy steps). Level and "
             "falls: means over the iterations named.", ""]
    for curriculum in ("stairs", "generalist"):
        mine = [r for r in found if r[0] == curriculum]
        if not mine:
            continue
        lines += [f"## {curriculum}", "",
                  "| variant | seed | iterations run | start | steps to start (M) | steady start | "
                  "level 351-400 | falls 351-400 | level 701-750 | falls 701-750 |",
                  "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
        series, starts = [], {}
        for _, variant, seed, path in mine:
            rows = training_logs.read(path, 750)
            start = training_logs.learning_start(rows)
            steady = training_logs.steady_start(rows)
            n = int(rows[-1]["iteration"])
            starts.setdefault(variant, []).append((start, n, steady))
            cells = [fmt(window_mean(rows, end, k)) for end, _ in WINDOWS
                     for k in ("terrain_level", "fall_rate")]
            lines.append(f"| {variant} | {seed} | {n} | {start if start else f'not by {n}'} | "
                         f"{fmt(start * STEPS_PER_ITERATION / 1e6 if start else None, 1)} | "
                         f"{steady if steady else f'not by {n}'} | " +
                         " | ".join(cells) + " |")
            series.append((f"{variant} s{seed}", rows))
        lines += ["", "| variant | seeds | start: median (range) | seeds by "
                  f"{TARGET_ITERATION} | steady start: median (range) | seeds by "
                  f"{TARGET_ITERATION} |", "|---|---:|---|---:|---|---:|"]
        for variant, s in starts.items():
            cells = []
            for index in (0, 2):
                values = [r[index] if r[index] else r[1] + 1 for r in s]
                reached = sum(1 for r in s if r[index] and r[index] <= TARGET_ITERATION)
                rng = f"{min(values)}-{max(values)}" if len(values) > 1 else f"{values[0]}"
                open_end = " (some not reached: run length + 1)" if any(
                    r[index] is None for r in s) else ""
                cells.append(f"{statistics.median(values):.0f} ({rng}){open_end} | "
                             f"{reached} of {len(s)}")
            lines.append(f"| {variant} | {len(s)} | " + " | ".join(cells) + " |")
        png = os.path.join(HERE, f"learning_start_{curriculum}.png")
        training_logs.plot(png, f"{curriculum}, quick", CURVES, series, width=1800)
        lines += ["", f"![{curriculum}](learning_start_{curriculum}.png)", ""]
    with open(os.path.join(HERE, "results.md"), "w") as f:
        f.write("\n".join(lines))
    print("\n".join(lines))


if __name__ == "__main__":
    main()
