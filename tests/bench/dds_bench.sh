#!/usr/bin/env bash
# Lockstep rate of the DDS rig: the full PID set against a bare chain of the
# same shape (hydestoc-bench-relay: same topics, QoS and lockstep member, no
# logic) and against the same set under DDS Security (launch/credentials.sh:
# its default, with --data sign and with --metadata encrypt), measured in the
# same run on the same clock. Prints the rates, the ratios,
# the real-time factor and the step latency quantiles.
#   tests/bench/dds_bench.sh [EPISODES]
set -euo pipefail
source "$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)/launch/common.sh"
episodes="${1:-20}"
work=$(mktemp -d); trap 'stop_pids "$work/pids"; rm -rf "$work"' EXIT
rate() {  # rate RIG LABEL: run the clock, print its lockstep line
  role_uri clock
  CYCLONEDDS_URI="$uri" "$bin/hydestoc-clock" --rig "$1" --controller pid --scenario reference --episodes "$episodes" \
    --seed 1 --out "$work/run-$1" --log-file "$work/clock-$1.log" > /dev/null 2>&1
  echo "$2: $(grep -o 'lockstep: .*' "$work/clock-$1.log")"
}
for m in dynamics sensor wind pid arbiter; do
  "$bin/hydestoc-$m" --rig 221 --log-level warn > /dev/null 2>&1 & echo "$! $m" >> "$work/pids"
done
full=$(rate 221 "full set  ")
stop_pids "$work/pids"
for r in dynamics sensor wind pid arbiter; do
  "$root/build/tests/bench/hydestoc-bench-relay" --role $r --rig 222 --log-level warn \
    > /dev/null 2>&1 & echo "$! relay-$r" >> "$work/pids"
done
bare=$(rate 222 "bare chain")
stop_pids "$work/pids"
# secured_set RIG CRED [credentials.sh flags]: the set on RIG under new credentials.
secured_set() {
  local rig="$1" cred="$2" m; shift 2
  "$root/launch/credentials.sh" --out "$cred" "$@" > /dev/null
  export HYDESTOC_CREDENTIALS="$cred"
  for m in dynamics sensor wind pid arbiter; do
    role_uri $m
    CYCLONEDDS_URI="$uri" "$bin/hydestoc-$m" --rig "$rig" --log-level warn > /dev/null 2>&1 &
    echo "$! $m" >> "$work/pids"
  done
}
secured_set 223 "$work/cred"
secured=$(rate 223 "secured   ")
stop_pids "$work/pids"
secured_set 226 "$work/signed" --data sign
signed=$(rate 226 "signed    ")
stop_pids "$work/pids"
secured_set 227 "$work/strict" --metadata encrypt
strict=$(rate 227 "strict    ")
unset HYDESTOC_CREDENTIALS
echo "$full"; echo "$bare"; echo "$secured"; echo "$signed"; echo "$strict"
steps_of() { echo "$1" | grep -o '[0-9]* steps/s' | cut -d' ' -f1; }
f=$(steps_of "$full"); b=$(steps_of "$bare"); s=$(steps_of "$secured"); g=$(steps_of "$signed")
t=$(steps_of "$strict")
echo "full / bare = $(( 100 * f / b )) %"
echo "secured / full = $(( 100 * s / f )) % (metadata not protected, data encrypted: the default)"
echo "signed / full = $(( 100 * g / f )) % (--data sign: data authenticated, not encrypted)"
echo "strict / full = $(( 100 * t / f )) % (--metadata encrypt)"
