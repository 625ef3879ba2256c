#!/usr/bin/env python3
"""What holds a stuck robot (README.md here): the last 2 s of the first stuck trials of each cell.

usage: holds.py EVAL.h5 [TRIALS_PER_CELL]   (h5dump only; default 3 trials per cell)
Per stuck trial, averaged over the samples of its last 2 s: where it is (x along the course and
within its 8 m section), base speed, the feet's contact forces (mean horizontal / vertical force
in N, LF LH RF RH; a foot pressed against a riser has a large horizontal one and no vertical
one, and then does not count as touching in foot_contact), the bodies whose non-foot shapes
carry contact force (mean |F| in N, those above 5 N), and what the policy
commands: the commanded v_x, and per leg the knee target minus the knee angle (rad; a knee
driven against a held shank shows a large, steady error).
"""
import os
import re
import subprocess
import sys
from collections import defaultdict

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "diagnosis"))
from rollout_stats import dump, trial_cells  # noqa: E402


def attribute(path, name):
    """A string-array attribute of /rollouts."""
    text = subprocess.run(["h5dump", "-a", f"/rollouts/{name}", path], check=True,
                          capture_output=True, text=True).stdout
    data = text[text.index("DATA {") + 6:]
    return re.findall(r'"([^"]*)"', data[:data.index("}")])


def main(path, per_cell=3):
    keys = trial_cells(path)
    outcomes = dump(path, "/trials/outcome")
    offsets = [int(v) for v in dump(path, "/trials/rollout_offset")]
    lengths = [int(v) for v in dump(path, "/trials/rollout_length")]
    bodies = attribute(path, "body_names")
    nb = len(bodies)
    t = dump(path, "/rollouts/t_s")
    p = dump(path, "/rollouts/p_GB_G")
    force = dump(path, "/rollouts/body_contact_force_N")
    foot_force = dump(path, "/rollouts/foot_contact_force_G")
    q = dump(path, "/rollouts/joint_pos_rad")
    target = dump(path, "/rollouts/joint_target_rad")
    command = dump(path, "/rollouts/command")
    shown = defaultdict(int)
    print("| policy | cell | x (m) | in section (m) | speed (m/s) | feet F_xy / F_z (N) LF LH RF RH | "
          "bodies held (mean N) | v_x command | knee target - angle (rad) LF LH RF RH |")
    print("|---|---|---:|---:|---:|---|---|---:|---|")
    for i, outcome in enumerate(outcomes):
        cell = keys[i][:3]
        if outcome != "stuck" or lengths[i] < 2 or shown[cell] >= per_cell:
            continue
        shown[cell] += 1
        first, last = offsets[i], offsets[i] + lengths[i] - 1
        k0 = last
        while k0 > first and t[last] - t[k0] < 2.0:
            k0 -= 1
        window = range(k0, last + 1)
        n = len(window)
        x = p[3 * last] - p[3 * first]
        speed = ((p[3 * last] - p[3 * k0]) ** 2 + (p[3 * last + 1] - p[3 * k0 + 1]) ** 2) ** 0.5 \
            / max(t[last] - t[k0], 1e-9)
        def mean(g):
            return sum(g(k) for k in window) / n
        feet = ", ".join(
            f"{mean(lambda k: (foot_force[12 * k + 3 * f] ** 2 + foot_force[12 * k + 3 * f + 1] ** 2) ** 0.5):.0f}"
            f" / {mean(lambda k: foot_force[12 * k + 3 * f + 2]):.0f}" for f in range(4))
        mean_force = [sum(force[nb * k + b] for k in window) / n for b in range(nb)]
        held = ", ".join(f"{bodies[b]} {mean_force[b]:.0f}" for b in
                         sorted(range(nb), key=lambda b: -mean_force[b]) if mean_force[b] > 5.0)
        vx = sum(command[3 * k] for k in window) / n
        knees = " ".join(f"{sum(target[12 * k + j] - q[12 * k + j] for k in window) / n:+.2f}"
                         for j in (2, 5, 8, 11))
        print(f"| {cell[0]} | {cell[1]} {100 * cell[2]:.0f} % | {x:.1f} | {(x - 2.0) % 8.0:.2f} | "
              f"{speed:.3f} | {feet} | {held or 'none'} | {vx:.2f} | {knees} |")


if __name__ == "__main__":
    main(sys.argv[1], int(sys.argv[2]) if len(sys.argv) > 2 else 3)
