#!/usr/bin/env bash
# hydestoc-merge: a campaign flown in three parts (out of order, with
# trajectories) merges into the bytes of one run of all its episodes
# (episodes.csv, summary.json, summary.txt; campaign.json but its command);
# parts with a gap, an overlap or another configuration are refused (exit 2,
# naming what differs) and nothing is written. Paced parts' timing.json
# merge into one account, each member's execution times too; an older
# clock's (without them) merges with its like only.
#   merge_test.sh BUILD_DIR
set -uo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
mc="$1/components/hydestoc-mc"
merge="$1/components/hydestoc-merge"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
flags=(--rule hydestoc --policy "$root/config/policies/ddpg-reference.json"
  --scenario wind50 --seed 5 --log-level warn)
"$mc" "${flags[@]}" --episodes 40 --trajectories 3,25 --out "$work/whole" > /dev/null || fail "whole"
part() {  # part NAME FIRST COUNT [FLAGS...]
  local name="$1" first="$2" count="$3"; shift 3
  local traj=(); for t in 3 25; do
    [ "$t" -ge "$first" ] && [ "$t" -lt $((first + count)) ] && traj+=(--trajectories "$t")
  done
  "$mc" "${flags[@]}" "$@" --first-episode "$first" --episodes "$count" ${traj[@]+"${traj[@]}"} \
    --out "$work/$name" > /dev/null || fail "part $name"
}
part a 0 13; part b 13 20; part c 33 7
"$merge" --out "$work/merged" "$work/c" "$work/a" "$work/b" --log-level warn || fail "merge exited $?"
for f in episodes.csv summary.json summary.txt trajectories/episode_000003.csv \
         trajectories/episode_000025.csv; do
  cmp "$work/whole/$f" "$work/merged/$f" || fail "$f differs from one run's"
done
diff <(grep -v '"command"' "$work/whole/campaign.json") \
  <(grep -v '"command"' "$work/merged/campaign.json") > /dev/null || fail "campaign.json differs"

refused() {  # refused WHAT EXPECTED PART...
  local what="$1" expected="$2"; shift 2
  "$merge" --out "$work/bad" "$@" > "$work/out" 2>&1
  local status=$?
  [ $status -eq 2 ] || fail "$what: exit $status, expected 2: $(cat "$work/out")"
  grep -q "$expected" "$work/out" || fail "$what: the refusal does not say '$expected': $(cat "$work/out")"
  [ -e "$work/bad" ] && fail "$what: a folder was written"
  return 0
}
refused "a gap" "episodes are missing between them" "$work/a" "$work/c"
part overlap 10 5
refused "an overlap" "the parts overlap" "$work/a" "$work/overlap"
part other 13 20 --tvc off
refused "another configuration" "'tvc' differs" "$work/a" "$work/other"
refused "no run folder" "nothing/campaign.json: cannot open the file" "$work/a" "$work/nothing"

# timing.json (a paced clock's), written here for the three parts.
for p in a b c; do cp -r "$work/$p" "$work/${p}t"; done
timing() {  # timing WITH_EXECUTION(0|1) PART...
  python3 - "$work" "$@" <<'PY'
import json, sys, pathlib
work, with_execution = pathlib.Path(sys.argv[1]), sys.argv[2] == "1"
def hist(n, us):
    return {"n": n, "p50_us": us + 10, "p99_us": us + 10, "p999_us": us + 10, "max_us": us,
            "bins": [[us, n]]}
for name in sys.argv[3:]:
    steps = {"at": 1300, "bt": 2000, "ct": 700}[name]
    t = {"realtime_factor": 1.0, "policy": "wait", "budget_us": 4000.0, "steps": steps,
         "overruns": 1, "release_jitter": hist(steps, 50), "completion_latency": hist(steps, 1000)}
    if with_execution:
        t["execution"] = {"clock": hist(steps, 20), "sensor": hist(steps, 30 + steps // 100)}
    (work / name / "timing.json").write_text(json.dumps(t))
PY
}
timing 1 at bt ct
"$merge" --out "$work/timed" "$work/at" "$work/bt" "$work/ct" --log-level warn || fail "timed merge exited $?"
python3 - "$work/timed/timing.json" <<'PY' || fail "the merged timing.json is not the parts' sum"
import json, sys
t = json.load(open(sys.argv[1]))
assert t["steps"] == 4000 and t["overruns"] == 3, t
ex = t["execution"]
assert list(ex) == ["clock", "sensor"] and ex["clock"]["n"] == ex["sensor"]["n"] == 4000, ex
assert ex["sensor"]["max_us"] == 50, ex["sensor"]  # the parts' 37, 43 and 50 us
assert ex["sensor"]["bins"] == [[30.0, 700], [40.0, 1300], [50.0, 2000]], ex["sensor"]
PY
timing 0 bt
refused "an older clock's timing.json beside a newer one's" "and $work/bt/timing.json has not" \
  "$work/at" "$work/bt" "$work/ct"
timing 0 at ct
"$merge" --out "$work/old-timed" "$work/at" "$work/bt" "$work/ct" --log-level warn ||
  fail "older clocks' timing.json do not merge (exit $?)"
echo "ok: three parts merge into one run's bytes; gaps, overlaps and other configurations are refused; timing.json and its execution times merge"
