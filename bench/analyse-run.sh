#!/usr/bin/env bash
# The analysis of one finished run of inputs/run-scene, into a folder that `sbtool table` reads.
#
#   bench/analyse-run.sh RUN DEST [--skip-angle 0.1] [--zmin 0.1] [--zmax 0.9] [--no-forces]
#                        [--coarse WIDTH] [--base auto|floor|Z0]
#
# Writes, into DEST (replaced only when the analysis succeeded, so nothing half-written is left):
#   scene.env (the run's, the packing by name only), fields.json, profile.csv (sbtool fields),
#   fit.json, band.csv (sbtool fit), bond.json (sbtool bond), forces.json (sbtool forces, inside
#   the band), stress.json and stress.png (sbtool stress: layer means of the stress field against
#   the weight above, pressure map), bands.png (Rc(z), W(z) with the Unger and Ries fits), and
#   the tools' output *.txt.
# The profile and the snapshots before `skip-angle` rad of rotation are left out. --coarse: the
# profile comes from the particle snapshots coarse-grained with a Gaussian of WIDTH mean radii
# (sbtool coarse) instead of the deck's fix ave/chunk bins (H still comes from those). --base: z
# and H from the top of the glued bottom layer (auto; the default, the floor when the run has
# none), the floor, or Z0 metres.
# Exit status: 0 ok, 1 a fit failed (the folder is written, see fit.txt), 2 the analysis failed
# (the folder is not written). sbtool: the build's (tools.env), or SBTOOL.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/.." && pwd)
source "$root/tools/toolchain.sh"
need_sbtool
sbtool=$SBTOOL
[[ $# -ge 2 ]] || { sed -n '2,/^set -euo/p' "$0" | sed '$d' | sed 's/^# \{0,1\}//' >&2; exit 2; }
run=$1 dest=$2; shift 2
skip_angle=0.1 zmin=0.1 zmax=0.9 forces=1 coarse= base=
while [[ $# -gt 0 ]]; do
  case $1 in
    --skip-angle) skip_angle=$2; shift 2 ;; --zmin) zmin=$2; shift 2 ;;
    --zmax) zmax=$2; shift 2 ;; --no-forces) forces=; shift ;; --coarse) coarse=$2; shift 2 ;;
    --base) base=$2; shift 2 ;;
    *) echo "analyse-run: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
[[ -f $run/scene.env ]] || { echo "analyse-run: $run is not a finished run (no scene.env)" >&2; exit 2; }
[[ -x $sbtool ]] || { echo "analyse-run: sbtool not found at $sbtool (build the project)" >&2; exit 2; }

mkdir -p "$(dirname "$dest")"
tmp=$(mktemp -d "$(dirname "$dest")/.$(basename "$dest")-XXXXXX")
tmp=$(cd "$tmp" && pwd) # absolute: the tools print absolute paths, which are rewritten below
trap 'rm -rf "$tmp"' EXIT
# the packing's path names this machine's folders: keep its name only
sed 's|^packing=.*/|packing=|' "$run/scene.env" >"$tmp/scene.env"
# the run's parameter set (runs made before the deck wrote it have none)
[[ ! -f $run/parameters.txt ]] || cp "$run/parameters.txt" "$tmp/"
status=0
"$sbtool" fields --run "$run" --skip-angle "$skip_angle" --out "$tmp/profile.csv" \
  --json "$tmp/fields.json" >"$tmp/fields.txt" 2>&1 || status=$?
if [[ $status -eq 0 && -n $coarse ]]; then
  "$sbtool" coarse --run "$run" --width "$coarse" --skip-angle "$skip_angle" \
    --out "$tmp/profile.csv" >"$tmp/coarse.txt" 2>&1 || status=$?
fi
if [[ $status -eq 0 ]]; then
  "$sbtool" fit --profile "$tmp/profile.csv" --H auto --fields "$tmp/fields.json" --Rs auto \
    ${base:+--base "$base"} --zmin "$zmin" --zmax "$zmax" --csv "$tmp/band.csv" --json "$tmp/fit.json" >"$tmp/fit.txt" 2>&1 ||
    status=$?
fi
if [[ $status -le 1 ]]; then
  s=0
  "$sbtool" bond --run "$run" --all --skip-angle "$skip_angle" --json "$tmp/bond.json" \
    >"$tmp/bond.txt" 2>&1 || s=$?
  [[ $s -le 1 ]] || status=$s
fi
if [[ $status -le 1 ]]; then
  if [[ -n $forces ]]; then
    "$sbtool" forces --run "$run" --all --skip-angle "$skip_angle" --fit "$tmp/fit.json" \
      --select inside --json "$tmp/forces.json" >"$tmp/forces.txt" 2>&1 || rm -f "$tmp/forces.json"
  fi
  "$sbtool" stress --run "$run" --skip-angle "$skip_angle" --out "$tmp/stress.csv" \
    --json "$tmp/stress.json" --plot "$tmp/stress.png" >"$tmp/stress.txt" 2>&1 ||
    rm -f "$tmp/stress.json"
  rm -f "$tmp/stress.csv" # one line per cell: regenerated in seconds, not kept
  # H, Rs, the base and the z/H range as the fit used them
  "$sbtool" plot --profile "$tmp/profile.csv" --fit "$tmp/fit.json" --what bands \
    --out "$tmp/bands.png" >/dev/null 2>&1 || true
fi
if [[ $status -gt 1 || ! -f $tmp/fit.json ]]; then
  cat "$tmp"/*.txt >&2 || true
  echo "analyse-run: the analysis of $run failed" >&2
  exit 2
fi
# the outputs name the run and this folder by their paths: keep them relative, so that the
# results can be committed and compared wherever they were made
runs_root=$(cd "$run/.." && pwd)
for f in "$tmp"/*.txt "$tmp"/*.json "$tmp"/*.csv; do
  [[ -f $f ]] || continue
  sed -i -e "s|$tmp/||g" -e "s|$runs_root/||g" "$f"
done
rm -rf "$dest"
mv "$tmp" "$dest"
trap - EXIT
exit "$status"
