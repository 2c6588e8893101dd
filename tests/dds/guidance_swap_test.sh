#!/usr/bin/env bash
# A guidance process replaced live (launch/swap.sh --replace): the clock
# hands the source over at a step boundary, the old process retires, and the
# campaign completes with no step lost and no rig fault.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
rig=205
up $rig "$work/s" dynamics sensor wind pid arbiter
"$bin/hydestoc-clock" --rig $rig --controller pid --scenario reference --episodes 2 --seed 6 \
  --realtime 3 --out "$work/s/run" --log-file "$work/s/clock.log" > /dev/null 2>&1 &
clock=$!
sleep 2
old=$(pid_of "$work/s" pid)
"$root/launch/swap.sh" --rig $rig --run-dir "$work/s" --replace pid > "$work/swap.out" ||
  fail "swap.sh exited $?: $(cat "$work/swap.out")"
wait $clock || fail "the campaign failed after the swap (exit $?)"
grep -q "handed over from pid-$old to pid-" "$work/s/clock.log" || fail "no hand-over logged"
[ "$(grep -c "handed over" "$work/s/clock.log")" -eq 1 ] || fail "the source changed hands again"
new=$(grep -o "handed over from pid-$old to pid-[0-9]*" "$work/s/clock.log" | grep -o "pid-[0-9]*$")
grep "roster v" "$work/s/clock.log" | tail -n 1 | grep -q "$new" || fail "$new lost the source"
for _ in $(seq 50); do kill -0 "$old" 2>/dev/null || break; sleep 0.1; done
kill -0 "$old" 2>/dev/null && fail "the old pid process did not retire"
grep -q rig_fault "$work/s/run/episodes.csv" && fail "the swap made a rig fault"
[ "$(wc -l < "$work/s/run/episodes.csv")" -eq 3 ] || fail "episodes missing"
echo "ok: guidance swapped live, old process retired"
