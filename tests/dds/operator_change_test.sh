#!/usr/bin/env bash
# hydestoc-ctl's change "at step N of every episode" gives exactly the local
# rig's --switch-at N trajectory; a bad request is refused by the clock; a
# change from an episode on is what those episodes' rows say flew them.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
rig=201
up $rig "$work/set" dynamics sensor wind pid
"$bin/hydestoc-clock" --rig $rig --rule pid --scenario reference --episodes 2 --seed 8 \
  --startup-timeout 30 --out "$work/dds" --log-level warn > /dev/null 2> "$work/clock.err" &
clock=$!
# The clock waits for the arbiter; meanwhile the operator schedules a change.
answer=$("$bin/hydestoc-ctl" --rig $rig --change tvc=off --at-step 80 --timeout 20) ||
  fail "ctl exited $?: $answer"
echo "$answer" | grep -q "^taken: scheduled at step 80 of every episode" || fail "answer: $answer"
refused=$("$bin/hydestoc-ctl" --rig $rig --change rule=ddpg --timeout 20)
[ $? -eq 1 ] || fail "a mode with no source was not refused: $refused"
up $rig "$work/set" arbiter
wait $clock || fail "clock exited $?: $(cat "$work/clock.err")"
local_twin "$work/local" --rule pid --scenario reference --episodes 2 --seed 8 --switch-at 80:tvc=off
cmp "$work/dds/episodes.csv" "$work/local/episodes.csv" || fail "ctl change != --switch-at"

# From episode 1 on: PID with TVC off. Rows 1-2 say so and equal the local
# rig's campaign configured that way; row 0 is the campaign's own.
rig=211
up $rig "$work/set2" dynamics sensor wind pid
"$bin/hydestoc-clock" --rig $rig --rule pid --scenario reference --episodes 3 --seed 8 \
  --startup-timeout 30 --out "$work/dds2" --log-level warn > /dev/null 2> "$work/clock2.err" &
clock=$!
answer=$("$bin/hydestoc-ctl" --rig $rig --change tvc=off+h_switch_m=3 --from-episode 1 --timeout 20) ||
  fail "ctl --from-episode exited $?: $answer"
up $rig "$work/set2" arbiter
wait $clock || fail "clock exited $?: $(cat "$work/clock2.err")"
local_twin "$work/local2" --rule pid --scenario reference --episodes 1 --seed 8
local_twin "$work/local3" --rule pid --scenario reference --episodes 2 --first-episode 1 \
  --seed 8 --tvc off --h-switch-m 3
{ cat "$work/local2/episodes.csv"; tail -n +2 "$work/local3/episodes.csv"; } > "$work/expected.csv"
cmp "$work/dds2/episodes.csv" "$work/expected.csv" || fail "rows after --from-episode: $(cat "$work/dds2/episodes.csv")"
echo "ok: operator change at step 80 == --switch-at 80; rows from episode 1 say tvc off"
