#!/usr/bin/env bash
# launch/montecarlo.sh --rigs K: a campaign split over two rigs side by side
# merges into the local rig's bytes (episodes.csv, summary.json,
# summary.txt); with one rig's dynamics killed (kill -9) mid-campaign, that
# rig's episodes are flown again on another, the merged files are still the
# local rig's bytes, and DIR/rigs.txt says what happened; nothing is left
# running. Without security, to keep it short (security_test.sh covers a
# secured montecarlo.sh).
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
export HYDESTOC_INSECURE=1 TMPDIR="$work"  # the rigs' log folders go with the test's
flags=(--rule pid --scenario reference --seed 8)

"$root/launch/montecarlo.sh" pid --rigs 2 "${flags[@]}" --episodes 10 --out "$work/two" \
  > /dev/null 2> "$work/two.err" || fail "--rigs 2 exited $?: $(tail -5 "$work/two.err")"
local_twin "$work/local" "${flags[@]}" --episodes 10
for f in episodes.csv summary.json summary.txt; do
  cmp "$work/two/$f" "$work/local/$f" || fail "--rigs 2: $f differs from the local rig's"
done
[ "$(grep -c "^  part [01]: .*rig [0-9]*, 1 try" "$work/two/rigs.txt")" -eq 2 ] ||
  fail "rigs.txt: $(cat "$work/two/rigs.txt")"
[ "$(grep -c "montecarlo: episodes: .*/10 over 2 rigs" "$work/two.err")" -ge 1 ] ||
  fail "no progress line for both rigs"

# Part 0's dynamics killed after its first episode (paced, so that there is time).
"$root/launch/montecarlo.sh" pid --rigs 2 "${flags[@]}" --episodes 8 --realtime 4 \
  --rejoin-timeout 1 --out "$work/lost" > /dev/null 2> "$work/lost.err" &
campaign=$!
killed=""
for _ in $(seq 300); do
  log=$(ls "$work"/lost.parts-*/part-0.log 2> /dev/null | head -n 1)
  if [ -n "$log" ] && grep -q "episodes: [1-9]" "$log"; then
    rig=$(sed -n 's/.*rig \([0-9]*\): waiting up to.*/\1/p' "$log" | head -n 1)
    pkill -KILL -f "hydestoc-dynamics --rig $rig " && killed=$rig
    break
  fi
  sleep 0.1
done
[ -n "$killed" ] || { kill $campaign; wait $campaign; fail "found no part-0 dynamics to kill"; }
wait $campaign || fail "--rigs 2 with a lost rig exited $?: $(tail -5 "$work/lost.err")"
local_twin "$work/local8" "${flags[@]}" --episodes 8
for f in episodes.csv summary.json summary.txt; do
  cmp "$work/lost/$f" "$work/local8/$f" || fail "after a lost rig: $f differs from the local rig's"
done
grep -q "episodes 0..3: its rig was lost .*flown again on another rig" "$work/lost/rigs.txt" ||
  fail "rigs.txt does not say the rig was lost: $(cat "$work/lost/rigs.txt")"
grep -q "part 0: episodes 0..3 (rig [0-9]*, 2 tries)" "$work/lost/rigs.txt" ||
  fail "rigs.txt: $(cat "$work/lost/rigs.txt")"
ls -d "$work"/*.parts-* > /dev/null 2>&1 && fail "the parts' folders were left"
pgrep -f "hydestoc-[a-z]* --rig $killed " > /dev/null && fail "rig $killed's set was left running"
echo "ok: --rigs 2 gives the local rig's bytes, also after losing a rig"
