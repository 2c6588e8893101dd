#!/usr/bin/env bash
# The GA's acceptance check: the best individual of the first and of the
# last generation of a hydestoc-ga run (DIR/generation_best/), each
# retrained on fresh seeds and flown on held-out reference episodes; prints
# the mean fitness, landings and miss with their spread over the seeds.
#   launch/ga_check.sh GA_DIR --out DIR [--seeds 101,102,103] [--episodes 600] [--landings 100]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
usage_on_help "$@"
ga=""; out=""; seeds="101,102,103"; episodes=600; landings=100
value_flags --out=out --seeds=seeds --episodes=episodes --landings=landings -- "$@"
for a in "${rest[@]}"; do
  case "$a" in
    -*) die "unknown option '$a'" ;;
    *) ga="$a" ;;
  esac
done
[ -n "$ga" ] && [ -n "$out" ] || die "usage: launch/ga_check.sh GA_DIR --out DIR [--seeds S,S] [--episodes E]"
best="$ga/generation_best"
[ -d "$best" ] || die "$best: not there; is $ga a finished hydestoc-ga run?"
first="$best/generation-0.yaml"
last="$(ls "$best"/generation-*.yaml | sort -t- -k2 -n | tail -n 1)"
need_new_out "$out"
mkdir -p "$out"
tb="$tuning/hydestoc-train"; mc="$bin/hydestoc-mc"
for which in first last; do
  rsf=$([ $which = first ] && echo "$first" || echo "$last")
  for seed in ${seeds//,/ }; do
    # Two trainings at a time on two cores; each is deterministic on its own.
    ( "$tb" --rsf "$rsf" --episodes "$episodes" --tau 0.005 --seed "$seed" \
        --out "$out/$which-seed-$seed" --log-level warn > /dev/null &&
      "$mc" --rule ddpg --policy "$out/$which-seed-$seed/policy.json" --scenario reference \
        --episodes "$landings" --seed 1 --out "$out/$which-seed-$seed/mc" --log-level warn > /dev/null ) &
    [ "$(jobs -r | wc -l)" -ge 2 ] && wait -n
  done
done
wait
{
printf '%-6s %-28s %-12s %-10s %s\n' best rsf seed landed "mean fitness / miss (m)"
for which in first last; do
  for seed in ${seeds//,/ }; do
    s="$out/$which-seed-$seed/mc/summary.txt"
    printf '%-6s %-28s %-12s %-10s %s\n' "$which" "$(basename "$([ $which = first ] && echo "$first" || echo "$last")")" "$seed" \
      "$(grep -o 'landed [0-9]*' "$s" | head -n 1 | cut -d' ' -f2)" \
      "$(grep -o 'mean fitness [0-9.]*' "$s" | cut -d' ' -f3) / $(awk '/miss_m/ {print $3}' "$s")"
  done
done
for which in first last; do  # mean and spread (population std) of the fitness over the seeds
  for seed in ${seeds//,/ }; do
    grep -o 'mean fitness [0-9.]*' "$out/$which-seed-$seed/mc/summary.txt" | cut -d' ' -f3
  done | awk -v w="$which" '{s += $1; q += $1 * $1; n++}
    END {m = s / n; v = q / n - m * m; printf "%-6s mean fitness %.3f +- %.3f over %d seeds\n", w, m, sqrt(v > 0 ? v : 0), n}'
done
} | tee "$out/check.txt"
