#!/usr/bin/env bash
# The committed legacy-set profiles refitted with z measured from the top of the glued bottom
# layer instead of the floor: what the base of the flow does to beta, gamma and the Unger fit.
#
#   studies/table1/base-refit.sh [--base 0.0022] [--report studies/table1/results/base-refit.txt]
#
# Those runs predate the measured base (their fields.json has none), so the base is given: one
# mean grain diameter, 2.2 mm (the new runs measure 2.21 mm, `sbtool fields`, fields.json base).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
source "$root/tools/toolchain.sh"
need_sbtool
sbtool=$SBTOOL
base=0.0022 report=$here/results/base-refit.txt
while [[ $# -gt 0 ]]; do
  case $1 in
    --base) base=$2; shift 2 ;; --report) report=$2; shift 2 ;;
    *) echo "base-refit: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
{
  echo "# command: studies/table1/base-refit.sh --base $base"
  echo "# sbtool fit --zmin 0.1 --zmax 0.9 of the committed profiles, z from the floor and from z0 = $base m"
  for d in campaign-paper/kc0 campaign-paper/kc200 campaign-half/kc0 campaign-half/kc200; do
    for b in floor "$base"; do
      echo "## $d, base $b"
      "$sbtool" fit --profile "$here/results/$d/profile.csv" --H auto --fields "$here/results/$d/fields.json" \
        --Rs auto --base "$b" --zmin 0.1 --zmax 0.9 | grep -E '^(Unger|Ries):'
    done
  done
} | tee "$report"
