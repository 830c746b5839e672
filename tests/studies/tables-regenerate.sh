#!/usr/bin/env bash
# Every committed table of every study is what `studies/run-study STUDY --tabulate-only` makes of
# the committed analyses with this sbtool. Usage: tables-regenerate.sh WORKDIR (SBTOOL set).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
work=${1:?work folder}
rm -rf "$work" && mkdir -p "$work"
status=0 n=0
for manifest in "$root"/studies/*/study.txt; do
  dir=$(dirname "$manifest") study=$(basename "$(dirname "$manifest")")
  [[ -d $dir/results ]] || continue # a study not run yet has no tables to make again
  "$root/studies/run-study" "$study" --tabulate-only --tables-to "$work/$study" >"$work/$study.log" 2>&1 ||
    { cat "$work/$study.log" >&2; echo "run-study $study --tabulate-only failed" >&2; status=1; continue; }
  # the text tables (figures depend on gnuplot's version and are only checked to exist)
  while IFS= read -r f; do
    rel=${f#"$dir/results/"}
    n=$((n + 1))
    [[ -f $work/$study/$rel ]] || { echo "not made: studies/$study/results/$rel" >&2; status=1; continue; }
    diff -u "$f" "$work/$study/$rel" ||
      { echo "stale: studies/$study/results/$rel (rerun studies/run-study $study --tabulate-only)" >&2; status=1; }
  done < <({
    find "$dir/results" -mindepth 1 -maxdepth 1 \( -name compare.md -o -name compare.csv -o -name 'window-*.md' \)
    find "$dir/results" -mindepth 2 -maxdepth 2 \( -name table.md -o -name side-by-side.md -o -name steady.md \)
  } | sort)
  for f in "$dir"/results/window-*.md; do
    [[ -f $f ]] || continue
    png=$work/$study/effects-$(basename "$f" .md | sed 's/^window-//').png
    [[ -s $png ]] || { echo "no figure made: $png" >&2; status=1; }
  done
done
[[ $n -gt 0 ]] || { echo "no committed study table found" >&2; status=1; }
echo "$n committed tables compared"
exit "$status"
