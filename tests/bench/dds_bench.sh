#!/usr/bin/env bash
# Lockstep rate of the DDS rig: the full PID set against itself with a Tick
# and a StepDone every step (--steps-per-tick 1), against a bare chain of
# the same shape (hydestoc-bench-relay: same topics, QoS and lockstep
# member, no logic) and against the same set under DDS Security
# (launch/credentials.sh: its default, with --data sign and with --metadata
# encrypt). Each round runs every variant once, in turn, alone on the
# machine (idle DDS processes cost rate); the ratios are taken within a
# round, so that the machine's drift between rounds cancels. Prints each run's lockstep line, the
# per-round ratios to the full set and their medians.
#   tests/bench/dds_bench.sh [EPISODES] [ROUNDS]
set -euo pipefail
source "$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)/launch/common.sh"
episodes="${1:-20}"
rounds="${2:-1}"
[[ "$episodes" =~ ^[1-9][0-9]*$ ]] || die "EPISODES: expected a positive whole number, got '$episodes'"
[[ "$rounds" =~ ^[1-9][0-9]*$ ]] || die "ROUNDS: expected a positive whole number, got '$rounds'"
work=$(mktemp -d); trap 'stop_pids "$work/pids"; rm -rf "$work"' EXIT
members=(dynamics sensor wind pid arbiter)

# Per variant: its rig id, and its credentials folder (none: unsecured).
declare -A rig_of=([full]=221 [stepwise]=224 [bare]=222 [secured]=223 [signed]=226 [strict]=227)
declare -A cred_of=([full]="" [stepwise]="" [bare]="" [secured]="$work/secured"
  [signed]="$work/signed" [strict]="$work/strict")
variants=(full stepwise bare secured signed strict)
"$root/launch/credentials.sh" --out "$work/secured" > /dev/null
"$root/launch/credentials.sh" --out "$work/signed" --data sign > /dev/null
"$root/launch/credentials.sh" --out "$work/strict" --metadata encrypt > /dev/null

# up VARIANT: its five processes on its rig.
up() {
  local v="$1" m
  for m in "${members[@]}"; do
    if [ "$v" = bare ]; then
      "$root/build/tests/bench/hydestoc-bench-relay" --role "$m" --rig "${rig_of[$v]}" \
        --log-level warn > /dev/null 2>&1 &
    else
      HYDESTOC_CREDENTIALS="${cred_of[$v]}" role_uri "$m"
      CYCLONEDDS_URI="$uri" "$bin/hydestoc-$m" --rig "${rig_of[$v]}" --log-level warn > /dev/null 2>&1 &
    fi
    echo "$! $v-$m" >> "$work/pids"
  done
}

# run VARIANT ROUND: brings the variant up, runs its campaign, takes it down;
# its steps/s into $work/rate-VARIANT-ROUND, its lockstep line printed.
run() {
  local v="$1" r="$2" log="$work/clock-$1-$2.log" per_tick=()
  [ "$v" = stepwise ] && per_tick=(--steps-per-tick 1)
  up "$v"
  HYDESTOC_CREDENTIALS="${cred_of[$v]}" role_uri clock
  CYCLONEDDS_URI="$uri" "$bin/hydestoc-clock" --rig "${rig_of[$v]}" --rule pid \
    --scenario reference --episodes "$episodes" --seed 1 "${per_tick[@]}" --out "$work/run-$v-$r" \
    --log-file "$log" > /dev/null 2>&1 || die "$v, round $r: the clock failed (its log: $(tail -3 "$log"))"
  stop_pids "$work/pids"; rm -f "$work/pids"
  grep -o '[0-9]* steps/s' "$log" | cut -d' ' -f1 > "$work/rate-$v-$r"
  printf 'round %d %-8s %s\n' "$r" "$v:" "$(grep -o 'lockstep: .*' "$log")"
}

for r in $(seq "$rounds"); do
  for v in "${variants[@]}"; do run "$v" "$r"; done
done

declare -A what=([stepwise]="a Tick and a StepDone every step" [bare]="the full set / the bare chain"
  [secured]="metadata not protected, data encrypted: the default"
  [signed]="--data sign: data authenticated, not encrypted" [strict]="--metadata encrypt")
for v in stepwise bare secured signed strict; do
  ratios=()
  for r in $(seq "$rounds"); do
    f=$(cat "$work/rate-full-$r"); x=$(cat "$work/rate-$v-$r")
    if [ "$v" = bare ]; then ratios+=($((100 * f / x))); else ratios+=($((100 * x / f))); fi
  done
  label="$v / full"; [ "$v" = bare ] && label="full / bare"
  echo "$label = ${ratios[*]} % (median $(printf '%s\n' "${ratios[@]}" | median) %; ${what[$v]})"
done
