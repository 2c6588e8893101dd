#!/usr/bin/env bash
# Real time: a paced campaign with every member and the clock in --rt
# (SCHED_FIFO, every thread, Cyclone's included) writes timing.json (each
# step's release jitter and completion latency, overruns of --budget), and
# under the wait policy the same episodes.csv and summary.json as the local
# rig; each member's and the clock's own execution time of every step is
# in timing.json (a histogram each) and step_timing.csv (a column each).
# Refused by name, exit 2, with nothing left running: a budget longer
# than the slot, not positive, without a unit or unpaced; a priority out of
# the system's range; --rt where the system refuses it (an unprivileged
# user, whose RLIMIT_RTPRIO is 0).
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
rig=223
clock="$bin/hydestoc-clock"
refused() {  # refused "fragment" COMMAND...
  local fragment="$1"; shift
  out=$("$@" 2>&1); local status=$?
  [ $status -eq 2 ] || fail "exit $status, not 2: $* ($out)"
  grep -qF -- "$fragment" <<< "$out" || fail "the refusal lacks '$fragment': $out"
}
pace=(--rig $rig --rule pid --episodes 1 --out "$work/refused")
refused "--budget: 20000 us is longer than the step's slot, 16666 us at 1x" \
  "$clock" "${pace[@]}" --realtime 1 --budget 20ms --startup-timeout 1
refused "--budget/--step-timing: a budget is a paced campaign's" "$clock" "${pace[@]}" --budget 4ms
refused "--budget: expected a positive duration" "$clock" "${pace[@]}" --realtime 1 --budget 0ms
refused "--budget: expected a number and its unit (us, ms or s)" "$clock" "${pace[@]}" --realtime 1 --budget 4
refused "--rt-priority: expected a SCHED_FIFO priority in [1, 99], got 100" \
  "$bin/hydestoc-sensor" --rig $rig --rt --rt-priority 100
refused "--rt: the system refused SCHED_FIFO at priority 80 (Operation not permitted; RLIMIT_RTPRIO is 0)" \
  setpriv --reuid=nobody --regid=nogroup --clear-groups "$bin/hydestoc-sensor" --rig $rig --rt
refused "--rt: the system refused SCHED_FIFO at priority 82" \
  setpriv --reuid=nobody --regid=nogroup --clear-groups "$clock" "${pace[@]}" --realtime 1 --rt
[ ! -e "$work/refused" ] || fail "a refused campaign wrote its folder"
pgrep -f -- "--rig $rig " > /dev/null && fail "a refused process is still running"

member_flags=(--rt)
up $rig "$work/rt" dynamics sensor wind pid arbiter
flags=(--rule pid --scenario reference --episodes 2 --seed 9)
"$clock" --rig $rig "${flags[@]}" --realtime 4 --budget 4ms --step-timing --rt \
  --out "$work/rt/run" --log-file "$work/rt/logs/clock.log" > /dev/null 2>&1 &
clock_pid=$!
for _ in $(seq 300); do grep -q "roster v" "$work/rt/logs/clock.log" 2>/dev/null && break; sleep 0.1; done
# Every thread of every member, and of the clock: SCHED_FIFO (policy 1).
for pid in $(awk '{print $1}' "$work/rt/pids") $clock_pid; do
  for task in /proc/$pid/task/*; do
    grep -q '^policy *: *1$' "$task/sched" ||
      fail "thread $(basename "$task") of $(tr '\0' ' ' < /proc/$pid/cmdline) is not SCHED_FIFO"
  done
done
wait $clock_pid || fail "the real-time campaign failed (exit $?)"
local_twin "$work/local" "${flags[@]}"
for f in episodes.csv summary.json; do
  cmp "$work/rt/run/$f" "$work/local/$f" || fail "$f differs from the local rig's"
done
steps=$(awk -F, 'NR > 1 {n += $17} END {print n}' "$work/rt/run/episodes.csv")
python3 - "$work/rt/run/timing.json" "$steps" <<'PY' || fail "timing.json does not account for every step"
import json, sys
t = json.load(open(sys.argv[1]))
steps = int(sys.argv[2])
assert t["budget_us"] == 4000 and t["policy"] == "wait", t
assert t["steps"] == steps == t["release_jitter"]["n"] == t["completion_latency"]["n"], (t["steps"], steps)
assert 0 <= t["overruns"] <= steps
# Every member of the set did every step, and the clock waited for their last batches.
ex = t["execution"]
labels = ["arbiter", "clock", "dynamics", "guidance:pid", "sensor", "wind"]
assert list(ex) == labels, list(ex)
for label in labels:
    h = ex[label]
    assert h["n"] == steps, (label, h["n"], steps)
    assert 0 < h["p50_us"] <= h["p99_us"] <= h["p999_us"] and h["max_us"] > 0, (label, h)
PY
python3 - "$work/rt/run/step_timing.csv" "$steps" <<'PY' || fail "step_timing.csv lacks steps or times"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert len(rows) == int(sys.argv[2]), len(rows)
columns = ["exec_arbiter_us", "exec_clock_us", "exec_dynamics_us", "exec_guidance_pid_us",
           "exec_sensor_us", "exec_wind_us"]
assert list(rows[0])[5:] == columns, list(rows[0])
for r in rows:
    assert all(float(r[c]) > 0 for c in columns), r
PY
grep -q "real time: $steps steps paced.*; execution p99.9 [a-z:]* [0-9]* us, max [a-z:]* [0-9]* us$" \
  "$work/rt/logs/clock.log" || fail "the clock's log lacks the account"
echo "ok: --rt on every thread, $steps steps and each member's execution times accounted for, the local rig's bytes"
