#!/usr/bin/env bash
# The paper-scale training queue (experiments/paper_scale/README.md, "Queue state"): trains, or
# resumes, each paper-profile policy in turn on all cores, then the high-level controller over the
# three experts. Safe to re-run: finished policies are skipped as up to date, an interrupted one
# resumes from its last checkpoint.
#   nohup nice -n 5 experiments/paper_scale/queue.sh > artifacts/logs/paper_queue.log 2>&1 &
# QUEUE picks the steps, e.g. QUEUE="bumpy high-level".
set -euo pipefail
cd "$(dirname "$0")/../.."
for step in ${QUEUE:-stairs steps generalist bumpy high-level}; do
  echo "== $(date -u +%FT%TZ) $step"
  if [[ $step == high-level ]]; then
    make --no-print-directory high-level PROFILE=paper
  else
    make --no-print-directory expert-"$step" PROFILE=paper TRAIN_THREADS="${TRAIN_THREADS:-2}"
  fi
done
echo "== $(date -u +%FT%TZ) queue done"
