#!/usr/bin/env bash
# Cost of the contact models on one settled packing, as ratios measured side by side.
#
#   bench/contact-models.sh [--np N] [--steps N] [--rounds N] [--out DIR]
#   bench/contact-models.sh --ab "old=DIR new=DIR" [--np N] [--steps N] [--rounds N] [--result FILE]
#
# The packing is held still (no integrator): every model evaluates the same contacts each step,
# with its history updated, so the pair time per atom-step compares the force kernels alone.
# Rounds interleave the models, so that a busy machine slows them alike; the median round counts.
# Prints a table; writes it to bench/results/contact-models-np<N>.txt.
# luding: the plugin's specialised kernel (default) and pair granular's generic path (fast no);
# paper: luding/fn with kp = 500 and a viscous tangential force (the decks' default set), both ways;
# gran_hooke_history: LAMMPS's classic granular pair style.
# --ab: two (or more) builds of the plugin (DIR holds a ludingplugin.so, e.g. a build's plugins/)
# side by side, each with the specialised kernel on the default set (paper_kc50) and the spring
# set (luding_kc50), against gran/hooke/history; writes contact-models-ab-np<N>.txt, or FILE with
# --result. E.g. a plugin built with -DLUDING_PLUGIN_MARCH=native against the generic build.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/.." && pwd)
np=1; steps=1000; rounds=3; out=$root/out/bench; ab=""; result=""
while [[ $# -gt 0 ]]; do
  case $1 in
    --np) np=$2; shift 2 ;; --steps) steps=$2; shift 2 ;; --rounds) rounds=$2; shift 2 ;;
    --out) out=$2; shift 2 ;; --ab) ab=$2; shift 2 ;; --result) result=$2; shift 2 ;;
    *) echo "unknown argument $1" >&2; exit 2 ;;
  esac
done

source "$root/tools/toolchain.sh"
build_labels=()
[[ -z $ab ]] || plugin_builds "contact-models: --ab" "$ab"
need_lmp
need_sbtool
mapfile -t mpi < <(mpi_launcher "$np")
mkdir -p "$out"

bench_packing "$out"

# The coefficients come from the decks' parameters.lmp (k1, gamma_n, kt = 2/7 k1, gamma_t/gamma_n,
# mu), included by the bench deck; only kp and kc are the benchmark's own. \$ escapes them from bash.
tail_args='damping velocity tangential linear_history ${kt} ${xgammat} ${mu}'
viscous_args='damping velocity tangential linear_nohistory ${xgammat} ${mu}'
law='${k1} ${gamma_n}'
# name -> "pair_style line | pair_coeff line"; luding runs the plugin's specialised kernel unless
# "fast no" keeps pair granular's generic path. gran/hooke/history is LAMMPS's classic granular
# kernel, the peer to beat: kn = k1, kt = 2/7 kn, its damping per unit effective mass set to gamma_n
# over the effective mass of two mean grains (5.6e-6 kg), as the others', half of it tangentially.
declare -A models=(
  [hooke]="granular | * * hooke $law $tail_args"
  [gran_hooke_history]='gran/hooke/history ${k1} ${kt} $(v_gamma_n/5.6e-6) $(v_gamma_n/11.2e-6) ${mu} 1 | * *'
  [luding_kc0_generic]="granular fast no | * * luding $law 110 0 \${phi_f} $tail_args"
  [luding_kc0]="granular | * * luding $law 110 0 \${phi_f} $tail_args"
  [luding_kc50_generic]="granular fast no | * * luding $law 110 50 \${phi_f} $tail_args"
  [luding_kc50]="granular | * * luding $law 110 50 \${phi_f} $tail_args"
  [paper_kc50_generic]="granular fast no | * * luding/fn $law 500 50 \${phi_f} $viscous_args"
  [paper_kc50]="granular | * * luding/fn $law 500 50 \${phi_f} $viscous_args"
  [jkr]="granular | * * jkr 1e5 \${gamma_n} 0.3 0.05 $tail_args"
)
order=(hooke gran_hooke_history luding_kc0_generic luding_kc0 luding_kc50_generic luding_kc50
  paper_kc50_generic paper_kc50 jkr)
reference=hooke
if [[ -n $ab ]]; then
  # MODEL@LABEL: that model with that build's plugin
  order=(gran_hooke_history)
  for l in "${build_labels[@]}"; do
    for m in paper_kc50 luding_kc50; do
      models[$m@$l]=${models[$m]}
      order+=("$m@$l")
    done
  done
  reference=gran_hooke_history
fi

run_model() { # name spec round
  cat >"$out/in.bench" <<DECK
variable deckdir string $root/inputs/split-bottom
variable data string packing.data
include $here/held-packing.lmp
pair_style ${2%%|*}
pair_coeff ${2#*|}
thermo 0
run 10
run $steps
DECK
  local plugins=$LAMMPS_PLUGIN_PATH
  [[ $1 != *@* ]] || plugins=${build_dir[${1#*@}]}
  (cd "$out" && LAMMPS_PLUGIN_PATH=$plugins "${mpi[@]}" "$LMP" -nocite -log "log.$1.$3" -in in.bench >/dev/null)
}

logs=()
for ((r = 1; r <= rounds; r++)); do
  for m in "${order[@]}"; do
    run_model "$m" "${models[$m]}" "$r"
    logs+=(--log "$m=$out/log.$m.$r")
  done
done
mkdir -p "$here/results"
command="bench/contact-models.sh --np $np --steps $steps --rounds $rounds"
[[ -z $result ]] || command+=" --result $result"
if [[ -z $ab ]]; then
  result=${result:-$here/results/contact-models-np$np.txt}
else
  result=${result:-$here/results/contact-models-ab-np$np.txt}
  command+=" --ab \"$(for l in "${build_labels[@]}"; do printf '%s=<%s build> ' "$l" "$l"; done | sed 's/ $//')\""
fi
{
  echo "# contact model cost on a settled packing, $np rank(s), $steps steps, $rounds interleaved"
  echo "# rounds: the pair time of the last run (sbtool timing --section Pair)"
  echo "# command: $command"
  "$SBTOOL" timing --section Pair --reference "$reference" "${logs[@]}"
} | tee "$result"
