#!/usr/bin/env python3
"""What holds a stuck robot: the last rollout sample of every trial judged `stuck`.

usage: stuck_trials.py EVAL.h5 ROWS_TERRAIN.h5 TEST_MAP_TERRAIN.h5
Per stuck trial: policy, course, x along the course (m from the start line) and the position
within its 8 m section, base height z, roll and pitch, which feet touch, the base speed over the
last 2 s, and the knee angles (a shank on a riser edge shows as a knee far from its stance
value).
"""
import sys

sys.path.insert(0, __file__.rsplit("/", 1)[0])
from rollout_stats import dump  # noqa: E402


def ground(terrain, x, y):
    """The heightfield's height at the vertex nearest (x, y)."""
    origin = dump(terrain, "/origin_m")
    cell = dump(terrain, "/cell_size_m")[0]
    ix, iy = round((x - origin[0]) / cell), round((y - origin[1]) / cell)
    return dump(terrain, f"/height_m[{ix},{iy};1,1;1,1;1,1]")[0]


def main(path, rows_terrain, map_terrain):
    policy = [int(v) for v in dump(path, "/trials/policy")]
    names = dump(path, "/policies/label")
    course = dump(path, "/trials/course_name")
    outcomes = dump(path, "/trials/outcome")
    offsets = [int(v) for v in dump(path, "/trials/rollout_offset")]
    lengths = [int(v) for v in dump(path, "/trials/rollout_length")]
    p = dump(path, "/rollouts/p_GB_G")
    rpy = dump(path, "/rollouts/rpy_GB_rad")
    v = dump(path, "/rollouts/v_GB_B")
    q = dump(path, "/rollouts/joint_pos_rad")
    contact = dump(path, "/rollouts/foot_contact")
    t = dump(path, "/rollouts/t_s")
    print("| policy | course | x (m) | x in section (m) | base above ground (m) | roll | pitch | feet LF RF LH RH |"
          " speed last 2 s (m/s) | knees (rad) |")
    print("|---|---|---:|---:|---:|---:|---:|---|---:|---|")
    for i, outcome in enumerate(outcomes):
        if outcome != "stuck" or lengths[i] == 0:
            continue
        first, last = offsets[i], offsets[i] + lengths[i] - 1
        x = p[3 * last] - p[3 * first]
        section_x = (x - 2.0) % 8.0  # the start line is 2 m before section 1
        k = last
        while k > first and t[last] - t[k] < 2.0:
            k -= 1
        speed = ((p[3 * last] - p[3 * k]) ** 2 + (p[3 * last + 1] - p[3 * k + 1]) ** 2) ** 0.5 / max(
            t[last] - t[k], 1e-9)
        feet = "".join("x" if contact[4 * last + f] else "." for f in range(4))
        knees = ", ".join(f"{q[12 * last + j]:+.2f}" for j in (2, 5, 8, 11))
        terrain = map_terrain if course[i].startswith("test_map") else rows_terrain
        height = p[3 * last + 2] - ground(terrain, p[3 * last], p[3 * last + 1])
        print(f"| {names[policy[i]]} | {course[i]} | {x:.2f} | {section_x:.2f} | {height:.2f} | "
              f"{rpy[3 * last]:+.2f} | {rpy[3 * last + 1]:+.2f} | {feet} | {speed:.3f} | {knees} |")


if __name__ == "__main__":
    main(*sys.argv[1:4])
