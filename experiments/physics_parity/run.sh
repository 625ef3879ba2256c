#!/usr/bin/env bash
# Experiment "physics_parity" (README.md here): does the quick stairs expert train as well on the
# new physics (capsules as capsules, the Cholesky contact solve: contact.method's defaults) as on
# the old (sampled spheres, LU: the legacy method the committed configs pin)?
# Runs (RUNS="METHOD SEED:..." changes the list): new physics at seed 1 (the committed run's
# seed) and old physics at seed 2; old physics at seed 1 is the committed log
# (artifacts/policies/stairs_log.csv). Each run uses THREADS threads (default 1, so that two
# runs can share a 2-core machine: RUNS="new 1" ... & RUNS="old 2" ... &).
# Skips what is up to date and resumes what is not; then compare.py writes the table and plot.
#   nohup nice -n 5 experiments/physics_parity/run.sh > artifacts/logs/physics_parity.log 2>&1 &
set -euo pipefail
cd "$(dirname "$0")/../.."
out=artifacts/parity
mkdir -p "$out" experiments/physics_parity/logs
IFS=: read -ra runs <<<"${RUNS:-new 1:old 2}"
for run in "${runs[@]}"; do
  read -r physics seed <<<"$run"
  case "$physics" in
    new) method=(--set sim.contact.method.capsules=segment
                 --set sim.contact.method.implicit_solve=cholesky) ;;
    old) method=(--set sim.contact.method.capsules=sampled_spheres
                 --set sim.contact.method.implicit_solve=lu) ;;
    *) echo "run.sh: unknown physics '$physics' in RUNS (expected new or old)" >&2; exit 2 ;;
  esac
  name=stairs_${physics}_seed${seed}
  echo "== $(date -u +%FT%TZ) $name"
  ${MTAC:-build/mtac} train-expert --config configs/experts/stairs.yaml --profile quick \
    --set seed="$seed" "${method[@]}" --out "$out/$name.h5" --threads "${THREADS:-1}"
  cp "$out/${name}_log.csv" experiments/physics_parity/logs/
done
if [[ -z "${NO_COMPARE:-}" ]]; then python3 experiments/physics_parity/compare.py; fi
echo "== $(date -u +%FT%TZ) done"
