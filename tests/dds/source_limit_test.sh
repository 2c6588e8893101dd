#!/usr/bin/env bash
# A Tick lists at most kMaxSources (4) guidance sources: with five guidance
# processes on a rig, the clock admits four and refuses the fifth by name
# (never dropping one in silence), keeping a slot for the source the
# campaign flies, and the campaign completes.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
rig=221
up $rig "$work/s" dynamics sensor wind pid arbiter
for source in extra1 extra2 extra3 extra4; do
  "$bin/hydestoc-pid" --rig $rig --source "$source" --log-file "$work/s/logs/$source.log" \
    > /dev/null 2>&1 &
  echo "$! $source" >> "$work/s/pids"
done
# Every source announced before the clock starts, so all five meet one
# admission at the campaign's start.
sleep 2
"$bin/hydestoc-clock" --rig $rig --rule pid --scenario reference --episodes 2 --seed 3 \
  --out "$work/s/run" --log-file "$work/s/logs/clock.log" > /dev/null 2>&1 ||
  fail "the campaign failed (exit $?)"
refusals=$(grep -c "not admitted: a Tick carries at most 4 guidance sources" "$work/s/logs/clock.log")
[ "$refusals" -eq 1 ] || fail "expected one source refused by name, got $refusals"
grep "not admitted: a Tick carries at most 4" "$work/s/logs/clock.log" | grep -q "guidance source 'extra" ||
  fail "the refusal does not name the source"
roster=$(grep "roster v" "$work/s/logs/clock.log" | tail -n 1)
grep -q "pid-" <<< "$roster" || fail "the campaign's own source lost its slot: $roster"
[ "$(grep -o "extra[0-9]-" <<< "$roster" | wc -l)" -eq 3 ] || fail "not four sources: $roster"
[ "$(wc -l < "$work/s/run/episodes.csv")" -eq 3 ] || fail "episodes missing"
grep -q rig_fault "$work/s/run/episodes.csv" && fail "a rig fault"
echo "ok: a fifth guidance source is refused by name; the campaign completes"
