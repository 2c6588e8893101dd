#!/usr/bin/env bash
# The wind test of the HYDESTOC work on the local rig: the reference PID,
# DDPG and HYDESTOC each over the same seeded episodes of `wind50` (the
# reference start with the 50 N epsilon-greedy wind), their failure rates
# side by side with the study's (PID 100 %, HYDESTOC-8 m 29 %, GA-DDPG 0 %).
#   launch/wind_study.sh --out DIR [--episodes 1000] [--seed 1] [--policy FILE]
#                        [--gains FILE] [--h-switch 8]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
episodes=1000; seed=1; h_switch=8; out=""; gains=()
policy="$root/config/policies/ddpg-reference.json"
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out="$2"; shift 2 ;;
    --episodes) episodes="$2"; shift 2 ;;
    --seed) seed="$2"; shift 2 ;;
    --policy) policy="$2"; shift 2 ;;
    --gains) gains=(--gains "$2"); shift 2 ;;
    --h-switch) h_switch="$2"; shift 2 ;;
    *) die "unknown argument '$1'" ;;
  esac
done
[ -n "$out" ] || die "--out DIR is required"
[ -e "$out" ] && die "$out: exists already; choose another folder"
mkdir -p "$out"
for law in pid ddpg hydestoc; do
  echo "== $law on wind50: $episodes episodes from seed $seed"
  "$bin/hydestoc-mc" --controller "$law" --h-switch "$h_switch" --policy "$policy" "${gains[@]}" \
    --scenario wind50 --episodes "$episodes" --seed "$seed" --out "$out/$law" --log-level warn \
    > "$out/$law.txt"
done
"$bin/hydestoc-compare" "$out/pid" "$out/ddpg" "$out/hydestoc" | tee "$out/compare.txt"
{
  echo
  printf '%-10s %14s %14s\n' law "failed (here)" "failed (study)"
  for law in pid ddpg hydestoc; do
    case "$law" in pid) study="100 %" ;; ddpg) study="0 % (GA-DDPG)" ;; *) study="29 % (8 m)" ;; esac
    landed=$(grep -o '"landed": *[0-9]*' "$out/$law/summary.json" | head -n 1 | grep -o '[0-9]*$')
    printf '%-10s %12s %% %14s\n' "$law" "$(( (episodes - landed) * 100 / episodes ))" "$study"
  done
} | tee -a "$out/compare.txt"
