#!/usr/bin/env bash
# Experiment "stall_attribution" (README.md here): the stuck-heavy cells in four contact settings,
# Simbody and MuJoCo each with sampled spheres and with capsules; then outcomes.py writes the
# table. SWEEPS (default "rows low") and SETTINGS (default all four) choose what runs; each
# evaluation is skipped when up to date (mtac evaluate's fingerprint).
#   nohup nice -n 5 experiments/stall_attribution/run.sh > artifacts/logs/stall_attribution.log 2>&1 &
set -euo pipefail
cd "$(dirname "$0")/../.."
mtac=${MTAC:-build/mtac}
here=experiments/stall_attribution
mkdir -p artifacts/eval
$mtac terrain --config configs/terrain/eval_rows.yaml --out artifacts/terrain/eval_rows.h5
$mtac terrain --config $here/validation_rows_low.yaml --out artifacts/terrain/eval_rows_validation_low.h5
declare -A engine=([simbody_spheres]=simbody [simbody_capsules]=simbody
                   [mujoco_capsules]=mujoco [mujoco_spheres]=mujoco)
declare -A capsules=([simbody_spheres]=sampled_spheres [simbody_capsules]=segment
                     [mujoco_capsules]=policy [mujoco_spheres]=sampled_spheres)
for sweep in ${SWEEPS:-rows low}; do
  for setting in ${SETTINGS:-simbody_spheres simbody_capsules mujoco_capsules mujoco_spheres}; do
    echo "== $(date -u +%FT%TZ) $sweep $setting"
    $mtac evaluate --config $here/sweep_$sweep.yaml --threads "${THREADS:-2}" \
      --set trial.engine="${engine[$setting]}" \
      --set trial.contact_method.capsules="${capsules[$setting]}" \
      --out "artifacts/eval/stall_${sweep}_${setting}.h5"
  done
done
python3 $here/outcomes.py > $here/results.md
echo "== $(date -u +%FT%TZ) done"
