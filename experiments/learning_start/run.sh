#!/usr/bin/env bash
# Experiment "learning_start" (README.md here): why do the quick-profile policies start walking so
# late, and which of the candidate causes moves the start? Every run trains at the quick profile
# on the final physics (capsules as capsules, the Cholesky solve) and, unless its variant says
# blind, with the 187-point height scan.
# RUNS="CURRICULUM VARIANT SEED:..." is the queue (default: the perceptive PD baseline, seeds 1-3,
# on stairs). CURRICULUM: stairs or generalist (configs/experts/*.yaml). VARIANT: a name below.
# Each run uses THREADS threads (default 2). ITERATIONS (default the profile's 750) stops a run
# early, a screen of the start; running it again without ITERATIONS continues it to 750, exactly
# as one uninterrupted run. Skips what is up to date and resumes what is not; then summarize.py
# writes results.md.
#   RUNS="stairs pd 1:stairs pd 2" nohup nice -n 5 experiments/learning_start/run.sh \
#     > artifacts/logs/learning_start.log 2>&1 &
set -euo pipefail
cd "$(dirname "$0")/../.."
out=artifacts/learning_start
mkdir -p "$out" experiments/learning_start/logs
IFS=: read -ra runs <<<"${RUNS:-stairs pd 1:stairs pd 2:stairs pd 3}"
for run in "${runs[@]}"; do
  read -r curriculum variant seed <<<"$run"
  # The final physics and the scan, whatever the expert config pins (its legacy pin keeps the
  # committed blind policies up to date).
  budget=()
  [[ -n "${ITERATIONS:-}" ]] && budget=(--set train.max_iterations="$ITERATIONS")
  args=(--set sim.contact.method.capsules=segment --set sim.contact.method.implicit_solve=cholesky
        --set env.observations.measure_heights=true)
  case "$variant" in
    pd) ;;                                                    # today's settings, seeing
    pd_blind) args[5]=env.observations.measure_heights=false ;;
    pd_noclip) args+=(--set env.rewards.only_positive_rewards=false) ;;
    pd_std10) args+=(--set ppo.init_noise_std=1.0) ;;
    net) args+=(--set sim.actuator.model=network) ;;
    net_std10) args+=(--set sim.actuator.model=network --set ppo.init_noise_std=1.0) ;;
    *) echo "run.sh: unknown variant '$variant' in RUNS (expected pd, pd_blind, pd_noclip," \
            "pd_std10, net or net_std10)" >&2; exit 2 ;;
  esac
  case "$curriculum" in
    stairs|generalist) ;;
    *) echo "run.sh: unknown curriculum '$curriculum' in RUNS (expected stairs or generalist)" >&2
       exit 2 ;;
  esac
  name=${curriculum}_${variant}_seed${seed}
  echo "== $(date -u +%FT%TZ) $name"
  ${MTAC:-build/mtac} train-expert --config "configs/experts/$curriculum.yaml" --profile quick \
    --set seed="$seed" "${args[@]}" "${budget[@]}" --out "$out/$name.h5" --threads "${THREADS:-2}"
  cp "$out/${name}_log.csv" experiments/learning_start/logs/
done
if [[ -z "${NO_SUMMARY:-}" && -f experiments/learning_start/summarize.py ]]; then
  python3 experiments/learning_start/summarize.py
fi
echo "== $(date -u +%FT%TZ) done"
