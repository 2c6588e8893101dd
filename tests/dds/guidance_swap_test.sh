#!/usr/bin/env bash
# The DDPG process replaced live by one with another policy file
# (launch/swap.sh --replace): the clock hands the source over at a step
# boundary, the old process retires, and the campaign completes with no step
# lost and no rig fault.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
rig=205
policy="$root/build/tuning/hydestoc-policy"
"$policy" init --seed 3 --hidden 16,16 --out "$work/a.json" || fail "policy a"
"$policy" init --seed 4 --hidden 16,16 --out "$work/b.json" || fail "policy b"
up $rig "$work/s" dynamics sensor wind pid arbiter
"$bin/hydestoc-ddpg" --rig $rig --policy "$work/a.json" > /dev/null 2>&1 &
echo "$! ddpg" >> "$work/s/pids"
"$bin/hydestoc-clock" --rig $rig --rule hydestoc --h-switch-m 3 --scenario reference \
  --episodes 3 --seed 6 --realtime 1 --out "$work/s/run" --log-file "$work/s/logs/clock.log" \
  > /dev/null 2>&1 &
clock=$!
# Into the campaign (its first roster), however long a loaded machine takes
# to start the members, so that the swap is a hand-over mid-campaign.
for _ in $(seq 300); do grep -q "roster v" "$work/s/logs/clock.log" 2>/dev/null && break; sleep 0.1; done
grep -q "roster v" "$work/s/logs/clock.log" || fail "the campaign did not start within 30 s"
sleep 0.5
old=$(pid_of "$work/s" ddpg)
"$root/launch/swap.sh" --rig $rig --run-dir "$work/s" --replace ddpg -- --policy "$work/b.json" \
  > "$work/swap.out" || fail "swap.sh exited $?: $(cat "$work/swap.out")"
wait $clock || fail "the campaign failed after the swap (exit $?)"
grep -q "handed over from ddpg-$old to ddpg-" "$work/s/logs/clock.log" || fail "no hand-over logged"
[ "$(grep -c "handed over" "$work/s/logs/clock.log")" -eq 1 ] || fail "the source changed hands again"
new=$(grep -o "handed over from ddpg-$old to ddpg-[0-9]*" "$work/s/logs/clock.log" | grep -o "ddpg-[0-9]*$")
grep "roster v" "$work/s/logs/clock.log" | tail -n 1 | grep -q "$new" || fail "$new lost the source"
for _ in $(seq 50); do kill -0 "$old" 2>/dev/null || break; sleep 0.1; done
kill -0 "$old" 2>/dev/null && fail "the old ddpg process did not retire"
grep -q rig_fault "$work/s/run/episodes.csv" && fail "the swap made a rig fault"
grep -q "dropped guidance source" "$work/s/logs/clock.log" && fail "a step was lost in the swap"
[ "$(wc -l < "$work/s/run/episodes.csv")" -eq 4 ] || fail "episodes missing"
echo "ok: DDPG process swapped live for another policy, old process retired"
