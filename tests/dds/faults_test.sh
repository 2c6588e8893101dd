#!/usr/bin/env bash
# Faults over real processes: a killed optional member is dropped and the
# campaign completes (a frozen one too, unpaced); a killed required member
# is a rig fault and the clock exits non-zero naming it, within seconds; a
# member missing at the start is named at the start-up deadline.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

# kill_mid_campaign DIR MEMBER AFTER CLOCK_FLAGS...: a campaign of the
# reference set (seed 4, 2 s step deadline) on $rig with the members of DIR,
# in the background ($clock), its run and clock.log in DIR; MEMBER killed -9
# AFTER seconds into it.
kill_mid_campaign() {
  local dir="$1" member="$2" after="$3"; shift 3
  "$bin/hydestoc-clock" --rig "$rig" --scenario reference --seed 4 --step-deadline 2 "$@" \
    --out "$dir/run" --log-file "$dir/clock.log" > /dev/null 2>&1 &
  clock=$!
  sleep "$after"
  kill -9 "$(pid_of "$dir" "$member")"
}

# 1. kill -9 the wind (the optional member until DDPG exists) mid-episode.
rig=202
up $rig "$work/a" dynamics sensor wind pid arbiter
kill_mid_campaign "$work/a" wind 2 --rule pid --episodes 2 --realtime 3
wait $clock || fail "the campaign did not complete after losing wind (exit $?)"
grep -q "dropped optional member wind" "$work/a/clock.log" || fail "no drop logged"
[ "$(awk -F, 'NR > 1 && $8 != "rig_fault"' "$work/a/run/episodes.csv" | wc -l)" -eq 2 ] ||
  fail "expected 2 flown episodes: $(cat "$work/a/run/episodes.csv")"
grep -q rig_fault "$work/a/run/episodes.csv" && fail "losing wind made a rig fault"

# 1c. Unpaced, one Tick for 8 steps (the default): the wind frozen
# mid-campaign is named and dropped, the campaign completes, and the rows
# from then on say the wind was lost. On rig 202 again, its set gone.
stop_pids "$work/a/pids"
up $rig "$work/g" dynamics sensor wind pid arbiter
"$bin/hydestoc-clock" --rig $rig --rule pid --scenario reference --episodes 60 --seed 4 \
  --step-deadline 0.5 --out "$work/g/run" --log-file "$work/g/clock.log" > /dev/null 2>&1 &
clock=$!
for _ in $(seq 300); do grep -q "roster v" "$work/g/clock.log" 2>/dev/null && break; sleep 0.1; done
sleep 0.5
wind=$(pid_of "$work/g" wind)
kill -STOP "$wind"
wait $clock || fail "the unpaced campaign did not complete after the wind froze (exit $?)"
kill -CONT "$wind"
grep -q "dropped optional member wind" "$work/g/clock.log" || fail "the frozen wind was not dropped"
[ "$(grep -c ',rig_fault,' "$work/g/run/episodes.csv")" -eq 0 ] || fail "a frozen wind made a rig fault"
lost=$(grep -c 'gusts(lost)' "$work/g/run/episodes.csv")
(( lost >= 1 && lost < 60 )) || fail "expected the wind lost mid-campaign, $lost rows say so"

# 1b. kill -9 the DDPG process, one of two guidance sources: the arbiter
# falls back to PID, counted, and the campaign completes.
rig=210
"$root/build/tuning/hydestoc-policy" init --seed 3 --hidden 16,16 --out "$work/policy.json"
up $rig "$work/f" dynamics sensor wind pid arbiter
"$bin/hydestoc-ddpg" --rig $rig --policy "$work/policy.json" > /dev/null 2>&1 &
echo "$! ddpg" >> "$work/f/pids"
kill_mid_campaign "$work/f" ddpg 1.5 --rule ddpg --episodes 2 --realtime 1
wait $clock || fail "the campaign did not complete after losing ddpg (exit $?)"
grep -q "dropped guidance source 'ddpg'" "$work/f/clock.log" || fail "no ddpg drop logged"
[ "$(awk -F, 'NR > 1 && $18 > 0' "$work/f/run/episodes.csv" | wc -l)" -ge 1 ] ||
  fail "no fallback counted: $(cat "$work/f/run/episodes.csv")"
grep -q rig_fault "$work/f/run/episodes.csv" && fail "losing ddpg made a rig fault"

# 2. kill -9 dynamics: a rig fault, a non-zero exit naming dynamics, quickly.
rig=203
up $rig "$work/b" dynamics sensor wind pid arbiter
kill_mid_campaign "$work/b" dynamics 2 --rule pid --episodes 3 --realtime 3 --rejoin-timeout 1
killed_at=$(date +%s)
wait $clock && fail "the clock exited 0 after losing dynamics"
took=$(( $(date +%s) - killed_at ))
[ $took -le 8 ] || fail "the clock took $took s to give up"
grep -q "rig fault.*lost dynamics" "$work/b/clock.log" || fail "dynamics not named"
[ -e "$work/b/run" ] && fail "an incomplete campaign wrote the run folder"
grep -q ",rig_fault," "$work/b/run.incomplete/episodes.csv" || fail "no rig_fault row kept"

# 2b. kill -9 the sensor: the sensor is named, not the members waiting on it.
rig=207
up $rig "$work/d" dynamics sensor wind pid arbiter
kill_mid_campaign "$work/d" sensor 2 --rule pid --episodes 2 --realtime 3 --rejoin-timeout 1
wait $clock && fail "the clock exited 0 after losing the sensor"
grep -q "rig fault.*lost sensor" "$work/d/clock.log" || fail "the sensor was not named"
grep -q "dropped guidance source" "$work/d/clock.log" && fail "a healthy guidance source was blamed"

# 3. a member missing at the start.
rig=204
up $rig "$work/c" dynamics pid arbiter wind
start=$(date +%s)
"$bin/hydestoc-clock" --rig $rig --rule pid --scenario reference --episodes 1 \
  --startup-timeout 2 --out "$work/c/run" > /dev/null 2> "$work/c/clock.err" &&
  fail "the clock started without a sensor"
grep -q "missing after 2000 ms: sensor" "$work/c/clock.err" || fail "$(cat "$work/c/clock.err")"
[ -e "$work/c/run" ] && fail "a run folder was written"
[ $(( $(date +%s) - start )) -le 6 ] || fail "the start-up deadline was not kept"
# 4. a member that loaded other files is refused, by name.
rig=208
sed 's/kp: 10.0/kp: 11.0/' "$root/config/pid_gains.yaml" > "$work/gains.yaml"
up $rig "$work/e" dynamics sensor arbiter wind
"$bin/hydestoc-pid" --rig $rig --gains "$work/gains.yaml" > /dev/null 2>&1 &
echo "$! pid" >> "$work/e/pids"
"$bin/hydestoc-clock" --rig $rig --rule pid --scenario reference --episodes 1 \
  --startup-timeout 3 --out "$work/e/run" > /dev/null 2> "$work/e/clock.err" &&
  fail "the clock ran with a member on other gains"
grep -q "pid-.* loaded other vehicle, scenarios or gains files" "$work/e/clock.err" ||
  fail "the mismatched member was not named: $(cat "$work/e/clock.err")"
echo "ok: optional member dropped, dynamics and sensor named as rig faults, missing and mismatched members named"
