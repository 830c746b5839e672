# shellcheck shell=bash
# Sourced by the scripts that run lmp, sbtool or mpirun: one place that finds them.
# Needs `root` (the repository). Reads the build's tools.env (written by CMake) and sets
#   LMP, SBTOOL                     unless already set in the environment
#   LAMMPS_PLUGIN_PATH (exported)   unless already set
#   OMPI_MCA_btl_vader_* (exported) Open MPI's shared-memory eager sends, unless already set;
#                                   their names in ompi_eager_vars
#   mpi_launcher N                  prints the launcher words for N ranks, one per line (none for 1)
#   sbtool_windows RUN DIR          sbtool windows of a run into DIR/windows.txt and windows.csv
#   bench_packing DIR               the benchmarks' settled packing, DIR/packing.data, made once
# Missing programs are reported by need_lmp / need_sbtool, naming what to build.
build=${SPLITBOTTOM_BUILD_DIR:-$root/build}
if [[ -f $build/tools.env ]]; then
  while IFS='=' read -r key value; do
    case $key in
      LMP) LMP=${LMP:-$value} ;;
      SBTOOL) SBTOOL=${SBTOOL:-$value} ;;
      PLUGIN_DIR) LAMMPS_PLUGIN_PATH=${LAMMPS_PLUGIN_PATH:-$value} ;;
      MPIEXEC) MPIEXEC=${MPIEXEC:-$value} ;;
    esac
  done <"$build/tools.env"
fi
LMP=${LMP:-} SBTOOL=${SBTOOL:-} MPIEXEC=${MPIEXEC:-mpirun}
export LAMMPS_PLUGIN_PATH=${LAMMPS_PLUGIN_PATH:-$build/plugins}
# Open MPI 4's shared-memory transport (vader) sends a message above 4 kB only after the receiver
# answers a handshake, so each ghost exchange of a shear (20-60 kB per rank and step at half
# size) waits for the other rank twice; sent eagerly up to 64 kB, the 2-rank loop's Comm halves
# and the trajectory stays the same to the bit (bench/mpi-speedup.sh --eager-ab). Other MPIs
# ignore these; a value set in the environment wins. ompi_eager_vars names them, for a benchmark
# that unsets them to measure Open MPI's own limit.
ompi_eager_vars=(OMPI_MCA_btl_vader_eager_limit OMPI_MCA_btl_vader_max_send_size)
export OMPI_MCA_btl_vader_eager_limit=${OMPI_MCA_btl_vader_eager_limit:-65536}
export OMPI_MCA_btl_vader_max_send_size=${OMPI_MCA_btl_vader_max_send_size:-65536}

need_lmp() {
  [[ -n $LMP && -x $LMP ]] ||
    { echo "$(basename "$0"): no lmp ('$LMP'): set LMP, or build the project (tools/test or tools/demo)" >&2; exit 2; }
  ls "$LAMMPS_PLUGIN_PATH"/*plugin.so >/dev/null 2>&1 ||
    { echo "$(basename "$0"): no plugin in LAMMPS_PLUGIN_PATH '$LAMMPS_PLUGIN_PATH'" >&2; exit 2; }
}
need_sbtool() {
  [[ -n $SBTOOL && -x $SBTOOL ]] ||
    { echo "$(basename "$0"): no sbtool ('$SBTOOL'): set SBTOOL, or build the project" >&2; exit 2; }
}

# `-n` is understood by mpirun, mpiexec and srun (MPIEXEC=srun inside a Slurm job). Open MPI's
# mpirun refuses more ranks than cores unless told (outside a batch allocation), and root.
mpi_launcher() {
  local n=$1
  [[ $n -gt 1 ]] || return 0
  printf '%s\n' "$MPIEXEC" -n "$n"
  case ${MPIEXEC##*/} in
    mpirun | mpiexec | orterun)
      [[ -n ${SLURM_JOB_ID:-} || $n -le $(nproc) ]] || echo --oversubscribe
      [[ $(id -u) -ne 0 ]] || echo --allow-run-as-root
      ;;
  esac
}

# The approach of a run to its steady state per 0.1 rad (sbtool windows) into DIR/windows.txt and
# DIR/windows.csv, the run named from the repository, so that committed results name no machine's
# path. Returns sbtool's status.
sbtool_windows() {
  local run=$1 dir=$2
  (cd "$root" && "$SBTOOL" windows --run "$(realpath --relative-to="$root" "$run")" \
    --csv "$dir/windows.csv") >"$dir/windows.txt" 2>&1
}

# labelled_dirs WHO "LABEL=DIR ..." FILE WHAT: the folders a side-by-side benchmark compares, each
# holding FILE. Sets build_labels (in the order given) and build_dir[LABEL] (absolute); stops with
# status 2 naming a bad one, or with fewer than two (WHAT names them).
labelled_dirs() {
  local who=$1 file=$3 what=$4 p
  build_labels=()
  declare -gA build_dir=()
  for p in $2; do
    [[ $p == *=* && -f ${p#*=}/$file ]] ||
      { echo "$who: '$p' is not LABEL=DIR with DIR/$file" >&2; exit 2; }
    build_labels+=("${p%%=*}")
    build_dir[${p%%=*}]=$(cd "${p#*=}" && pwd)
  done
  [[ ${#build_labels[@]} -ge 2 ]] || { echo "$who: wants two $what or more" >&2; exit 2; }
}

# plugin_builds WHO "LABEL=DIR ...": plugin builds (DIR holds a ludingplugin.so, e.g. a build's
# plugins/), as labelled_dirs
plugin_builds() { labelled_dirs "$1" "$2" ludingplugin.so "plugin builds"; }

# bench_packing DIR: the settled packing that bench/held-packing.lmp holds still, made once by
# bench/packing.lmp into DIR/packing.data (written aside and moved, so an interrupted one is redone)
bench_packing() {
  local dir=$1
  [[ ! -f $dir/packing.data ]] || return 0
  need_lmp
  echo "making the packing (once)" >&2
  (cd "$dir" && "$LMP" -nocite -log packing.log -in "$root/bench/packing.lmp" -var out packing.data.part \
    -var deckdir "$root/inputs/split-bottom" >/dev/null)
  mv "$dir/packing.data.part" "$dir/packing.data"
}
