#!/usr/bin/env bash
# Throughput of the coarse-graining (grain samples per second) and the time of all fits, on one
# finished run, measured side by side.
#
#   bench/coarse-graining.sh [RUN] [--rounds 3] [--report FILE]
#
# RUN: a run folder of inputs/run-scene (default: the campaign's half scene, kc = 0). For each
# Gaussian width (0 = plain bins, 0.5, 1, 2 mean radii), with the kernel evaluated per grain
# (--fine 0) and convolved on a fine grid of w/4 cells (--fine 0.25), `sbtool coarse` reports its
# own throughput (one core); so does `sbtool stress` (grains and contact branch points, four per
# contact, at w = a). Rounds interleave the variants and the median counts. Then `sbtool fit` (erf
# per height, Unger, Ries) on the profile of `sbtool fields`. Writes
# FILE (default bench/results/coarse-graining.txt).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/.." && pwd)
source "$root/tools/toolchain.sh"
need_sbtool
sbtool=$SBTOOL
run=$root/out/campaign/half/kc0 rounds=3 report=$root/bench/results/coarse-graining.txt
while [[ $# -gt 0 ]]; do
  case $1 in
    --rounds) rounds=$2; shift 2 ;;
    --report) report=$2; shift 2 ;;
    -*) echo "coarse-graining: unknown argument '$1'" >&2; exit 2 ;;
    *) run=$1; shift ;;
  esac
done
[[ -f $run/scene.env ]] || { echo "coarse-graining: $run is not a finished run" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
label() { # the kernel's name: WIDTH:FINE, or stress:FINE
  local w=${1%%:*} how
  how=$([[ ${1##*:} == 0 ]] && echo "per grain" || echo "fine grid w/4")
  if [[ $w == stress ]]; then echo "stress (w = a, $how)"
  elif [[ $w == 0 ]]; then echo "plain bins"
  else echo "Gaussian w = $w a, $how"; fi
}
rates=() fits=()
variants="0:0 0.5:0 0.5:0.25 1:0 1:0.25 2:0 2:0.25"
for round in $(seq 1 "$rounds"); do
  for v in $variants; do
    line=$("$sbtool" coarse --run "$run" --width "${v%%:*}" --fine "${v##*:}" --skip-angle 0 \
      --out "$work/cg.csv")
    echo "$line" >"$work/coarse.txt"
    rates+=(--sample "$(label "$v")=$(echo "$line" | sed -n 's/.*: \([0-9.e+]*\) grain samples\/s.*/\1/p')")
  done
  for fine in 0 0.25; do
    line=$("$sbtool" stress --run "$run" --width 1 --fine "$fine" --skip-angle 0 \
      --out "$work/stress.csv" | sed -n 2p)
    rates+=(--sample "$(label "stress:$fine")=$(echo "$line" | sed -n 's/.*(\([0-9.e+]*\) samples\/s).*/\1/p')")
  done
done
"$sbtool" fields --run "$run" --out "$work/profile.csv" --json "$work/fields.json" >/dev/null
TIMEFORMAT=%R # bash's `time`: the elapsed seconds alone
for round in $(seq 1 "$rounds"); do
  t=$({ time "$sbtool" fit --profile "$work/profile.csv" --H auto --fields "$work/fields.json" \
    --Rs auto --zmin 0.1 --zmax 0.9 >/dev/null 2>&1 || true; } 2>&1)
  fits+=(--sample "all fits (erf per height, Unger, Ries; process included)=$t")
done
{
  echo "# bench/coarse-graining.sh ${run#"$root"/} --rounds $rounds (one core; $(cut -d, -f1-2 "$work/coarse.txt") per variant; $(grep -c . "$work/profile.csv") profile cells)"
  "$sbtool" medians --measure "throughput, samples/s" "${rates[@]}"
  "$sbtool" medians --measure "wall time, s" "${fits[@]}"
} | tee "$report"
