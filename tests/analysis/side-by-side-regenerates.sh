#!/usr/bin/env bash
# Every committed sweep's Table I side by side is what bench/side-by-side.sh makes of its committed
# analyses with this sbtool: a change of the paper's claims or of how a row is read that would
# leave one stale fails here. Usage: side-by-side-regenerates.sh WORKDIR (SBTOOL set).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
work=${1:?work folder}
rm -rf "$work" && mkdir -p "$work"
"$root/bench/side-by-side.sh" --out "$work" >/dev/null
status=0 n=0
for f in "$root"/bench/results/campaign-*/side-by-side.md; do
  name=$(basename "$(dirname "$f")")
  n=$((n + 1))
  diff -u "$f" "$work/$name/side-by-side.md" ||
    { echo "stale: bench/results/$name/side-by-side.md (rerun bench/side-by-side.sh)" >&2; status=1; }
done
[[ $n -gt 0 ]] || { echo "no committed side-by-side found" >&2; status=1; }
exit "$status"
