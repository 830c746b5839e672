#!/usr/bin/env bash
# The paper's Table I over independent full-size packings of the paper's set, from the committed
# analyses (nothing is run): per averaging window, every kc as mean ± sd over the packings that ran
# it, the effect of cohesion within each packing (kc against kc = 0 of the same packing) as mean ±
# se, the paper's claims judged on its 95 % confidence interval over packings (Student's t), and a
# figure of the effects against Bo with the paper's (`sbtool compare --side-by-side
# --effects-plot`).
#
#   bench/table1.sh [--results DIR]      (default bench/results/table1)
#
# Windows: 0.1-0.5 rad (the 0.5 rad runs, campaign-paperset{,-s1,-s2,-s3,-s5}) and 0.5-1.5 rad (the
# runs continued to 1.0 or 1.5 rad, campaign-paperset{,-s1,-s2}-long). Each folder is one packing.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/.." && pwd)
source "$root/tools/toolchain.sh"
need_sbtool
results=$here/results/table1
while [[ $# -gt 0 ]]; do
  case $1 in
    --results) results=${2:?}; shift 2 ;;
    -h|--help) sed -n '2,12p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "table1: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
mkdir -p "$results"
trap 'rm -f "$results"/.window-*.md "$results"/.effects-*.png' EXIT
declare -A windows=(
  [0.1-0.5rad]="campaign-paperset campaign-paperset-s1 campaign-paperset-s2 campaign-paperset-s3 campaign-paperset-s5"
  [0.5-1.5rad]="campaign-paperset-long campaign-paperset-s1-long campaign-paperset-s2-long"
)
for w in 0.1-0.5rad 0.5-1.5rad; do
  refs=()
  for f in ${windows[$w]}; do
    [[ -d $here/results/$f ]] || { echo "table1: no bench/results/$f" >&2; exit 2; }
    refs+=(--reference "$here/results/$f")
  done
  # written beside and moved into place, so that a failure leaves the committed files as they were
  "$SBTOOL" compare "${refs[@]}" --paper "$here/paper/table1.csv" \
    --side-by-side "$results/.window-$w.md" --effects-plot "$results/.effects-$w.png" >/dev/null
  mv "$results/.window-$w.md" "$results/window-$w.md"
  mv "$results/.effects-$w.png" "$results/effects-$w.png"
  echo "table1: $results/window-$w.md, effects-$w.png (${windows[$w]})"
done
echo "bench/table1.sh" >"$results/command.txt"
