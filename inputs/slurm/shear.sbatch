#!/usr/bin/env bash
#SBATCH --job-name=sb-shear
#SBATCH --ntasks=32
#SBATCH --time=04:00:00
#SBATCH --array=0-6
# One shear per kc, array task i taking the i-th of KCS, in segments that fit the time limit:
# each job shears SEGMENT rad (restart files every 0.1 rad are the checkpoints), then submits
# the next segment of its kc, until the run has ended (inputs/slurm/README: the campaign).
#   sbatch --dependency=afterok:<fill job> --export=ALL,SCENE=paper,OUT=$PWD/out/campaign \
#     inputs/slurm/shear.sbatch
# Environment: SCENE (default paper), KCS (default "0 100 25 50 75 200 10"), OUT (default
# out/campaign), SEGMENT (rad per job, default 0.3), BALANCE (steps between load balancing,
# default 2000; 0: none), EXTRA (more run-scene arguments, e.g. "--var angle=1.5"), MPIEXEC
# (default srun), SBATCH (the submit command, default sbatch).
set -euo pipefail
root=${SLURM_SUBMIT_DIR:?submit from the repository}
export MPIEXEC=${MPIEXEC:-srun}
read -r -a kcs <<<"${KCS:-0 100 25 50 75 200 10}"
task=${SLURM_ARRAY_TASK_ID:-0}
[[ $task -lt ${#kcs[@]} ]] || { echo "shear.sbatch: array task $task, but KCS has ${#kcs[@]} values" >&2; exit 2; }
kc=${kcs[$task]}
out=${OUT:-$root/out/campaign}
# a finished run is not sheared again (run-scene would start it over)
if [[ -f $out/${SCENE:-paper}/kc$kc/scene.env ]]; then
  echo "shear.sbatch: kc = $kc has finished ($out/${SCENE:-paper}/kc$kc)" >&2
  exit 0
fi
status=0
# shellcheck disable=SC2086
"$root/inputs/run-scene" --scene "${SCENE:-paper}" --kc "$kc" --np "${SLURM_NTASKS:-1}" \
  --out "$out" --var "segment_angle=${SEGMENT:-0.3}" \
  --var "balance=${BALANCE:-2000}" ${EXTRA:-} || status=$?
if [[ $status -eq 3 ]]; then
  # a segment ended at a restart file: the same command continues it in a new job
  echo "shear.sbatch: kc = $kc continues in a new job" >&2
  ${SBATCH:-sbatch} --array="$task" --export=ALL "$root/inputs/slurm/shear.sbatch"
  exit 0
fi
exit "$status"
