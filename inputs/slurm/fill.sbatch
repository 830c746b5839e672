#!/usr/bin/env bash
#SBATCH --job-name=sb-fill
#SBATCH --ntasks=16
#SBATCH --time=02:00:00
# The packing of a scene, made once before its shears (inputs/slurm/README: the campaign).
#   sbatch --export=ALL,SCENE=paper,OUT=$PWD/out/campaign inputs/slurm/fill.sbatch
# Environment: SCENE (default paper), OUT (default out/campaign), EXTRA (more run-scene
# arguments, the same as the shears get, e.g. "--var seed=1"), MPIEXEC (default srun).
set -euo pipefail
root=${SLURM_SUBMIT_DIR:?submit from the repository}
export MPIEXEC=${MPIEXEC:-srun}
# shellcheck disable=SC2086
"$root/inputs/run-scene" --scene "${SCENE:-paper}" --np "${SLURM_NTASKS:-1}" \
  --out "${OUT:-$root/out/campaign}" --fill-only ${EXTRA:-}
