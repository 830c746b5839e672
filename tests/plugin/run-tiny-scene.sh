#!/usr/bin/env bash
# Runs the tiny scene from scratch (its packing too) into DIR, for the tests that read its output.
#   run-tiny-scene.sh <inputs/run-scene> <DIR>
set -euo pipefail
rm -rf "$2"
mkdir -p "$2"
"$1" --scene tiny --kc 0 --np 2 --out "$2" >"$2/run-scene.txt" 2>&1 || {
  cat "$2/run-scene.txt" >&2
  exit 1
}
echo "tiny scene: $(grep -h '^GLUED' "$2"/packings/*.log)"
cat "$2/tiny/kc0/scene.env"
