#!/usr/bin/env bash
# The few lines that say what a report found, printed at the end of `make all-experiments`:
# where the report is, and per row terrain the expert's and the generalist's successes over its
# cells with the cells where the expert is ahead or behind (95 % Wilson intervals apart), from
# the report's completion_rates.csv. usage: scripts/run_summary.sh REPORT_DIR
set -euo pipefail
dir=${1:?usage: scripts/run_summary.sh REPORT_DIR}
csv=$dir/completion_rates.csv
[[ -s $csv ]] || { echo "run_summary: $csv: missing (run the report first)" >&2; exit 1; }
echo "== Results: $dir/README.md"
awk -F, '
  NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
  $col["terrain_type"] == "test_map" || $col["terrain_type"] == "test_map_band" { next }
  {
    key = $col["terrain_type"] SUBSEP $col["difficulty_scale"] SUBSEP $col["velocity_mps"]
    p = $col["policy"]
    succ[p, $col["terrain_type"]] += $col["successes"]
    trials[p, $col["terrain_type"]] += $col["trials"]
    lo[p, key] = $col["wilson_lower"]; hi[p, key] = $col["wilson_upper"]
    if (!(key in seen)) { seen[key] = 1; keys[++n] = key }
    if (!($col["terrain_type"] in types)) { types[$col["terrain_type"]] = 1; order[++t] = $col["terrain_type"] }
  }
  END {
    for (k = 1; k <= n; ++k) {
      split(keys[k], f, SUBSEP)
      if ((("expert", keys[k]) in lo) && (("generalist", keys[k]) in lo)) {
        if (lo["expert", keys[k]] > hi["generalist", keys[k]]) ahead[f[1]]++
        if (lo["generalist", keys[k]] > hi["expert", keys[k]]) behind[f[1]]++
        cells[f[1]]++
      }
    }
    for (i = 1; i <= t; ++i) {
      y = order[i]
      printf "   %-7s expert %d of %d trials, generalist %d of %d; expert ahead in %d of %d cells, behind in %d\n",
        y, succ["expert", y], trials["expert", y], succ["generalist", y], trials["generalist", y],
        ahead[y] + 0, cells[y] + 0, behind[y] + 0
    }
  }' "$csv"
