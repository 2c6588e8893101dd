#!/usr/bin/env bash
# Two clocks on one rig: the second is refused (exit 1, naming the other
# clock) as soon as it sees the first one's ticks, writes nothing, and the
# first campaign goes on undisturbed, equal to the local rig's. The race is
# forced: the first clock is stopped (SIGSTOP, well inside its lease) when
# the second publishes its episode start, so the members must hold on to the
# first campaign themselves, not rely on the second clock seeing a tick in
# time. Then two clocks started at once, which may split the members
# between them: the later one stops, its members come over, and the earlier
# one's campaign equals the local rig's.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
rig=212
up $rig "$work/set" dynamics sensor wind pid arbiter
# wait_for FILE PATTERN SECONDS: until PATTERN is in FILE.
wait_for() {
  local i
  for ((i = 0; i < $3 * 10; ++i)); do
    grep -q "$2" "$1" 2> /dev/null && return 0
    sleep 0.1
  done
  return 1
}
flags=(--rule pid --scenario reference --episodes 20 --seed 3)
"$bin/hydestoc-clock" --rig $rig "${flags[@]}" --startup-timeout 30 --step-deadline 20 \
  --out "$work/first" --log-file "$work/first.log" > /dev/null 2> "$work/first.err" &
first=$!
trap 'kill -CONT $first 2> /dev/null; cleanup' EXIT
wait_for "$work/first.log" "episodes: [0-9]*/20" 30 || fail "the first clock did not run an episode"
kill -STOP $first
timeout 60 "$bin/hydestoc-clock" --rig $rig --rule pid --scenario reference --episodes 2 \
  --seed 4 --startup-timeout 30 --out "$work/second" --log-level warn > /dev/null \
  2> "$work/second.err" &
second=$!
wait_for "$work/set/logs/sensor.log" "campaign [0-9a-f]* waits: this member is in campaign" 20 ||
  fail "the sensor did not hold on to the first campaign when the second clock started one"
kill -CONT $first
wait $second
status=$?
[ $status -eq 1 ] || fail "second clock: exit $status, expected 1: $(cat "$work/second.err")"
grep -q "another clock (campaign [0-9a-f]*) is running rig $rig" "$work/second.err" ||
  fail "second clock's message: $(cat "$work/second.err")"
[ -e "$work/second" ] && fail "the refused clock wrote a run folder"
timeout 60 tail --pid=$first -f /dev/null || { kill $first; fail "first clock hangs"; }
wait $first || fail "first clock exited $?: $(cat "$work/first.err")"
local_twin "$work/local" "${flags[@]}"
cmp "$work/first/episodes.csv" "$work/local/episodes.csv" || fail "the first campaign was disturbed"

clocks=()
for seed in 5 6; do
  "$bin/hydestoc-clock" --rig $rig --rule pid --scenario reference --episodes 3 --seed $seed \
    --startup-timeout 30 --out "$work/at-once-$seed" --log-level warn > /dev/null \
    2> "$work/at-once-$seed.err" &
  clocks+=($!)
done
statuses=()
for c in "${clocks[@]}"; do
  timeout 90 tail --pid=$c -f /dev/null || { kill "${clocks[@]}"; fail "a clock started at once hangs"; }
  wait $c
  statuses+=($?)
done
case "${statuses[*]}" in
  "0 1") winner=5 ;;
  "1 0") winner=6 ;;
  *) fail "clocks started at once exited ${statuses[*]}, expected one 0 and one 1:" \
    "$(cat "$work"/at-once-*.err)" ;;
esac
local_twin "$work/local-$winner" --rule pid --scenario reference --episodes 3 --seed $winner
cmp "$work/at-once-$winner/episodes.csv" "$work/local-$winner/episodes.csv" ||
  fail "the clock that kept the rig ran another campaign than the local rig's"
echo "ok: a second clock on a rig is refused, naming the first; the first runs on undisturbed;" \
  "of two started at once, one keeps the rig"
