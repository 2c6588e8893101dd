#!/usr/bin/env bash
# hydestoc-ctl's change "at step N of every episode" gives exactly the local
# rig's --switch-at N trajectory; a bad request is refused by the clock.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
rig=201
up $rig "$work/set" dynamics sensor wind pid
"$bin/hydestoc-clock" --rig $rig --controller pid --scenario reference --episodes 2 --seed 8 \
  --startup-timeout 30 --out "$work/dds" --log-level warn > /dev/null 2> "$work/clock.err" &
clock=$!
# The clock waits for the arbiter; meanwhile the operator schedules a change.
answer=$("$bin/hydestoc-ctl" --rig $rig --change tvc=off --at-step 80 --timeout 20) ||
  fail "ctl exited $?: $answer"
echo "$answer" | grep -q "^taken: scheduled at step 80 of every episode" || fail "answer: $answer"
refused=$("$bin/hydestoc-ctl" --rig $rig --change mode=ddpg --timeout 20)
[ $? -eq 1 ] || fail "a mode with no source was not refused: $refused"
up $rig "$work/set" arbiter
wait $clock || fail "clock exited $?: $(cat "$work/clock.err")"
local_twin "$work/local" --controller pid --scenario reference --episodes 2 --seed 8 --switch-at 80:tvc=off
cmp "$work/dds/episodes.csv" "$work/local/episodes.csv" || fail "ctl change != --switch-at"
echo "ok: operator change at step 80 == --switch-at 80"
