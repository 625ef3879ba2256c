#!/usr/bin/env bash
# Checks that a report folder (mtac report --out DIR) holds every expected table and plot and
# that they parse: README.md links only to files that exist, every CSV has one field count
# (quotes respected), every PNG is a PNG, and the paper's three tables and the test-map table
# are there in Markdown, LaTeX and CSV, with a filmstrip each and replay pages, and the
# sim-to-sim tables. Values are not
# checked (smoke runs learn nothing).
set -euo pipefail
dir=${1:?usage: check_report.sh REPORT_DIR}
fail() { echo "check_report: $dir: $*" >&2; exit 1; }
[[ -s $dir/README.md ]] || fail "README.md is missing or empty"
# Every relative link of the README exists.
while read -r link; do
  [[ -e $dir/$link ]] || fail "README.md links to $link, which does not exist"
done < <(grep -o '](\([^)#:]*\))' "$dir/README.md" | sed 's/^](//; s/)$//' | sort -u)
n_csv=0
for csv in "$dir"/*.csv; do
  [[ -e $csv ]] || break
  n_csv=$((n_csv + 1))
  awk -v file="$csv" '
    { line = $0; fields = 1; quoted = 0
      for (i = 1; i <= length(line); i++) { c = substr(line, i, 1)
        if (c == "\"") quoted = !quoted; else if (c == "," && !quoted) fields++ }
      if (quoted) { print file ": unterminated quote on line " NR > "/dev/stderr"; exit 1 }
      if (NR == 1) n = fields
      else if (fields != n) { print file ": line " NR " has " fields " fields, header " n > "/dev/stderr"; exit 1 } }
    END { if (NR < 2) { print file ": no data rows" > "/dev/stderr"; exit 1 } }' "$csv" ||
    fail "$(basename "$csv") does not parse"
done
for png in "$dir"/*.png; do
  [[ -e $png ]] || break
  [[ $(head -c 8 "$png" | od -An -tx1 | tr -d ' \n') == 89504e470d0a1a0a ]] ||
    fail "$(basename "$png") is not a PNG"
done
for table in stairs bumpy steps test_map; do
  for kind in md tex csv; do
    [[ -s $dir/table_$table.$kind ]] || fail "table_$table.$kind is missing or empty"
  done
done
[[ -s $dir/completion_rates.csv ]] || fail "completion_rates.csv is missing or empty"
# The sim-to-sim tables (Simbody and MuJoCo, docs/report.md, "Sim-to-sim").
for kind in md tex csv; do
  [[ -s $dir/table_sim_to_sim.$kind ]] || fail "table_sim_to_sim.$kind is missing or empty"
done
[[ -s $dir/table_sim_to_sim_tracking.csv ]] || fail "table_sim_to_sim_tracking.csv is missing"
grep -q '^## Sim-to-sim: Simbody and MuJoCo' "$dir/README.md" ||
  fail "README.md has no sim-to-sim section"
# Replays and filmstrips (docs/report.md, "Replays"): a filmstrip per table, replay pages that
# embed three.js and the trial's data.
for table in stairs bumpy steps test_map; do
  [[ -s $dir/filmstrip_$table.png ]] || fail "filmstrip_$table.png is missing or empty"
done
n_html=0
for page in "$dir"/replays/*.html; do
  [[ -e $page ]] || break
  n_html=$((n_html + 1))
  grep -q 'id="three-module"' "$page" && grep -q 'window.MTAC_REPLAY = {' "$page" ||
    fail "$(basename "$page") is not a complete replay page"
done
[[ $n_html -gt 0 ]] || fail "no replay pages in replays/"
grep -q '\\begin{tabular}' "$dir"/*.tex || fail "no LaTeX tabular"
echo "check_report: $dir: README, $n_csv CSV tables, $(ls "$dir"/*.png 2>/dev/null | wc -l) plots and $n_html replays OK"
