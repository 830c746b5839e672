#!/usr/bin/env bash
# Every committed sweep's Table I side by side (bench/results/campaign-*/side-by-side.md) made again
# from its committed analyses (nothing is run), as bench/campaign.sh makes it: `sbtool table --in
# kc<kc> ... --paper bench/paper/table1.csv --side-by-side`, over every kc folder of the sweep. Run
# it after a change to the paper's claims or to how a row is read, so that no sweep keeps a stale
# verdict; tests/analysis/side-by-side-regenerates.sh checks that none does.
#
#   bench/side-by-side.sh [--out DIR]    (default: in place; else DIR/<sweep>/side-by-side.md)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/.." && pwd)
source "$root/tools/toolchain.sh"
need_sbtool
out=
while [[ $# -gt 0 ]]; do
  case $1 in
    --out) out=${2:?}; shift 2 ;;
    -h|--help) sed -n '2,8p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "side-by-side: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[[ -z $out ]] || { mkdir -p "$out" && out=$(cd "$out" && pwd); } # sbtool runs in each sweep
for sweep in "$here"/results/campaign-*/; do
  sweep=${sweep%/}
  [[ -f $sweep/side-by-side.md ]] || continue
  name=$(basename "$sweep")
  dest=${out:+$out/$name}
  dest=${dest:-$sweep}
  mkdir -p "$dest"
  mapfile -t kcs < <(cd "$sweep" && ls -d kc*/ | tr -d / | sort -V)
  # written beside and moved into place, so that a failure leaves the committed file as it was
  (cd "$sweep" && "$SBTOOL" table --in "${kcs[@]}" --paper "$root/bench/paper/table1.csv" \
    --side-by-side "$dest/.side-by-side.md" >/dev/null) ||
    { rm -f "$dest/.side-by-side.md"; echo "side-by-side: $name: sbtool table failed" >&2; exit 1; }
  mv "$dest/.side-by-side.md" "$dest/side-by-side.md"
  echo "side-by-side: $dest/side-by-side.md (${kcs[*]})"
done
