#!/usr/bin/env bash
# Cost against accuracy of the band's numbers (kc = 0): each choice against the half scene (the
# most resolved run affordable in every knob but scale), one knob at a time.
#
#   bench/speed-accuracy.sh [--np 2] [--runs out/campaign] [--results bench/results/speed-accuracy]
#                           [--variants "tiny small paper dt12.5 dt50 x8 x2 window0.3 window0.2
#                                        window0.1 cg0 cg1 cg2"]
#                           [--reference half]
#
# Variants (inputs/run-scene; the half scene at t_c/25 and 4x rotation unless named):
#   reference  the half scene: every other choice is compared with it
#   tiny, small, paper  the cell at 1/4, 1/3 and full scale (0.5 rad): paper is more resolved
#              than the reference in scale, as dt50 and x2 are in time step and rotation rate
#   dtF        dt = t_c/F (dt12.5, dt50, ...)
#   xS         rotation sped up S times (x8, x2, ...)
#   windowW    the reference run averaged over W rad after the 0.1 rad transient; its cost is
#              the reference's times (0.1 + W) / 0.5 (the run it needs)
#   cgW        the reference run's snapshots coarse-grained with a Gaussian of W mean radii
#              (sbtool coarse; cg0 is plain bins), in place of its fix ave/chunk bins; the cost
#              is the reference's (the snapshots come with the run)
# Runs are resumable and shared with the campaign (the reference is its kc = 0 run). Writes
# RESULTS/speed-accuracy.csv (sbtool accuracy: cost in core seconds of the shear stage, beta,
# gamma, Rc and W at the top and their differences from the reference), speed-accuracy.png, the
# analysis folders and command.txt. The cheapest variant with |d beta| <= 0.1 and
# |d gamma| <= 0.05 is printed.
BUILD_TARGETS="ludingplugin sbtool"
source "$(dirname "${BASH_SOURCE[0]}")/../tools/common.sh"
np=$(nproc)
runs=$ROOT/out/campaign
results=$ROOT/bench/results/speed-accuracy
variants="tiny small paper dt12.5 dt50 x8 x2 window0.3 window0.2 window0.1 cg0 cg1 cg2"
reference=half
args=("$@")
while [[ $# -gt 0 ]]; do
  case $1 in
    --np) np=$2; shift 2 ;; --runs) runs=$2; shift 2 ;; --results) results=$2; shift 2 ;;
    --variants) variants=$2; shift 2 ;; --reference) reference=$2; shift 2 ;;
    -h|--help) sed -n '2,24p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "speed-accuracy: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
mkdir -p "$runs" "$results"
runs=$(cd "$runs" && pwd) results=$(cd "$results" && pwd)
root=$ROOT
source "$root/tools/toolchain.sh"
need_sbtool
sbtool=$SBTOOL
total_angle=0.5 transient=0.1

# run (or find) a variant's run; prints its folder
run_variant() {
  local label=$1 scene=$reference out=$runs extra=()
  case $label in
    reference) ;;
    tiny|small|paper) scene=$label extra=(--var angle=$total_angle --var snapshot_every=0.1) ;;
    dt*) out=$runs/variants/$label extra=(--var "dt_frac=${label#dt}") ;;
    x*) out=$runs/variants/$label extra=(--var "speedup=${label#x}") ;;
    *) echo "speed-accuracy: unknown variant '$label'" >&2; return 2 ;;
  esac
  if [[ $out != "$runs" && ! -d $out/packings ]]; then
    # the variants of the reference scene share its packing
    mkdir -p "$out/packings" && cp "$runs"/packings/"$scene"-* "$out/packings/" 2>/dev/null || true
  fi
  local dest=$out/$scene/kc0
  # the study's reference is t_c/25 (the decks' default when it was made); a dt variant overrides it
  [[ -f $dest/scene.env ]] || "$ROOT/inputs/run-scene" --scene "$scene" --kc 0 --np "$np" \
    --out "$out" --var dt_frac=25 "${extra[@]}" >/dev/null || return 1
  echo "$dest"
}

ref_run=$(run_variant reference)
folders=()
for label in reference $variants; do
  skip=$transient run= how=()
  case $label in
    cg*) run=$ref_run how=(--coarse "${label#cg}") ;;
    # a window of W rad at the end of the run: skip all but W (a knob, not a result)
    window*) run=$ref_run skip=$(awk -v w="${label#window}" -v t="$total_angle" 'BEGIN { print t - w }') ;;
    *) run=$(run_variant "$label") || { echo "speed-accuracy: $label: run failed" >&2; continue; } ;;
  esac
  dest=$results/$label
  if [[ ! -f $dest/fit.json || $run/scene.env -nt $dest/fit.json ]]; then
    SBTOOL=$sbtool "$ROOT/studies/analyse-run" "$run" "$dest" --skip-angle "$skip" --no-forces "${how[@]}" ||
      [[ $? -eq 1 ]] || { echo "speed-accuracy: $label: analysis failed" >&2; continue; }
  fi
  [[ $label == reference ]] || folders+=("$label")
done

# the table, the cheapest variant within the tolerance and the chart: sbtool accuracy charges
# each analysis the run its averaging needed (a window W after the transient: transient + W)
(cd "$results" && "$sbtool" accuracy --reference reference --in "${folders[@]}" \
  --transient "$transient" --beta-tolerance 0.1 --gamma-tolerance 0.05 \
  --csv speed-accuracy.csv --plot speed-accuracy.png \
  --title 'kc = 0, against the half scene at t_c/25, rotation x4, 0.4 rad averaged') || [[ $? -eq 1 ]]
echo "bench/speed-accuracy.sh ${args[*]}" >"$results/command.txt"
