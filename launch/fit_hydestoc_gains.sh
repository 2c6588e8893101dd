#!/usr/bin/env bash
# Fits the PID gains that serve HYDESTOC (config/pid_gains_hydestoc.yaml):
# hydestoc-pidfit flying HYDESTOC (the shipped policy above 8 m, a 60-step
# blended handover, sigma-delta side modulation), so that the PID is fitted
# on the states DDPG hands over, in four stages from the fitted PID gains,
# each starting where the one before stopped, on an ensemble of its own:
#   1, 2: reference and dispersed starts; residual scales a miss of 3 cm,
#         touchdown speeds of 0.1-0.15 m/s, 4 kg of propellant, 1 m of RMS
#         lateral offset; the second weighs the touchdown speed harder;
#   3:    wind50 joins the ensemble, the miss weighs 1 cm, and the side
#         loop's position gain may leave the default bounds (it wants a
#         stiff loop: the thrusters pulse anyway);
#   4:    the main loop gets the square-root descent (descent_knee): the
#         start is a 1.5 m/s^2 braking at stage 3's kd/kp (knee 1.57) and a
#         target just below the touchdown height (target_dy 0.009: about
#         0.3 m/s at touchdown); the fit moves both.
# Each stage holds out 200 episodes per set (seed 7001).
#   launch/fit_hydestoc_gains.sh --out DIR [--policy FILE] [--jobs 2]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
usage_on_help "$@"
out=""; jobs=2; policy="$root/config/policies/ddpg-reference.json"
value_flags --out=out --policy=policy --jobs=jobs -- "$@"
no_rest
need_new_out "$out"
[ -f "$policy" ] || die "--policy: $policy: no such file"
ensure_built
pidfit="$tuning/hydestoc-pidfit"
mkdir -p "$out"
hydestoc=(--rule hydestoc --policy "$policy" --h-switch-m 8 "${tuned_switches[@]}"
          --jobs "$jobs" --evaluate 200 --eval-seed 7001 --log-level warn)
stiff_side=(--bound side_thrusters.x_coupling=0:48 --bound side_thrusters.kp=0.5:90)
stage() {  # N START [hydestoc-pidfit flags...]
  local n="$1" start="$2"; shift 2
  echo "stage $n of 4: from $(basename "$(dirname "$start")")/$(basename "$start")" >&2
  "$pidfit" "${hydestoc[@]}" --gains "$start" "$@" --out "$out/stage$n" > "$out/stage$n.txt"
}
stage 1 "$root/config/pid_gains_fitted.yaml" --eval-sets reference \
  --ensemble reference:32,dispersed:32 --seed 1 --max-iterations 80 \
  --scale miss=0.03 --scale td_vy=0.15 --scale td_vx=0.1 --scale fuel=4 --scale lateral_rms=1
stage 2 "$out/stage1/pid_gains.yaml" --eval-sets reference \
  --ensemble reference:32,dispersed:32 --seed 2 --max-iterations 60 \
  --scale miss=0.03 --scale td_vy=0.1 --scale fuel=4 --scale lateral_rms=1
windy=(--eval-sets reference,wind50 --ensemble reference:32,dispersed:16,wind50:16
       --scale miss=0.01 --scale td_vy=0.2 --scale fuel=2 --scale lateral_rms=1)
stage 3 "$out/stage2/pid_gains.yaml" "${windy[@]}" "${stiff_side[@]}" --seed 3 --max-iterations 60
sed -e 's/^  target_dy: .*/  target_dy: 0.009/' -e 's/^  x_gain: .*/&\n  descent_knee: 1.57/' \
  "$out/stage3/pid_gains.yaml" > "$out/stage4-start.yaml"
stage 4 "$out/stage4-start.yaml" "${windy[@]}" "${stiff_side[@]}" \
  --bound main_engine.target_dy=-0.3:0.05 --seed 4 --max-iterations 40
{
  echo "# PID gains for HYDESTOC: launch/fit_hydestoc_gains.sh, four stages; the last:"
  sed -e "s|--gains [^ ]*/stage4-start.yaml|--gains STAGE4-START|" -e "s|$root/||g" "$out/stage4/pid_gains.yaml"
} > "$out/pid_gains.yaml"
tail -n 9 "$out/stage4.txt" >&2
echo "gains: $out/pid_gains.yaml" >&2
