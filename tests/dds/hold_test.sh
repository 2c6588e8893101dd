#!/usr/bin/env bash
# The overrun policy hold: a paced HYDESTOC campaign whose DDPG process is
# frozen (SIGSTOP) for a second mid-episode flies on, the arbiter flying
# those steps without DDPG (PID takes them: counted fallbacks); every drop
# is in drops.csv and in timing.json, the arbiter's log says where DDPG was
# late and where it was on time again, and the local rig flying the same
# campaign with --drops drops.csv gives the same episodes.csv and
# summary.json, bit for bit. Refused by name, exit 2: hold unpaced.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
rig=226
clock="$bin/hydestoc-clock"
out=$("$clock" --rig $rig --rule pid --episodes 1 --out "$work/refused" --overrun hold 2>&1)
[ $? -eq 2 ] || fail "hold unpaced: not refused with exit 2 ($out)"
grep -qF -- "--overrun hold: a budget is a paced campaign's (--realtime F)" <<< "$out" ||
  fail "the refusal lacks its reason: $out"
[ ! -e "$work/refused" ] || fail "a refused campaign wrote its folder"

policy="$root/config/policies/ddpg-reference.json"
up $rig "$work/hold" dynamics sensor wind pid arbiter
"$bin/hydestoc-ddpg" --rig $rig --policy "$policy" --log-file "$work/hold/logs/ddpg.log" \
  > /dev/null 2>&1 &
ddpg=$!
echo "$ddpg ddpg" >> "$work/hold/pids"
flags=(--rule hydestoc --h-switch-m 8 --policy "$policy" --scenario reference --episodes 2 --seed 5)
"$clock" --rig $rig "${flags[@]}" --realtime 1 --budget 8ms --overrun hold \
  --out "$work/hold/run" --log-file "$work/hold/logs/clock.log" > /dev/null 2>&1 &
clock_pid=$!
# Frozen a second into the first episode (high above h_switch: DDPG flies).
for _ in $(seq 300); do grep -q "roster v" "$work/hold/logs/clock.log" 2>/dev/null && break; sleep 0.1; done
sleep 1
kill -STOP $ddpg
sleep 1
kill -CONT $ddpg
wait $clock_pid || fail "the hold campaign failed (exit $?)"

run="$work/hold/run"
drops=$(($(wc -l < "$run/drops.csv") - 1))
# Another source may be held too where the machine is loaded: each is recorded.
ddpg_drops=$(awk -F, 'NR > 1 && $3 == "ddpg"' "$run/drops.csv" | wc -l)
[ "$ddpg_drops" -ge 30 ] || fail "only $ddpg_drops drops of the frozen DDPG for a second's freeze"
grep -q rig_fault "$run/episodes.csv" && fail "an episode became a rig fault: $(cat "$run/episodes.csv")"
python3 - "$run/timing.json" "$drops" <<'PY' || fail "timing.json does not account for the drops"
import json, sys
t = json.load(open(sys.argv[1]))
assert t["policy"] == "hold" and t["drops"] == int(sys.argv[2]), t
PY
grep -q "ddpg is late: held" "$work/hold/logs/arbiter.log" || fail "the arbiter did not log the hold"
grep -q "ddpg is on time again" "$work/hold/logs/arbiter.log" ||
  fail "DDPG never came back on time after the freeze"
fallbacks=$(awk -F, 'NR == 1 {for (i = 1; i <= NF; ++i) if ($i == "fallbacks") c = i} NR > 1 {n += $c} END {print n}' "$run/episodes.csv")
[ "$fallbacks" -gt 0 ] || fail "no fallback counted while DDPG was held"

local_twin "$work/local" "${flags[@]}" --drops "$run/drops.csv"
for f in episodes.csv summary.json; do
  cmp "$run/$f" "$work/local/$f" || fail "$f differs from the local rig's replay of the drops"
done
local_twin "$work/plain" "${flags[@]}"
cmp -s "$run/episodes.csv" "$work/plain/episodes.csv" &&
  fail "the drops changed nothing: the test proves nothing"
echo "ok: $drops drops of a frozen DDPG recorded, replayed on the local rig bit for bit"
