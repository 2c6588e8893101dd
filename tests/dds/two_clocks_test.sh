#!/usr/bin/env bash
# Two clocks on one rig: the second is refused (exit 1, naming the other
# clock) as soon as it sees the first one's ticks, writes nothing, and the
# first campaign goes on undisturbed, equal to the local rig's.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
rig=212
up $rig "$work/set" dynamics sensor wind pid arbiter
flags=(--controller pid --scenario reference --episodes 20 --seed 3)
"$bin/hydestoc-clock" --rig $rig "${flags[@]}" --startup-timeout 30 --out "$work/first" \
  --log-level warn > /dev/null 2> "$work/first.err" &
first=$!
sleep 1.5
timeout 30 "$bin/hydestoc-clock" --rig $rig --controller pid --scenario reference --episodes 2 \
  --seed 4 --startup-timeout 30 --out "$work/second" --log-level warn > /dev/null 2> "$work/second.err"
status=$?
[ $status -eq 1 ] || fail "second clock: exit $status, expected 1: $(cat "$work/second.err")"
grep -q "another clock (campaign [0-9a-f]*) is running rig $rig" "$work/second.err" ||
  fail "second clock's message: $(cat "$work/second.err")"
[ -e "$work/second" ] && fail "the refused clock wrote a run folder"
timeout 60 tail --pid=$first -f /dev/null || { kill $first; fail "first clock hangs"; }
wait $first || fail "first clock exited $?: $(cat "$work/first.err")"
local_twin "$work/local" "${flags[@]}"
cmp "$work/first/episodes.csv" "$work/local/episodes.csv" || fail "the first campaign was disturbed"
echo "ok: a second clock on a rig is refused, naming the first; the first runs on undisturbed"
