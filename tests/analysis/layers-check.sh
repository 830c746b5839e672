#!/usr/bin/env bash
# The analysis library's layers hold: every file of a layer (include/splitbottom/<layer>/,
# src/<layer>/) includes only headers of its own layer or of a lower one, the order being that of
# analysis/layers.txt (lowest first, one layer a line, # comments). Includes are read as
#   #include "splitbottom/<layer>/name.hpp"   (public headers)
#   #include "<layer>/name.hpp"               (headers private to the library, src/<layer>/)
# A file of a layer that includes a header of the library by a path naming no layer, and a folder
# of include/splitbottom/ or src/ that is not a layer, fail too.
# Usage: layers-check.sh [ANALYSIS_DIR]   (default: the analysis/ folder of this checkout)
#        layers-check.sh --self-test WORKDIR   (the check refuses a made-up bad include)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)

if [[ ${1:-} == --self-test ]]; then
  work=${2:?work folder}
  rm -rf "$work" && mkdir -p "$work"
  make_tree() { # DIR: a two-layer library, low below high, high including low
    mkdir -p "$1/include/splitbottom/low" "$1/include/splitbottom/high" "$1/src/low" "$1/src/high"
    printf '# order\nlow\nhigh\n' >"$1/layers.txt"
    printf '#pragma once\n' >"$1/include/splitbottom/low/a.hpp"
    printf '#pragma once\n#include "splitbottom/low/a.hpp"\n' >"$1/include/splitbottom/high/b.hpp"
    printf '#include "splitbottom/low/a.hpp"\n#include "low/detail.hpp"\n' >"$1/src/low/a.cpp"
    printf '#pragma once\n' >"$1/src/low/detail.hpp"
    printf '#include "splitbottom/high/b.hpp"\n#include "low/detail.hpp"\n' >"$1/src/high/b.cpp"
  }
  expect_refused() { # NAME DIR WORD: the check fails on DIR and names WORD
    if "$0" "$2" >"$work/$1.log" 2>&1; then
      echo "self-test $1: the check passed a broken tree" >&2
      exit 1
    fi
    grep -q "$3" "$work/$1.log" || {
      echo "self-test $1: the refusal does not name $3:" >&2
      cat "$work/$1.log" >&2
      exit 1
    }
  }
  make_tree "$work/good"
  "$0" "$work/good" >"$work/good.log" 2>&1 ||
    { cat "$work/good.log" >&2; echo "self-test: the check refused a good tree" >&2; exit 1; }
  make_tree "$work/public" # a low header includes a high one
  printf '#pragma once\n#include "splitbottom/high/b.hpp"\n' >"$work/public/include/splitbottom/low/a.hpp"
  expect_refused public "$work/public" 'include/splitbottom/low/a.hpp:2'
  make_tree "$work/private" # a low source includes a high private header
  printf '#include "high/detail.hpp"\n' >>"$work/private/src/low/a.cpp"
  expect_refused private "$work/private" 'src/low/a.cpp:3'
  make_tree "$work/unlayered" # a path that names no layer
  printf '#include "splitbottom/a.hpp"\n' >>"$work/unlayered/src/high/b.cpp"
  expect_refused unlayered "$work/unlayered" 'src/high/b.cpp:3'
  make_tree "$work/folder" # a folder that is not a layer
  mkdir -p "$work/folder/src/extra"
  expect_refused folder "$work/folder" 'src/extra'
  echo "layers-check self-test: a good tree passes, four broken ones are refused"
  exit 0
fi

root=${1:-$here/../../analysis}
root=$(cd "$root" && pwd)
[[ -f $root/layers.txt ]] || { echo "$root/layers.txt: missing" >&2; exit 1; }
mapfile -t layers < <(grep -E '^[a-z_]+$' "$root/layers.txt")
[[ ${#layers[@]} -gt 0 ]] || { echo "$root/layers.txt: no layer" >&2; exit 1; }
declare -A rank=()
for i in "${!layers[@]}"; do rank[${layers[$i]}]=$i; done

status=0
fail() {
  echo "$1" >&2
  status=1
}

for top in include/splitbottom src; do
  for d in "$root/$top"/*/; do
    [[ -d $d ]] || continue
    name=$(basename "$d")
    [[ -n ${rank[$name]+x} ]] || fail "$top/$name: not a layer of layers.txt (${layers[*]})"
  done
done

files=0 includes=0
for layer in "${layers[@]}"; do
  for f in "$root/include/splitbottom/$layer"/*.hpp "$root/src/$layer"/*.hpp "$root/src/$layer"/*.cpp; do
    [[ -f $f ]] || continue
    files=$((files + 1))
    rel=${f#"$root/"}
    while IFS=: read -r line path; do
      # the first folder of the path: a layer, after splitbottom/ for public headers
      inner=${path#splitbottom/}
      [[ $inner == */* ]] || {
        [[ $path == splitbottom/* ]] && fail "$rel:$line: \"$path\" names no layer (${layers[*]})"
        continue # a header beside the file or a third-party one
      }
      target=${inner%%/*}
      if [[ -z ${rank[$target]+x} ]]; then
        [[ $path == splitbottom/* ]] && fail "$rel:$line: \"$path\": $target is not a layer (${layers[*]})"
        continue
      fi
      includes=$((includes + 1))
      ((rank[$target] <= rank[$layer])) ||
        fail "$rel:$line: layer $layer includes \"$path\" of the higher layer $target (order: ${layers[*]})"
    done < <(grep -nE '^[[:space:]]*#[[:space:]]*include[[:space:]]*"' "$f" |
      sed -E 's/^([0-9]+):[^"]*"([^"]+)".*/\1:\2/' || true)
  done
done
[[ $files -gt 0 ]] || fail "no file in any layer folder of $root"
[[ $status -eq 0 ]] || exit 1
echo "layers: ${layers[*]}; $files files, $includes includes of the library, each to its own or a lower layer"
