# shellcheck shell=bash
# Sourced by the bench scripts that run the shear deck directly on a scene's packing.
# Needs `root` (the repository) to be set.

source "$root/tools/toolchain.sh"
need_lmp

# The cell scale of a named scene, as inputs/run-scene defines it.
scene_scale() {
  local knobs
  knobs=$("$root/inputs/run-scene" --scene "$1" --describe) || return 2
  sed -n 's/^scale=//p' <<<"$knobs"
}

# short_shear DIR RANKS SCALE PACKING KC ANGLE [-var NAME VALUE ...]: in.shear from the packing
# for ANGLE rad at 4x rotation, without snapshots or restart files, output in DIR/screen.txt.
# The decks are inputs/split-bottom, or the folder SHEAR_DECKS names (another commit's).
# Returns LAMMPS's status.
short_shear() {
  local dir=$1 n=$2 scale=$3 packing=$4 kc=$5 angle=$6
  shift 6
  local mpi decks=${SHEAR_DECKS:-$root/inputs/split-bottom}
  mapfile -t mpi < <(mpi_launcher "$n")
  rm -rf "$dir" && mkdir -p "$dir"
  (cd "$dir" && "${mpi[@]}" "$LMP" -nocite -in "$decks/in.shear" \
    -var deckdir "$decks" -var scale "$scale" -var speedup 4 \
    -var packing "$packing" -var kc "$kc" -var angle "$angle" -var profile_every "$angle" \
    -var snapshot_every 100 -var restart_every 0 "$@" >screen.txt 2>&1)
}

# resume_end RESTART ANGLE: the angle at which a shear continued from RESTART (a run's
# shear.<step>.restart, or a finished run's shear.restart, beside its parameters.txt) for ANGLE
# rad more ends, from the run's angle per step. Returns 2 when RESTART is not such a file.
resume_end() {
  local params step="" per_step
  params=$(dirname "$1")/parameters.txt
  case $(basename "$1") in
    shear.restart) [[ ! -f $params ]] || step=$(sed -n 's/^drive\.steps=//p' "$params") ;;
    *) step=$(basename "$1" | sed -n 's/^shear\.\([0-9]*\)\.restart$/\1/p') ;;
  esac
  [[ -f $1 && -f $params && -n $step ]] || return 2
  per_step=$(awk -F= '$1=="drive.angle_rad"{a=$2} $1=="drive.steps"{n=$2} END{printf "%.17g", a/n}' "$params")
  awk -v s="$step" -v p="$per_step" -v a="$2" 'BEGIN{printf "%.17g", s*p+a}'
}
