#!/usr/bin/env bash
# A full disk: every stage that writes (terrain, train-expert, evaluate, report) must fail with
# exit code 1 and one line on stderr, never crash, and leave the previous output byte for byte as
# it was, with no PATH.tmp left behind. The disk is a 2 MiB tmpfs made by the test (as root); where
# mounting is not allowed, the same write failure comes from a file size limit (ulimit -f, with
# SIGXFSZ ignored, so writes fail with EFBIG) instead (MTAC_TEST_NO_MOUNT=1 forces that).
#   full_disk_test.sh MTAC_BINARY SOURCE_DIR
set -euo pipefail
mtac=$1 src=$2
work=$(mktemp -d)
disk=$work/disk
mkdir -p "$disk"
mounted=
cleanup() {
  [[ -n $mounted ]] && umount "$disk" 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
fail() { echo "FAILED: $*" >&2; exit 1; }

cd "$work"
ln -s "$src/configs" configs
printf 'seed: 2\nlayout: curriculum\ncurriculum: {num_rows: 2, num_cols: 2}\nraster: {border_size_m: 1}\n' >terrain.yaml
printf 'seed: 3\nlayout: eval_rows\nraster: {border_size_m: 3}\neval_rows: {num_sections: 1, num_realizations: 1}\n' >rows.yaml
printf 'name: tiny\nenv: {terrain: {file: t.h5}}\n' >expert.yaml
printf 'name: tiny\npolicies: [{name: p, label: P, file: p.h5}]\nrows: {terrain_file: rows.h5, policies: [p], terrain_types: [bumpy], difficulty_scales: [1.0], velocities_mps: [1.0], num_trials: 1}\ntrial: {time_budget_factor: 0.05}\n' >sweep.yaml
# The previous outputs, written while there is room.
"$mtac" terrain --config terrain.yaml --out t.h5 --no-picture >/dev/null
"$mtac" terrain --config rows.yaml --out rows.h5 --no-picture >/dev/null
"$mtac" train-expert --quiet --profile smoke --config expert.yaml --out p.h5 >/dev/null
"$mtac" evaluate --quiet --config sweep.yaml --out e.h5 >/dev/null
"$mtac" report --in e.h5 --out report >/dev/null

if [[ -z ${MTAC_TEST_NO_MOUNT:-} ]] && mount -t tmpfs -o size=2m tmpfs "$disk" 2>/dev/null; then
  mounted=yes
  cp -r t.h5 p.h5 e.h5 report "$disk"/
  # Fill what is left: every later write fails with ENOSPC.
  dd if=/dev/zero of="$disk/filler" bs=4k >/dev/null 2>&1 || true
  limit=
  echo "full disk: a 2 MiB tmpfs, filled"
else
  cp -r t.h5 p.h5 e.h5 report "$disk"/
  limit=8  # KiB per file, smaller than any artifact these commands write
  echo "full disk: mount not permitted here; ulimit -f $limit instead (EFBIG)"
fi

# Runs one stage against the full disk; checks rc 1, one stderr line, no crash.
check() {
  local what=$1
  shift
  local rc=0
  if [[ -n $limit ]]; then
    (trap '' XFSZ; ulimit -f "$limit"; exec "$mtac" "$@") >"$work/out" 2>"$work/err" || rc=$?
  else
    "$mtac" "$@" >"$work/out" 2>"$work/err" || rc=$?
  fi
  [[ $rc -eq 1 ]] || fail "$what: exit code $rc, expected 1; stderr: $(cat "$work/err")"
  [[ $(wc -l <"$work/err") -eq 1 ]] || fail "$what: stderr is not one line: $(cat "$work/err")"
  grep -q "^mtac: error: " "$work/err" || fail "$what: $(cat "$work/err")"
  echo "$what: $(cat "$work/err")"
}

# The report's .fingerprint stamp is removed before a report is rewritten, so that a folder left
# half-rewritten is never taken as up to date: it is not compared.
outputs() { (cd "$disk" && find t.h5 p.h5 e.h5 report -type f ! -name .fingerprint -exec sha256sum {} + | sort); }
before=$(outputs)
check terrain terrain --config terrain.yaml --out "$disk/t.h5" --no-picture --force \
  --set curriculum.num_rows=4
check train-expert train-expert --quiet --profile smoke --config expert.yaml --out "$disk/p.h5" --force
check evaluate evaluate --quiet --config sweep.yaml --out "$disk/e.h5" --force
check report report --in e.h5 --out "$disk/report" --force
after=$(outputs)
[[ $before == "$after" ]] || fail "a previous output changed: $(diff <(echo "$before") <(echo "$after"))"
leftover=$(find "$disk" -name '*.tmp')
[[ -z $leftover ]] || fail "temporary files left behind: $leftover"
echo "full disk: 4 stages failed cleanly, previous outputs intact"

# A disk that fills during a run: room for the first checkpoint (about 190 KB), not for a second
# beside it. The failure then comes while HDF5 flushes the file, not when it is created.
if [[ -n $mounted ]]; then
  umount "$disk"
  mount -t tmpfs -o size=320k tmpfs "$disk"
  check "train-expert filling the disk" train-expert --quiet --profile smoke --config expert.yaml \
    --out "$disk/run.h5"
  h5dump "$disk/run.h5" >/dev/null || fail "the last checkpoint of the run is not readable"
  [[ -z $(find "$disk" -name '*.tmp') ]] || fail "temporary files left behind"
  echo "full disk during a run: failed cleanly, its last checkpoint readable"
fi
