#!/usr/bin/env bash
# The main job: installs what is missing, builds, then runs a Monte Carlo
# campaign over DDS for each guidance law on the same seeds and prints the
# comparison, paired on the episodes: the best configuration the project
# ships — DDPG over the MPC (DDPG above h_switch, the MPC below, a blended
# handover, side-thruster modulation) — then HYDESTOC tuned (the same with
# the PID and the HYDESTOC gains below), and beside them the study's laws:
# the reference PID, DDPG with the shipped policy and the study's HYDESTOC
# (the same switch, the reference PID, no blend, no modulation); and the
# MPC guidance alone (config/mpc.yaml, modulated side thrusters). Run
# folders land under runs/demo-<time>/.
#   launch/demo.sh [--episodes N] [--seed S] [--scenario SET] [--policy FILE] [--h-switch-m M]
#                  [--gains FILE]   (the study's laws' PID gains; default: the reference PID)
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
usage_on_help "$@"
episodes=30; seed=1; scenario=reference; h_switch=8
policy="$root/config/policies/ddpg-reference.json"; gains_file=""; gains=()
switches=("${tuned_switches[@]}")
tuned=(--gains "$tuned_gains" "${switches[@]}")
value_flags --episodes=episodes --seed=seed --scenario=scenario --policy=policy \
  --h-switch-m=h_switch --h-switch=h_switch --gains=gains_file -- "$@"
no_rest
if [ -n "$gains_file" ]; then gains=(--gains "$gains_file"); fi
if in_source_tree; then "$root/launch/deps.sh"; fi
ensure_built
out="$runs/demo-$(date +%Y%m%d-%H%M%S)"
mkdir -p "$out"
laws=(ddpg-mpc hydestoc-tuned pid ddpg hydestoc mpc)
for law in "${laws[@]}"; do
  echo "== $law over DDS: $episodes $scenario episodes from seed $seed"
  case "$law" in
    pid) members=(pid --rule pid "${gains[@]}") ;;
    ddpg) members=(hydestoc --policy "$policy" --rule ddpg) ;;
    hydestoc) members=(hydestoc --policy "$policy" --rule hydestoc --h-switch-m "$h_switch" "${gains[@]}") ;;
    hydestoc-tuned) members=(hydestoc --policy "$policy" --rule hydestoc --h-switch-m "$h_switch" "${tuned[@]}") ;;
    ddpg-mpc) members=(ddpg-mpc --policy "$policy" --rule ddpg/mpc --h-switch-m "$h_switch" "${switches[@]}") ;;
    mpc) members=(mpc --rule mpc --side-modulation sigma-delta) ;;
  esac
  "$root/launch/montecarlo.sh" "${members[@]}" --scenario "$scenario" \
    --episodes "$episodes" --seed "$seed" --out "$out/$law" --log-level warn
done
echo
dirs=()
for law in "${laws[@]}"; do dirs+=("$out/$law"); done
"$bin/hydestoc-compare" --paired "${dirs[@]}"
echo "run folders: $out"
