#!/usr/bin/env bash
# hydestoc-merge: a campaign flown in three parts (out of order, with
# trajectories) merges into the bytes of one run of all its episodes
# (episodes.csv, summary.json, summary.txt; campaign.json but its command);
# parts with a gap, an overlap or another configuration are refused (exit 2,
# naming what differs) and nothing is written.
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
echo "ok: three parts merge into one run's bytes; gaps, overlaps and other configurations are refused"
