#!/usr/bin/env bash
# Run folders and commands from before the guidance selection had one name
# still read: two parts written by e26f77f's hydestoc-mc (fixtures/e26f77f,
# `--controller hydestoc --h-switch 8 --switch-at 40:mode=pid+h_switch=5`)
# merge into the bytes today's tools write for the same campaign; the old
# flags fly the same bytes as the new; hydestoc-compare and launch/report.sh
# read the old folders; an option given under both spellings is refused.
#   old_spellings_test.sh BUILD_DIR
set -uo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
bin="$1/components"
old="$root/tests/campaign/fixtures/e26f77f"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
policy="$root/config/policies/ddpg-reference.json"

today=(--rule hydestoc --policy "$policy" --h-switch-m 8 --switch-at 40:rule=pid+h_switch_m=5
  --seed 5 --log-level warn)
"$bin/hydestoc-mc" "${today[@]}" --episodes 4 --out "$work/today" > /dev/null || fail "today's run"
head -n 1 "$work/today/episodes.csv" | grep -q '^episode,seed,scenario,rule,h_switch_m,' ||
  fail "episodes.csv's header lacks the rule column"
grep -q ',40:rule=pid+h_switch_m=5$' "$work/today/episodes.csv" || fail "changes not in today's spelling"

"$bin/hydestoc-merge" --out "$work/merged" "$old/part1" "$old/part0" --log-level warn ||
  fail "merging the old parts exited $?"
for f in episodes.csv summary.json summary.txt; do
  cmp "$work/today/$f" "$work/merged/$f" || fail "the old parts' merged $f differs from today's run"
done
grep -q '"rule": "hydestoc"' "$work/merged/campaign.json" || fail "merged campaign.json lacks rule"
grep -q '"40:rule=pid+h_switch_m=5"' "$work/merged/campaign.json" ||
  fail "merged campaign.json's switch_at is not respelled"

# The old flags, and the old live-change keys, fly the same bytes.
"$bin/hydestoc-mc" --controller hydestoc --policy "$policy" --h-switch 8 \
  --switch-at 40:mode=pid+h_switch=5 --seed 5 --log-level warn --episodes 4 --out "$work/old_flags" \
  > /dev/null || fail "the old flags are refused"
cmp "$work/today/episodes.csv" "$work/old_flags/episodes.csv" || fail "the old flags fly otherwise"

out=$("$bin/hydestoc-mc" --rule pid --controller pid --episodes 1 --out "$work/both" 2>&1)
[ $? -eq 2 ] || fail "--rule with --controller was not refused with exit 2: $out"
grep -q -- "--rule.*excludes.*--controller\|--controller.*excludes.*--rule" <<< "$out" ||
  fail "the refusal does not name both flags: $out"
[ ! -e "$work/both" ] || fail "a refused run wrote its folder"

"$bin/hydestoc-mc" "${today[@]}" --episodes 2 --out "$work/today2" > /dev/null || fail "today's 2"
"$bin/hydestoc-compare" --paired "$old/part0" "$work/today2" --log-level warn > "$work/compare.txt" ||
  fail "hydestoc-compare refused an old folder"
grep -q "paired" "$work/compare.txt" || fail "no paired comparison: $(cat "$work/compare.txt")"
"$root/launch/report.sh" "$old/part0" "$work/today" --out "$work/report" > /dev/null 2>&1 ||
  fail "launch/report.sh refused an old folder"
grep -q "<td>part0</td><td>hydestoc</td>" "$work/report/index.html" ||
  fail "the report does not show the old folder's rule"
echo "old spellings read: merge, flags, changes, compare, report"
