#!/usr/bin/env python3
"""Per-cell steering statistics from an evaluation file's rollouts (h5dump only, no numpy).

usage: rollout_stats.py EVAL.h5
For every cell (policy, type, scale, speed): outcomes, and over the live samples of its trials
the mean |yaw|, the mean yaw-rate command, the least-squares gain of the measured yaw rate on
the commanded one (1 = follows it), the share of samples whose yaw-rate command is saturated
(|w_cmd| >= 0.99 rad/s) and the mean |y - centre| at the trial's end.
"""
import re
import subprocess
import sys
from collections import defaultdict


def dump(path, dataset):
    text = subprocess.run(["h5dump", "-d", dataset, "-y", "-w", "0", path], check=True,
                          capture_output=True, text=True).stdout
    body = text[text.index("DATA {") + 6:text.rindex("}")]
    return [float(v) if re.match(r"^-?[0-9.eE+-]+$|^nan$|^-?inf$", v) else v.strip('"')
            for v in re.findall(r'"[^"]*"|[^,\s{}]+', body)]


def trial_cells(path):
    """Each trial's cell (policy label, terrain type, difficulty scale, speed), in file order."""
    labels = dump(path, "/policies/label")
    policy = [int(v) for v in dump(path, "/trials/policy")]
    types = dump(path, "/trials/terrain_type")
    scales = dump(path, "/trials/difficulty_scale")
    speeds = dump(path, "/trials/velocity_mps")
    return [(labels[p], types[i], scales[i], speeds[i]) for i, p in enumerate(policy)]


def main(path):
    policy = [int(v) for v in dump(path, "/trials/policy")]
    names = dump(path, "/policies/label")
    types = dump(path, "/trials/terrain_type")
    scales = dump(path, "/trials/difficulty_scale")
    speeds = dump(path, "/trials/velocity_mps")
    outcomes = dump(path, "/trials/outcome")
    offsets = [int(v) for v in dump(path, "/trials/rollout_offset")]
    lengths = [int(v) for v in dump(path, "/trials/rollout_length")]
    rpy = dump(path, "/rollouts/rpy_GB_rad")
    w = dump(path, "/rollouts/w_GB_B")
    cmd = dump(path, "/rollouts/command")
    p = dump(path, "/rollouts/p_GB_G")
    start_y = dump(path, "/trials/start_y_offset_m")
    cells = defaultdict(list)
    for i in range(len(policy)):
        cells[(names[policy[i]], types[i], scales[i], speeds[i])].append(i)
    print("| policy | terrain | scale | v (m/s) | outcomes | mean abs yaw (rad) | mean yaw-rate cmd"
          " (rad/s) | gain w / w_cmd | saturated | final abs y offset (m) |")
    print("|---|---|---:|---:|---|---:|---:|---:|---:|---:|")
    for key, rows in cells.items():
        n = sxy = sxx = yaw = wc = sat = 0.0
        final_y = 0.0
        counts = defaultdict(int)
        for i in rows:
            counts[outcomes[i]] += 1
            for k in range(offsets[i], offsets[i] + lengths[i]):
                c, m = cmd[3 * k + 2], w[3 * k + 2]
                n += 1
                sxy += c * m
                sxx += c * c
                yaw += abs(rpy[3 * k + 2])
                wc += c
                sat += abs(c) >= 0.99
            if lengths[i]:
                last = offsets[i] + lengths[i] - 1
                final_y += abs(p[3 * last + 1] - (p[3 * offsets[i] + 1] - start_y[i]))
        outcome_text = ", ".join(f"{k} {v}" for k, v in sorted(counts.items()))
        print(f"| {key[0]} | {key[1]} | {key[2]:g} | {key[3]:g} | {outcome_text} | "
              f"{yaw / max(n, 1):.3f} | {wc / max(n, 1):.3f} | {sxy / sxx if sxx else float('nan'):.2f} | "
              f"{sat / max(n, 1):.2f} | {final_y / len(rows):.2f} |")


if __name__ == "__main__":
    main(sys.argv[1])
