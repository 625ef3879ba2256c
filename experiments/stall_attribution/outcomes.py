#!/usr/bin/env python3
"""The stall attribution table (README.md here) from the evaluation files (h5dump only).

usage: outcomes.py   (run from the repository root or anywhere; prints Markdown)
For each sweep (rows, low) and each cell (policy, terrain type, difficulty scale, speed): the
counts of stuck / fell / finished (and other outcomes) in each of the four settings whose file
artifacts/eval/stall_SWEEP_SETTING.h5 exists, and the mean distance travelled.
"""
import os
import sys
from collections import defaultdict

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "experiments", "diagnosis"))
from rollout_stats import dump, trial_cells  # noqa: E402

SETTINGS = ["simbody_spheres", "simbody_capsules", "mujoco_spheres", "mujoco_capsules"]
SWEEPS = {"rows": "evaluation rows (terrain seed 7), paper-scale policies",
          "low": "validation stairs rows (terrain seed 8)"}


def cells(path):
    """{(policy label, type, scale, speed): (Counter of outcomes, mean distance m, n)}."""
    outcomes = dump(path, "/trials/outcome")
    distance = dump(path, "/trials/distance_m")
    out = defaultdict(lambda: [defaultdict(int), 0.0, 0])
    for i, key in enumerate(trial_cells(path)):
        cell = out[key]
        cell[0][outcomes[i]] += 1
        cell[1] += distance[i]
        cell[2] += 1
    return out


def main():
    print("# Stall attribution: outcomes\n")
    print("Written by `outcomes.py` from `artifacts/eval/stall_*.h5`. Each entry: stuck / fell / "
          "finished (other outcomes in brackets), then the mean distance travelled.\n")
    for sweep, title in SWEEPS.items():
        found = {s: cells(os.path.join(ROOT, "artifacts/eval", f"stall_{sweep}_{s}.h5"))
                 for s in SETTINGS
                 if os.path.exists(os.path.join(ROOT, "artifacts/eval", f"stall_{sweep}_{s}.h5"))}
        if not found:
            continue
        print(f"## {title}\n")
        print("| policy | cell | " + " | ".join(s.replace("_", ", ") for s in found) + " |")
        print("|---|---|" + "---|" * len(found))
        keys = sorted({k for c in found.values() for k in c}, key=lambda k: (k[1], k[2], k[0]))
        for key in keys:
            entries = []
            for setting in found:
                if key not in found[setting]:
                    entries.append("-")
                    continue
                counts, dist, n = found[setting][key]
                other = sum(v for k, v in counts.items() if k not in ("stuck", "fell", "finished"))
                entries.append(f"{counts['stuck']} / {counts['fell']} / {counts['finished']}" +
                               (f" ({other})" if other else "") + f", {dist / n:.1f} m")
            label, kind, scale, speed = key
            print(f"| {label} | {kind} {100 * scale:.0f} %, {speed:g} m/s | " +
                  " | ".join(entries) + " |")
        print()


if __name__ == "__main__":
    main()
