#!/usr/bin/env bash
# The committed Table I over packings (bench/results/table1) is what bench/table1.sh makes of the
# committed analyses with this sbtool: a change of the analysis or of a committed run's folder that
# would leave the table stale fails here. Usage: table1-regenerates.sh WORKDIR (SBTOOL set).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
work=${1:?work folder}
rm -rf "$work" && mkdir -p "$work"
"$root/bench/table1.sh" --results "$work" >/dev/null
status=0
for f in "$root"/bench/results/table1/window-*.md; do
  diff -u "$f" "$work/$(basename "$f")" || { echo "stale: bench/results/table1/$(basename "$f") (rerun bench/table1.sh)" >&2; status=1; }
done
[[ -n $(ls "$work"/effects-*.png) ]] || { echo "no figure made" >&2; status=1; }
exit "$status"
