#!/usr/bin/env bash
# Experiment "bf16_parity" (README.md here): does the bf16 learner (ppo.numerics.precision: bf16)
# train as well as float32? The flat walker (first 1000 iterations) and the quick bumpy expert
# (750) with bf16 at seed 1, and with float32 at seed 2 (RUNS="PRECISION SEED:..." changes the
# list); float32 at seed 1 is the committed log (artifacts/policies/{flat,bumpy}_log.csv), which
# the current code reproduces bit for bit.
# Skips what is up to date and resumes what is not; then compare.py writes the table and plot.
#   nohup nice -n 5 experiments/bf16_parity/run.sh > artifacts/logs/bf16_parity.log 2>&1 &
set -euo pipefail
cd "$(dirname "$0")/../.."
out=artifacts/parity
mkdir -p "$out" experiments/bf16_parity/logs
declare -A iterations=([flat]=1000 [bumpy]=750)
for policy in ${POLICIES:-bumpy flat}; do
  IFS=: read -ra runs <<<"${RUNS:-bf16 1:fp32 2}"
  for run in "${runs[@]}"; do
    read -r precision seed <<<"$run"
    name=${policy}_${precision}_seed${seed}
    echo "== $(date -u +%FT%TZ) $name"
    ${MTAC:-build/mtac} train-expert --config configs/experts/$policy.yaml --profile quick \
      --set seed=$seed --set ppo.numerics.precision=$precision \
      --set train.max_iterations=${iterations[$policy]} \
      --out "$out/$name.h5" --threads "${THREADS:-2}"
    cp "$out/${name}_log.csv" experiments/bf16_parity/logs/
  done
done
python3 experiments/bf16_parity/compare.py
echo "== $(date -u +%FT%TZ) done"
