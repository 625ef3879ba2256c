#!/usr/bin/env python3
"""The two row protocols side by side (docs/evaluation.md, "Protocols"), from the reports' CSVs.

usage: protocols.py [MTAC_CSV RELEASE_CSV OUT_MD]
  defaults: reports/paper_scale/completion_rates.csv (mtac's rows: section k at s k / 5),
            reports/paper_scale_release/completion_rates.csv (the authors' test rows: s (k - 1) / 5,
            stairs halved), experiments/paper_scale/protocols.md
Per row cell and policy: successes / trials with the Wilson 95 % interval on each protocol and
the paper's rate. A cell *meets the paper* when its rate is at least the paper's minus 15 points
or the paper's rate lies inside its interval (the campaign issue's expert criterion); *inside*
counts only the second (its generalist criterion).
"""
import csv
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DEFAULTS = ["reports/paper_scale/completion_rates.csv",
            "reports/paper_scale_release/completion_rates.csv",
            "experiments/paper_scale/protocols.md"]
ORDER = ["stairs", "bumpy", "steps"]


def read(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    cells = {}
    for r in rows:
        if r["terrain_type"] not in ORDER:
            continue  # test-map rows of the mtac report
        key = (r["policy"], r["terrain_type"], float(r["difficulty_scale"]),
               float(r["velocity_mps"]))
        cells[key] = r
    return cells


def meets(r):
    if not r["paper_completion_rate"]:
        return None, None
    paper = float(r["paper_completion_rate"])
    rate, lo, hi = (float(r[k]) for k in ("completion_rate", "wilson_lower", "wilson_upper"))
    inside = lo <= paper <= hi
    return rate >= paper - 0.15 or inside, inside


def cell_text(r):
    return (f"{r['successes']} / {r['trials']} [{100 * float(r['wilson_lower']):.0f}, "
            f"{100 * float(r['wilson_upper']):.0f}]")


def main():
    paths = [os.path.join(ROOT, p) for p in (sys.argv[1:4] if len(sys.argv) == 4 else DEFAULTS)]
    for p in paths[:2]:
        if not os.path.exists(p):
            sys.exit(f"protocols.py: {p}: missing (run the report of that sweep first)")
    mtac, release = read(paths[0]), read(paths[1])
    keys = sorted(set(mtac) & set(release),
                  key=lambda k: (k[0] != "expert", k[0], ORDER.index(k[1]), k[2], k[3]))
    labels = {k[0]: mtac[k]["label"] for k in keys}
    lines = ["# The two row protocols, side by side", "",
             "Written by `protocols.py` from `reports/paper_scale/completion_rates.csv` (mtac's "
             "rows: section k of a row at scale s has difficulty s k / 5) and "
             "`reports/paper_scale_release/completion_rates.csv` (the authors' test rows: "
             "s (k - 1) / 5, stairs halved; docs/evaluation.md, \"Protocols\"). The same "
             "committed paper-scale policies, 30 keyed trials per cell. Successes / trials "
             "[Wilson 95 % interval, %]. Meets: at least the paper's rate minus 15 points, or "
             "the paper's rate inside the interval.", "",
             "| policy | terrain | difficulty | v (m/s) | paper | mtac rows | meets | "
             "authors' rows | meets |", "|---|---|---:|---:|---:|---|---|---|---|"]
    counts = {}
    for k in keys:
        a, b = mtac[k], release[k]
        ma, ia = meets(a)
        mb, ib = meets(b)
        paper = a["paper_completion_rate"]
        lines.append(f"| {labels[k[0]]} | {k[1]} | {100 * k[2]:.0f} % | {k[3]:g} | "
                     f"{'-' if not paper else f'{100 * float(paper):.0f} %'} | {cell_text(a)} | "
                     f"{'-' if ma is None else ('yes' if ma else 'no')} | {cell_text(b)} | "
                     f"{'-' if mb is None else ('yes' if mb else 'no')} |")
        if ma is not None:
            c = counts.setdefault(k[0], [0, 0, 0, 0, 0])
            c[0] += 1
            c[1] += ma
            c[2] += mb
            c[3] += ia
            c[4] += ib
    lines += ["", "| policy | cells with a paper rate | meets: mtac rows | meets: authors' rows "
              "| paper inside the interval: mtac rows | authors' rows |",
              "|---|---:|---:|---:|---:|---:|"]
    for p, c in counts.items():
        lines.append(f"| {labels[p]} | {c[0]} | {c[1]} | {c[2]} | {c[3]} | {c[4]} |")
    with open(paths[2], "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
