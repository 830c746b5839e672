#!/usr/bin/env bash
# Two builds of the plugin side by side on one cell in steady shear: what a kernel change buys.
#
#   bench/plugin-ab.sh --plugins "old=DIR new=DIR" --resume RUN/shear.<step>.restart
#                      [--scene paper] [--kc 0] [--angle 0.0036] [--rounds 2] [--np 2] [--result FILE]
#
# DIR: a folder holding a ludingplugin.so (a build's plugins/, e.g. of another commit's clone).
# Continues the run from its restart file for `angle` rad with each build in turn
# (LAMMPS_PLUGIN_PATH), interleaved over rounds so that a busy machine slows them alike, and
# prints `sbtool timing --breakdown` against the first build into
# bench/results/plugin-ab-<scene>-np<np>.txt (or FILE). --kc must be the run's.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/.." && pwd)
source "$here/shear-lib.sh"
need_sbtool
scene=paper kc=0 angle=0.0036 rounds=2 np=2 plugins="" resume="" result=""
while [[ $# -gt 0 ]]; do
  case $1 in
    --plugins) plugins=$2; shift 2 ;; --resume) resume=$2; shift 2 ;;
    --scene) scene=$2; shift 2 ;; --kc) kc=$2; shift 2 ;; --angle) angle=$2; shift 2 ;;
    --rounds) rounds=$2; shift 2 ;; --np) np=$2; shift 2 ;; --result) result=$2; shift 2 ;;
    *) echo "plugin-ab: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
plugin_builds "plugin-ab: --plugins" "$plugins"
# each build runs in a folder of its own: a relative --resume is taken from here
[[ -z $resume || $resume == /* ]] || resume=$PWD/$resume
end=$(resume_end "$resume" "$angle") ||
  { echo "plugin-ab: --resume '$resume' is not a run's shear.<step>.restart beside its parameters.txt" >&2; exit 2; }
scale=$(scene_scale "$scene") || exit 2
work=$root/out/plugin-ab
mkdir -p "$work"
logs=()
for round in $(seq 1 "$rounds"); do
  for v in "${build_labels[@]}"; do
    dir=$work/$scene-np$np-$v-$round
    # the packing is not read when resuming
    LAMMPS_PLUGIN_PATH=${build_dir[$v]} short_shear "$dir" "$np" "$scale" "$resume" "$kc" "$end" \
      -var resuming 1 -var resume "$resume" ||
      { tail -n 5 "$dir/screen.txt" >&2; echo "plugin-ab: the run with '$v' failed" >&2; exit 1; }
    logs+=(--log "$v=$dir/screen.txt")
  done
done
report=${result:-$root/bench/results/plugin-ab-$scene-np$np.txt}
{
  echo "# bench/plugin-ab.sh --plugins \"${build_labels[*]}\" --resume <run>/$(basename "$resume") --scene $scene --kc $kc --angle $angle --rounds $rounds --np $np${result:+ --result $result}"
  "$SBTOOL" timing --reference "${build_labels[0]}" --breakdown "${logs[@]}"
} | tee "$report"
