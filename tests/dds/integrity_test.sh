#!/usr/bin/env bash
# One member per role, over real processes: a second dynamics and a second
# sensor on a rig are not admitted and change nothing (the campaign equals
# the local rig's bytes); a dynamics frozen past the step deadline is
# dropped (that episode a rig fault), and, resumed, readmitted at the next
# episode start: the campaign completes and its other episodes equal the
# local rig's; and a process writing under the members' names and in their
# roles (without security: any process can) changes no row, its samples are
# refused and counted by every member it wrote to, and its announcements in
# the members' names are refused by the clock.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

# 1. Two dynamics and two sensors on rig 215.
rig=215
up $rig "$work/a" dynamics sensor wind pid arbiter
up $rig "$work/a2" dynamics sensor
flags=(--rule pid --scenario reference --episodes 20 --seed 4)
"$bin/hydestoc-clock" --rig $rig "${flags[@]}" --out "$work/a/run" --log-file "$work/a/clock.log" \
  > /dev/null 2>&1 || fail "the campaign with second members exited $?"
local_twin "$work/local" "${flags[@]}"
cmp "$work/a/run/episodes.csv" "$work/local/episodes.csv" || fail "a second member mixed in"
cmp "$work/a/run/summary.json" "$work/local/summary.json" || fail "summary.json differ"
for role in dynamics sensor; do
  second=$(sed -n "s/.* \($role-[0-9]*\): a second $role on rig $rig, not admitted.*/\1/p" \
    "$work/a/clock.log")
  [ -n "$second" ] || fail "the second $role was not named"
  grep "roster v" "$work/a/clock.log" | grep -q "$second" && fail "$second was on the roster"
done
grep -q "refused" "$work"/a*/logs/dynamics.log && fail "a waiting member counted samples as bad"

# 2. A dynamics frozen for 4 s (the step deadline is 1 s: it is named late
# after the roll call, at 2 s), then resumed.
rig=216
up $rig "$work/b" dynamics sensor wind pid arbiter
flags=(--rule pid --scenario reference --episodes 4 --seed 5)
"$bin/hydestoc-clock" --rig $rig "${flags[@]}" --realtime 2 --step-deadline 1 --rejoin-timeout 8 \
  --out "$work/b/run" --log-file "$work/b/clock.log" > /dev/null 2>&1 &
clock=$!
for _ in $(seq 100); do grep -q "roster v" "$work/b/clock.log" 2> /dev/null && break; sleep 0.1; done
sleep 0.5
dynamics=$(pid_of "$work/b" dynamics)
kill -STOP "$dynamics"
sleep 4
kill -CONT "$dynamics"
wait $clock || fail "the campaign did not complete after a frozen dynamics came back (exit $?)"
grep -q "readmitted as dynamics" "$work/b/clock.log" || fail "the dynamics was not readmitted"
faults=$(grep -c ",rig_fault," "$work/b/run/episodes.csv")
[ "$faults" -eq 1 ] || fail "$faults rig faults (1 expected): $(cat "$work/b/run/episodes.csv")"
local_twin "$work/local2" "${flags[@]}"
# Every row but the faulted one equals the local rig's row of that episode.
faulted=$(awk -F, '$8 == "rig_fault" {print $1}' "$work/b/run/episodes.csv")
diff <(awk -F, -v e="$faulted" '$1 != e' "$work/b/run/episodes.csv") \
  <(awk -F, -v e="$faulted" '$1 != e' "$work/local2/episodes.csv") > /dev/null ||
  fail "the episodes after the readmission differ from the local rig's"
# 3. An impostor on rig 213: every Tick, it writes each input of every
# member under the names and roles of the roster (hydestoc-test-impostor).
# It joins a running campaign (as the issue's outsider did): one that is
# there before a member has heard its clock's first roster can be taken for
# the clock by that member, which only DDS Security prevents (docs/dds-rig.md, "DDS Security").
rig=213
up $rig "$work/c" dynamics sensor wind pid arbiter
flags=(--rule pid --scenario reference --episodes 6 --seed 6)
"$bin/hydestoc-clock" --rig $rig "${flags[@]}" --realtime 4 --out "$work/c/run" \
  --log-file "$work/c/clock.log" \
  > /dev/null 2>&1 &
clock=$!
for _ in $(seq 100); do grep -q "roster v1" "$work/c/clock.log" 2> /dev/null && break; sleep 0.1; done
sleep 0.5
"$root/build/tests/hydestoc-test-impostor" --rig $rig --log-file "$work/c/impostor.log" \
  > /dev/null 2>&1 &
echo "$! impostor" >> "$work/c/pids"
wait $clock || fail "the campaign beside an impostor exited $?"
stop_pids "$work/c/pids"
local_twin "$work/local3" "${flags[@]}"
cmp "$work/c/run/episodes.csv" "$work/local3/episodes.csv" || fail "the impostor changed rows"
cmp "$work/c/run/summary.json" "$work/local3/summary.json" || fail "summary.json differ"
# The positive control: it was there, and what it wrote reached every member.
answered=$(sed -n 's/.*impostor: answered \([0-9]*\) ticks.*/\1/p' "$work/c/impostor.log")
[ "${answered:-0}" -gt 100 ] || fail "the impostor answered ${answered:-no} ticks"
for m in dynamics sensor wind pid arbiter; do
  grep -q "refused [0-9]* input sample(s) from a participant that is not their sender" \
    "$work/c/logs/$m.log" || fail "$m did not refuse the impostor's samples"
done
grep -q "refused [0-9]* sample(s) under members' names" "$work/c/clock.log" ||
  fail "the clock did not refuse the impostor's step-done reports"
grep -q "was announced again by another participant" "$work/c/clock.log" ||
  fail "the clock did not refuse the impostor's announcements"
echo "ok: a second dynamics and sensor are not admitted and change nothing; a frozen dynamics" \
  "is readmitted and the campaign goes on; an impostor's samples are refused and change nothing"
