#!/usr/bin/env bash
# The paper-scale training queue (experiments/paper_scale/README.md, "Queue state"): trains, or
# resumes, each paper-profile policy in turn on all cores. Safe to re-run: finished policies are
# skipped as up to date, an interrupted one resumes from its last checkpoint.
#   nohup nice -n 5 experiments/paper_scale/queue.sh > artifacts/logs/paper_queue.log 2>&1 &
set -euo pipefail
cd "$(dirname "$0")/../.."
for policy in ${QUEUE:-stairs steps generalist bumpy}; do
  echo "== $(date -u +%FT%TZ) expert-$policy"
  make --no-print-directory expert-"$policy" PROFILE=paper TRAIN_THREADS="${TRAIN_THREADS:-2}"
done
echo "== $(date -u +%FT%TZ) queue done"
