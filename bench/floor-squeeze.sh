#!/usr/bin/env bash
# Mobile grains pressed into the smooth floor, per particle snapshot of finished runs: how many sink
# by more than a tenth of their radius, the deepest (overlap / radius), and how far from the split
# they lie (`sbtool floor`). A diagnostic of the glued bottom's split, where glued grains that move
# as prescribed sweep over grains lying on the floor (inputs/split-bottom/in.shear, `fix floor_stop`).
#
#   bench/floor-squeeze.sh RUN... [--report FILE]      (RUN: a run folder or its .h5 file)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/.." && pwd)
source "$root/tools/toolchain.sh"
need_sbtool
runs=() report=
while [[ $# -gt 0 ]]; do
  case $1 in
    --report) report=${2:?}; shift 2 ;;
    -h|--help) sed -n '2,7p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) runs+=("$1"); shift ;;
  esac
done
[[ ${#runs[@]} -gt 0 ]] || { echo "floor-squeeze: no run folder given (see --help)" >&2; exit 2; }

if [[ -n $report ]]; then
  # the command line without this machine's folders above out/
  { echo "# bench/floor-squeeze.sh ${runs[*]##*/out/}" && "$SBTOOL" floor --run "${runs[@]}"; } >"$report.part" ||
    { status=$?; rm -f "$report.part"; exit "$status"; }
  mv "$report.part" "$report"
  cat "$report"
else
  "$SBTOOL" floor --run "${runs[@]}"
fi
