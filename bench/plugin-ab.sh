#!/usr/bin/env bash
# Two builds of the plugin, or two versions of the shear deck, side by side on one cell in steady
# shear: what a kernel change, or a deck change, buys.
#
#   bench/plugin-ab.sh --plugins "old=DIR new=DIR" --resume RUN/shear[.<step>].restart
#                      [--scene paper] [--kc 0] [--angle 0.0036] [--rounds 2] [--np 2] [--result FILE]
#   bench/plugin-ab.sh --decks "old=DIR new=DIR" --resume ...   (the same, the build's own plugin)
#
# --plugins DIR: a folder holding a ludingplugin.so (a build's plugins/, e.g. of another commit's
# clone); --decks DIR: a folder holding in.shear and what it includes (another commit's
# inputs/split-bottom). Continues the run from its restart file for `angle` rad with each in turn
# (LAMMPS_PLUGIN_PATH, or the deck folder), interleaved over rounds so that a busy machine slows
# them alike, and prints `sbtool timing --breakdown` against the first into
# bench/results/plugin-ab-<scene>-np<np>.txt (or FILE). --kc must be the run's.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/.." && pwd)
source "$here/shear-lib.sh"
need_sbtool
scene=paper kc=0 angle=0.0036 rounds=2 np=2 plugins="" decks="" resume="" result=""
while [[ $# -gt 0 ]]; do
  case $1 in
    --plugins) plugins=$2; shift 2 ;; --decks) decks=$2; shift 2 ;; --resume) resume=$2; shift 2 ;;
    --scene) scene=$2; shift 2 ;; --kc) kc=$2; shift 2 ;; --angle) angle=$2; shift 2 ;;
    --rounds) rounds=$2; shift 2 ;; --np) np=$2; shift 2 ;; --result) result=$2; shift 2 ;;
    *) echo "plugin-ab: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
mode=plugins
if [[ -n $decks ]]; then
  [[ -z $plugins ]] || { echo "plugin-ab: --plugins or --decks, not both" >&2; exit 2; }
  mode=decks
  labelled_dirs "plugin-ab: --decks" "$decks" in.shear "deck folders"
else
  plugin_builds "plugin-ab: --plugins" "$plugins"
fi
# each build runs in a folder of its own: a relative --resume is taken from here
[[ -z $resume || $resume == /* ]] || resume=$PWD/$resume
end=$(resume_end "$resume" "$angle") ||
  { echo "plugin-ab: --resume '$resume' is not a run's shear.<step>.restart or shear.restart beside its parameters.txt" >&2; exit 2; }
scale=$(scene_scale "$scene") || exit 2
work=$root/out/plugin-ab
mkdir -p "$work"
logs=()
for round in $(seq 1 "$rounds"); do
  for v in "${build_labels[@]}"; do
    dir=$work/$scene-np$np-$v-$round
    # the packing is not read when resuming
    if [[ $mode == decks ]]; then plugins_v=$LAMMPS_PLUGIN_PATH decks_v=${build_dir[$v]}
    else plugins_v=${build_dir[$v]} decks_v=""; fi
    LAMMPS_PLUGIN_PATH=$plugins_v SHEAR_DECKS=$decks_v \
      short_shear "$dir" "$np" "$scale" "$resume" "$kc" "$end" -var resuming 1 -var resume "$resume" ||
      { tail -n 5 "$dir/screen.txt" >&2; echo "plugin-ab: the run with '$v' failed" >&2; exit 1; }
    logs+=(--log "$v=$dir/screen.txt")
  done
done
report=${result:-$root/bench/results/plugin-ab-$scene-np$np.txt}
{
  echo "# bench/plugin-ab.sh --$mode \"${build_labels[*]}\" --resume <run>/$(basename "$resume") --scene $scene --kc $kc --angle $angle --rounds $rounds --np $np${result:+ --result $result}"
  "$SBTOOL" timing --reference "${build_labels[0]}" --breakdown "${logs[@]}"
} | tee "$report"
