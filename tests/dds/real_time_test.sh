#!/usr/bin/env bash
# Real time: a paced campaign with every member and the clock in --rt
# (SCHED_FIFO, every thread; Cyclone's own at the priorities its
# configuration gives them, which inheritance alone would not: the receive
# thread above its process's, discovery's delivery and the garbage
# collector below, clamped to [1, 99]; without --rt, SCHED_OTHER) writes
# timing.json (each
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
refused "--budget/--step-timing/--overrun hold: a budget is a paced campaign's" "$clock" "${pace[@]}" --budget 4ms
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

# threads PID: "comm policy priority" per thread, from /proc/PID/task/*:
# the sched file's policy (0 SCHED_OTHER, 1 SCHED_FIFO) and, under
# SCHED_FIFO, the SCHED_FIFO priority (99 - its prio field).
threads() {
  local task comm
  for task in /proc/$1/task/*; do
    comm=$(cat "$task/comm" 2> /dev/null) || continue
    awk -v comm="$comm" '/^policy/ {p = $3} /^prio/ {q = $3}
      END {if (p != "") print comm, p, (p == 1 ? 99 - q : "-")}' "$task/sched" 2> /dev/null
  done
}
cyclone_names="recv tev dq.user dq.builtins gc"
# cyclone_up PID: waits until Cyclone's threads of PID have all started.
cyclone_up() {
  local name
  for _ in $(seq 100); do
    local now
    now=$(threads "$1")
    for name in $cyclone_names; do grep -q "^$name " <<< "$now" || { sleep 0.1; continue 2; }; done
    return 0
  done
  fail "$1 lacks one of Cyclone's threads ($cyclone_names): $(threads "$1" | tr '\n' ';')"
}
# expect_cyclone PID P: Cyclone's threads of PID, a process at SCHED_FIFO
# priority P, run SCHED_FIFO at the priorities the --rt configuration gives
# (components/bus/cyclone_threads.cpp), and every socket on the one recv.
expect_cyclone() {
  local pid="$1" p="$2" now pair name want got
  cyclone_up "$pid"
  now=$(threads "$pid")
  for pair in recv:1 tev:0 dq.user:0 dq.builtins:-1 gc:-2; do
    name=${pair%%:*} want=$((p + ${pair#*:}))
    [ $want -lt 1 ] && want=1
    [ $want -gt 99 ] && want=99
    got=$(awk -v n="$name" '$1 == n {print $2, $3}' <<< "$now")
    [ "$got" = "1 $want" ] || fail "$name of pid $pid at $p: policy and priority '$got', not '1 $want'"
  done
  if grep -qE '^recv(UC|MC) ' <<< "$now"; then fail "pid $pid has a second receive thread: $now"; fi
}
# Lone sensors first (no clock: they only wait): without --rt every thread
# is SCHED_OTHER; with --rt at the range's ends, the priorities clamped.
mkdir -p "$work/lone"
"$bin/hydestoc-sensor" --rig $rig --log-file "$work/lone/plain.log" > /dev/null 2>&1 &
plain=$!
"$bin/hydestoc-sensor" --rig $rig --rt --rt-priority 1 --log-file "$work/lone/low.log" > /dev/null 2>&1 &
low=$!
"$bin/hydestoc-sensor" --rig $rig --rt --rt-priority 99 --log-file "$work/lone/high.log" > /dev/null 2>&1 &
high=$!
cyclone_up $plain
threads $plain | awk '$2 != 0 {bad = 1} END {exit bad}' ||
  fail "without --rt, a thread is not SCHED_OTHER: $(threads $plain | tr '\n' ';')"
expect_cyclone $low 1
expect_cyclone $high 99
kill -TERM $plain $low $high
wait $plain $low $high

member_flags=(--rt)
up $rig "$work/rt" dynamics sensor wind pid arbiter
flags=(--rule pid --scenario reference --episodes 2 --seed 9)
"$clock" --rig $rig "${flags[@]}" --realtime 4 --budget 4ms --step-timing --rt \
  --out "$work/rt/run" --log-file "$work/rt/logs/clock.log" > /dev/null 2>&1 &
clock_pid=$!
for _ in $(seq 300); do grep -q "roster v" "$work/rt/logs/clock.log" 2>/dev/null && break; sleep 0.1; done
expect_cyclone $clock_pid 82  # first: it stops with the campaign
# Every thread of every member, and of the clock: SCHED_FIFO (policy 1).
for pid in $(awk '{print $1}' "$work/rt/pids") $clock_pid; do
  for task in /proc/$pid/task/*; do
    grep -q '^policy *: *1$' "$task/sched" ||
      fail "thread $(basename "$task") of $(tr '\0' ' ' < /proc/$pid/cmdline) is not SCHED_FIFO"
  done
done
for pid in $(awk '{print $1}' "$work/rt/pids"); do expect_cyclone $pid 80; done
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
echo "ok: --rt on every thread, Cyclone's at their own priorities, $steps steps and each member's execution times accounted for, the local rig's bytes"
