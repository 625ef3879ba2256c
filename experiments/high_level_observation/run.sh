#!/usr/bin/env bash
# Experiment "high_level_observation" (README.md here): the quick MTAC controller trained with each
# of its observation sets over the same three quick experts, then run on the banded test map.
# Skips what is up to date and resumes what is not.
#   nohup nice -n 5 experiments/high_level_observation/run.sh > artifacts/logs/hl_obs.log 2>&1 &
set -euo pipefail
cd "$(dirname "$0")/../.."
experts="experts=[artifacts/policies/bumpy.h5, artifacts/policies/stairs.h5, artifacts/policies/steps.h5]"
for observation in compact_15 paper_history; do
  echo "== $(date -u +%FT%TZ) train-high, observation $observation"
  build/mtac train-high --config configs/high_level.yaml --profile quick --set "$experts" \
    --set controller.observation=$observation \
    --out artifacts/policies/high_level_$observation.h5 --threads "${THREADS:-2}"
done
echo "== $(date -u +%FT%TZ) evaluate"
build/mtac evaluate --config experiments/high_level_observation/sweep.yaml \
  --out artifacts/eval/high_level_observation.h5 --threads "${THREADS:-2}"
build/mtac report --in artifacts/eval/high_level_observation.h5 \
  --out reports/high_level_observation
echo "== $(date -u +%FT%TZ) done"
