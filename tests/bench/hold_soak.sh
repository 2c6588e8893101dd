#!/usr/bin/env bash
# A soak at real time under the overrun policy hold: the tuned HYDESTOC set
# over DDS paced at 1x, the clock and every member in --rt, stress-ng
# loading every core, for --minutes; every --every seconds the DDPG process
# is frozen (SIGSTOP) for --freeze seconds. Then it checks that the vehicle
# flew on (no rig fault), that the freezes' drops are recorded (DDPG's rows
# in drops.csv: at least half the steps frozen, since a freeze can fall on
# an episode's start, which waits), that no step's chain overran --budget
# (the dynamics stepped on time), and that the local rig flying the same
# campaign with --drops gives the same episodes.csv and summary.json. Everything it
# starts is stopped. Each overrun is listed (step_timing.csv is kept).
#   tests/bench/hold_soak.sh [--minutes 10] [--freeze 2] [--every 60] [--budget 4ms] [--out DIR]
# Exit 0: all held; 1: a check failed (named); 2: bad arguments.
set -euo pipefail
source "$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)/launch/common.sh"
usage_on_help "$@"
minutes=10; freeze=2; every=60; budget=4ms; out="$root/runs/hold-soak-$(date +%Y%m%d-%H%M%S)"
value_flags --minutes=minutes --freeze=freeze --every=every --budget=budget --out=out -- "$@"
no_rest
for v in minutes freeze every; do
  [[ "${!v}" =~ ^[1-9][0-9]*$ ]] || die "--$v: expected a positive whole number, got '${!v}'"
done
[ "$freeze" -lt "$every" ] || die "--freeze: expected fewer seconds than --every ($every), got $freeze"
command -v stress-ng > /dev/null || die "stress-ng is missing: launch/deps.sh installs it"
[ ! -e "$out" ] || die "--out: $out exists"
mkdir -p "$out"
policy="$root/config/policies/ddpg-reference.json"
# A reference episode is 300 to 350 steps of 1/60 s: about 5.5 s at 1x.
episodes=$(( minutes * 60 * 10 / 55 ))
flags=(--rule hydestoc --h-switch-m 8 --policy "$policy" "${tuned_switches[@]}" --gains "$tuned_gains"
       --scenario reference --episodes "$episodes" --seed 1)
pick_rig
dir="$out/set"
stress=""; clock=""; ddpg=""
cleanup() {
  [ -n "$ddpg" ] && kill -CONT "$ddpg" 2> /dev/null
  [ -n "$clock" ] && kill "$clock" 2> /dev/null
  [ -n "$stress" ] && kill "$stress" 2> /dev/null
  "$root/launch/down.sh" --run-dir "$dir" > /dev/null 2>&1 || true
  forget_rig_credentials "$dir"
  release_rig
  wait 2> /dev/null || true
}
trap cleanup EXIT
secure_rig "$dir"
"$root/launch/up.sh" hydestoc --rig "$rig" --run-dir "$dir" --policy "$policy" -- --rt \
  --gains "$tuned_gains" > /dev/null
ddpg=$(awk '$2 == "ddpg" {p = $1} END {print p}' "$dir/pids")
[ -n "$ddpg" ] || die "the set has no ddpg process ($dir/pids)"
stress-ng --cpu "$(nproc)" --timeout 0 > /dev/null 2>&1 &
stress=$!
role_uri clock
CYCLONEDDS_URI="$uri" "$bin/hydestoc-clock" --rig "$rig" "${flags[@]}" --realtime 1 \
  --budget "$budget" --overrun hold --rt --step-timing --out "$out/run" \
  --log-file "$dir/logs/clock.log" \
  > "$out/clock.txt" 2>&1 &
clock=$!
freezes=0
while kill -0 "$clock" 2> /dev/null; do
  sleep "$((every - freeze))"
  kill -0 "$clock" 2> /dev/null || break
  kill -STOP "$ddpg"; sleep "$freeze"; kill -CONT "$ddpg"
  freezes=$((freezes + 1))
  echo "freeze $freezes: ddpg stopped for $freeze s" >&2
done
status=0; wait "$clock" || status=$?
clock=""
kill "$stress"; wait "$stress" 2> /dev/null || true; stress=""
[ "$status" -eq 0 ] || { tail -5 "$out/clock.txt" >&2; echo "FAIL: the clock exited $status" >&2; exit 1; }

run="$out/run"
"$bin/hydestoc-mc" --log-level warn "${flags[@]}" --drops "$run/drops.csv" --out "$out/replay" > /dev/null
python3 - "$run" "$out/replay" "$dir/logs/arbiter.log" "$freezes" "$freeze" <<'PY' | tee "$out/figures.txt"
import csv, json, sys, pathlib
run, replay, log, freezes = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2]), sys.argv[3], int(sys.argv[4])
frozen_steps = freezes * int(sys.argv[5]) * 60
t = json.load(open(run / "timing.json"))
rows = list(csv.DictReader(open(run / "episodes.csv")))
drops = list(csv.DictReader(open(run / "drops.csv")))
holds = sum(1 for line in open(log) if "is late: held" in line)
faults = sum(1 for r in rows if r["outcome"] == "rig_fault")
same = all((run / f).read_bytes() == (replay / f).read_bytes() for f in ("episodes.csv", "summary.json"))
lat = t["completion_latency"]
print(f"{len(rows)} episodes, {t['steps']} steps at 1x, budget {t['budget_us']} us, {freezes} freezes")
ddpg = sum(1 for d in drops if d["source"] == "ddpg")
print(f"drops: {len(drops)}, DDPG's {ddpg} of {frozen_steps} steps frozen (sources: {sorted({d['source'] for d in drops})}); holds begun in the arbiter's log: {holds}")
print(f"completion latency p50 {lat['p50_us']:.0f} us, p99.9 {lat['p999_us']:.0f} us, max {lat['max_us']:.0f} us; overruns {t['overruns']}")
print(f"rig faults: {faults}; landed: {sum(1 for r in rows if r['outcome'] == 'landed')}")
for r in csv.DictReader(open(run / "step_timing.csv")):
    if r["overrun"] == "1":
        took = ", ".join(f"{c[5:-3]} {float(v):.0f}" for c, v in r.items()
                         if c.startswith("exec_") and v)
        print(f"overrun: episode {r['episode']} step {r['step']}: release jitter "
              f"{float(r['release_jitter_us']):.0f} us, completion latency "
              f"{float(r['completion_latency_us']):.0f} us; took (us): {took}")
print(f"replay of the drops on the local rig: {'the same bytes' if same else 'DIFFERENT'}")
ok = faults == 0 and t["overruns"] == 0 and same and 2 * ddpg >= frozen_steps and holds > 0
print("all held" if ok else "FAIL: a check did not hold")
sys.exit(0 if ok else 1)
PY
