#!/usr/bin/env bash
# Regenerates the result tables of docs/results/ on the local rig: every guidance
# law on the same seeded episodes of each set (reference, the airborne wind
# along x, the study's random-direction wind, and the wind that goes on
# blowing on the ground), two campaigns at a time, then one table per set
# and the tuned HYDESTOC paired with each other law on the same episodes.
# The laws: the study's (reference PID, DDPG, HYDESTOC-8), the fitted PID
# alone and in HYDESTOC, and the tuned HYDESTOC (the HYDESTOC gains, a
# 60-step blended handover, sigma-delta side modulation) beside each of its
# parts flown alone with the same switches; and the MPC alone and under
# DDPG (ddpg/mpc), with the side modulation it is flown with.
#   launch/tables.sh --out DIR [--episodes 1000] [--seed 9001] [--policy FILE]
#                    [--sets "reference wind50 wind50_dir wind50_ground"]
#                    [--laws "hydestoc-tuned pid-tuned ..."]  (a subset of the laws below,
#                     flown in the order below: the first is the one the others are paired with)
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
usage_on_help "$@"
episodes=1000; seed=9001; out=""; sets="reference wind50 wind50_dir wind50_ground"; wanted=""
policy="$root/config/policies/ddpg-reference.json"
fitted="$root/config/pid_gains_fitted.yaml"
tuned="$tuned_gains"
engineered="${tuned_switches[*]}"
value_flags --out=out --episodes=episodes --seed=seed --policy=policy --sets=sets --laws=wanted \
  -- "$@"
no_rest
need_new_out "$out"
[ -f "$policy" ] || die "--policy: $policy: no such file"
ensure_built

# law name, then its hydestoc-mc flags
laws=(
  "hydestoc-tuned|--rule hydestoc --h-switch-m 8 --policy $policy --gains $tuned $engineered"
  "pid-tuned|--rule pid --gains $tuned $engineered"
  "ddpg-modulated|--rule ddpg --policy $policy $engineered"
  "pid|--rule pid"
  "pid-fitted|--rule pid --gains $fitted"
  "ddpg|--rule ddpg --policy $policy"
  "hydestoc|--rule hydestoc --h-switch-m 8 --policy $policy"
  "hydestoc-fitted|--rule hydestoc --h-switch-m 8 --policy $policy --gains $fitted"
  "mpc|--rule mpc --side-modulation sigma-delta"
  "ddpg-mpc|--rule ddpg/mpc --h-switch-m 8 --policy $policy $engineered"
)
if [ -n "$wanted" ]; then
  chosen=()
  for name in $wanted; do
    found=""
    for entry in "${laws[@]}"; do [ "${entry%%|*}" = "$name" ] && found=1; done
    [ -n "$found" ] || die "--laws: unknown law '$name' (one of: ${laws[*]%%|*})"
  done
  for entry in "${laws[@]}"; do
    for name in $wanted; do [ "${entry%%|*}" = "$name" ] && { chosen+=("$entry"); break; }; done
  done
  laws=("${chosen[@]}")
fi
mkdir -p "$out"

pids=()
stop() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done; }
trap stop EXIT
run() {  # set law flags...
  local set="$1" law="$2"; shift 2
  # shellcheck disable=SC2068
  "$bin/hydestoc-mc" $@ --scenario "$set" --episodes "$episodes" --seed "$seed" \
    --out "$out/$set/$law" --log-level warn > "$out/$set/$law.txt"
}
started=$(date +%s); total=0; done_runs=0
for set in $sets; do total=$((total + ${#laws[@]})); done
for set in $sets; do
  mkdir -p "$out/$set"
  for entry in "${laws[@]}"; do
    run "$set" "${entry%%|*}" ${entry#*|} &
    pids+=($!)
    if [ ${#pids[@]} -ge 2 ]; then
      wait "${pids[0]}"; pids=("${pids[@]:1}"); done_runs=$((done_runs + 1))
      echo "tables: $done_runs of $total campaigns, $(( $(date +%s) - started )) s" >&2
    fi
  done
done
for p in "${pids[@]}"; do wait "$p"; done
pids=()
for set in $sets; do
  {
    echo "== $set: $episodes episodes from seed $seed (local rig)"
    dirs=()
    for entry in "${laws[@]}"; do dirs+=("$out/$set/${entry%%|*}"); done
    "$bin/hydestoc-compare" --paired "${dirs[@]}"
    echo
  } | tee -a "$out/tables.txt"
done
echo "tables: $out/tables.txt" >&2
