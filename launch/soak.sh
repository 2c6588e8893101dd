#!/usr/bin/env bash
# A soak of the DDS rig: a HYDESTOC campaign (the shipped policy) over DDS
# while a seeded schedule kills the DDPG guidance process with kill -9 and
# starts a new one, again and again. Then it checks that no row was lost or
# duplicated, that no episode became a rig fault, that the clock dropped
# the process at every kill (its log names each drop; an episode flown
# meanwhile above h_switch counts fallbacks: PID flew it) and that every
# episode without a fallback equals the local rig's row, bit for bit.
#   launch/soak.sh [--episodes 1000] [--seed 1] [--faults 20] [--out DIR]
# Exit 0: all held; 1: a check failed (named); 2: bad arguments.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
usage_on_help "$@"
episodes=1000; seed=1; faults=20; out=""
whole() { [[ "$2" =~ ^[1-9][0-9]*$ ]] || die "$1: expected a positive whole number, got '$2'"; }
while [ $# -gt 0 ]; do
  case "$1" in
    --episodes) whole "$1" "${2:-}"; episodes="$2"; shift 2 ;;
    --seed) whole "$1" "${2:-}"; seed="$2"; shift 2 ;;
    --faults) whole "$1" "${2:-}"; faults="$2"; shift 2 ;;
    --out) out="${2:-}"; [ -n "$out" ] || die "--out: expected a folder"; shift 2 ;;
    *) die "unknown argument '$1' (--help: usage)" ;;
  esac
done
out="${out:-runs/soak-$(date +%Y%m%d-%H%M%S)}"
[ -e "$out" ] && die "$out exists already: choose another --out"
policy="$root/config/policies/ddpg-reference.json"
flags=(--rule hydestoc --h-switch-m 8 --policy "$policy" --scenario reference
       --episodes "$episodes" --seed "$seed")
pick_rig
dir=$(mktemp -d "${TMPDIR:-/tmp}/hydestoc-soak-XXXXXX")
clock=""
cleanup() {
  [ -n "$clock" ] && kill "$clock" 2> /dev/null
  "$root/launch/down.sh" --run-dir "$dir"
  forget_rig_credentials "$dir"
  release_rig
}
# The episodes the clock has reported done (its progress lines).
episodes_done() {
  grep -o "episodes: [0-9]*/" "$dir/logs/clock.log" 2> /dev/null | tail -n 1 | tr -dc 0-9 || true
}
trap cleanup EXIT
secure_rig "$dir"
"$root/launch/up.sh" hydestoc --rig "$rig" --run-dir "$dir" --policy "$policy" > /dev/null
role_uri clock
CYCLONEDDS_URI="$uri" "$bin/hydestoc-clock" --rig "$rig" "${flags[@]}" --step-deadline 1 \
  --rejoin-timeout 10 --out "$out" --log-file "$dir/logs/clock.log" 2> "$dir/logs/clock.stderr" &
clock=$!
RANDOM=$seed  # the schedule: seeded
kills=0
role_uri ddpg
for ((i = 1; i <= faults; ++i)); do
  sleep "$((2 + RANDOM % 6)).$((RANDOM % 10))"
  # A kill needs episodes after it for the clock to notice (its step
  # deadline is 1 s): none once fewer than 5 are left.
  done_now=$(episodes_done)
  kill -0 "$clock" 2> /dev/null && [ "${done_now:-0}" -le $((episodes - 5)) ] || break
  victim=$(awk '$2 == "ddpg" {p = $1} END {print p}' "$dir/pids")
  kill -9 "$victim" && kills=$((kills + 1))
  wait "$victim" 2> /dev/null || true  # reaped here, so bash does not report it
  echo "soak: fault $i: killed ddpg (pid $victim)"
  sleep "$((RANDOM % 3)).$((RANDOM % 10))"
  CYCLONEDDS_URI="$uri" "$bin/hydestoc-ddpg" --rig "$rig" --policy "$policy" \
    --log-file "$dir/logs/ddpg-$i.log" > /dev/null 2>> "$dir/logs/ddpg.stderr" &
  echo "$! ddpg" >> "$dir/pids"
done
status=0
wait "$clock" || status=$?
clock=""
[ $status -eq 0 ] || { tail -5 "$dir/logs/clock.stderr" >&2; echo "soak: the clock exited $status" >&2; exit 1; }
rows=$(awk -F, 'NR > 1' "$out/episodes.csv" | wc -l)
unique=$(awk -F, 'NR > 1 {print $1}' "$out/episodes.csv" | sort -un | wc -l)
faulted=$(grep -c ",rig_fault," "$out/episodes.csv" || true)
hit=$(awk -F, 'NR > 1 && $18 > 0' "$out/episodes.csv" | wc -l)
"$bin/hydestoc-mc" "${flags[@]}" --jobs 2 --out "$dir/local" --log-level warn > /dev/null
# Each DDS row flown without a fallback against the local rig's row of its episode.
differ=$(awk -F, 'NR == FNR {local[$1] = $0; next} FNR > 1 && $18 == 0 && local[$1] != $0' \
  "$dir/local/episodes.csv" "$out/episodes.csv" | wc -l)
drops=$(grep -c "dropped guidance source 'ddpg'" "$dir/logs/clock.log" || true)
echo "soak: $kills kills of ddpg during $episodes episodes, $drops drops by the clock; rows $rows" \
  "(unique $unique), rig faults $faulted, episodes with fallbacks $hit, rows without one unlike" \
  "the local rig's $differ"
[ "$rows" -eq "$episodes" ] && [ "$unique" -eq "$episodes" ] || { echo "soak: rows lost or duplicated" >&2; exit 1; }
[ "$faulted" -eq 0 ] || { echo "soak: a kill of an optional member made a rig fault" >&2; exit 1; }
[ "$drops" -eq "$kills" ] || { echo "soak: $kills kills but $drops drops logged" >&2; exit 1; }
[ "$differ" -eq 0 ] || { echo "soak: episodes without a fallback differ from the local rig's" >&2; exit 1; }
echo "soak: ok ($out)"
