#!/usr/bin/env bash
# Fits the PID gains that serve HYDESTOC (config/pid_gains_hydestoc.yaml):
# hydestoc-pidfit flying HYDESTOC (the shipped policy above 8 m, a 60-step
# blended handover, sigma-delta side modulation), so that the PID is fitted
# on the states DDPG hands over, in two stages from the fitted PID gains:
# the second starts where the first stopped, on another ensemble, with the
# touchdown speed weighted harder. Residual scales are the aims: a miss of
# 3 cm, touchdown speeds of 0.1-0.15 m/s, 4 kg of propellant, 1 m of RMS
# lateral offset. Each stage holds out 200 reference episodes (seed 7001).
#   launch/fit_hydestoc_gains.sh --out DIR [--policy FILE] [--jobs 2]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
usage_on_help "$@"
out=""; jobs=2; policy="$root/config/policies/ddpg-reference.json"
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out="$2"; shift 2 ;;
    --policy) policy="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    *) die "unknown argument '$1'" ;;
  esac
done
need_new_out "$out"
[ -f "$policy" ] || die "--policy: $policy: no such file"
"$root/launch/build.sh" > /dev/null
pidfit="$root/build/tuning/hydestoc-pidfit"
mkdir -p "$out"
hydestoc=(--controller hydestoc --policy "$policy" --h-switch 8 --blend-steps 60
          --side-modulation sigma-delta --jobs "$jobs" --evaluate 200 --eval-sets reference
          --eval-seed 7001 --log-level warn)
echo "stage 1 of 2: from config/pid_gains_fitted.yaml" >&2
"$pidfit" "${hydestoc[@]}" --gains "$root/config/pid_gains_fitted.yaml" \
  --ensemble reference:32,dispersed:32 --seed 1 --max-iterations 80 \
  --scale miss=0.03 --scale td_vy=0.15 --scale td_vx=0.1 --scale fuel=4 --scale lateral_rms=1 \
  --out "$out/stage1" > "$out/stage1.txt"
echo "stage 2 of 2: from stage 1's gains" >&2
"$pidfit" "${hydestoc[@]}" --gains "$out/stage1/pid_gains.yaml" \
  --ensemble reference:32,dispersed:32 --seed 2 --max-iterations 60 \
  --scale miss=0.03 --scale td_vy=0.1 --scale fuel=4 --scale lateral_rms=1 \
  --out "$out/stage2" > "$out/stage2.txt"
{
  echo "# PID gains for HYDESTOC: launch/fit_hydestoc_gains.sh, two stages; the second:"
  sed -e "s|--gains [^ ]*/stage1/pid_gains.yaml|--gains STAGE1|" -e "s|$root/||g" "$out/stage2/pid_gains.yaml"
} > "$out/pid_gains.yaml"
tail -n 4 "$out/stage2.txt" >&2
echo "gains: $out/pid_gains.yaml" >&2
