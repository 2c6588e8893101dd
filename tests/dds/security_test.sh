#!/usr/bin/env bash
# DDS Security over real processes: a rig launched with credentials
# (launch/credentials.sh, HYDESTOC_CREDENTIALS) runs its campaign as the
# local rig does, while from outside it
#   - a credentialed operator sees its roster (the positive control: the
#     probes look at the right rig and topic),
#   - the same probe without credentials sees nothing,
#   - an operator without credentials, and one with another role's (sensor),
#     cannot send a change,
#   - a stray dynamics without credentials joins nothing,
# and the campaign's rows are the local rig's, byte for byte. Then security
# is on by default: launch/montecarlo.sh with no HYDESTOC_CREDENTIALS issues
# the rig's own, and a probe without them sees no roster (with them, and
# with HYDESTOC_INSECURE=1 without, it does).
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
rig=214
"$root/launch/credentials.sh" --out "$work/cred" > /dev/null || fail "credentials.sh failed"
export HYDESTOC_CREDENTIALS="$work/cred"
started+=("$work/set")
"$root/launch/up.sh" pid --rig $rig --run-dir "$work/set" > /dev/null || fail "up.sh refused"
flags=(--rule pid --scenario reference --episodes 60 --seed 4)  # long enough for the probes
role_uri clock
CYCLONEDDS_URI="$uri" "$bin/hydestoc-clock" --rig $rig "${flags[@]}" --out "$work/dds" \
  --log-level warn > /dev/null 2> "$work/clock.err" &
clock=$!
echo "$clock clock" >> "$work/set/pids"  # stopped on a failure too
dynamics="dynamics-$(pid_of "$work/set" dynamics)"
plain="file://$root/config/cyclonedds-loopback.xml"
CYCLONEDDS_URI="$plain" "$bin/hydestoc-dynamics" --rig $rig > /dev/null 2>&1 &
stray=$!
echo "$stray stray-dynamics" >> "$work/set/pids"

role_uri ctl
CYCLONEDDS_URI="$uri" "$bin/hydestoc-ctl" --rig $rig --roster --wait-member "$dynamics" \
  --timeout 20 > "$work/roster.txt" 2>&1 || fail "a credentialed operator saw no roster: $(cat "$work/roster.txt")"
CYCLONEDDS_URI="$plain" "$bin/hydestoc-ctl" --rig $rig --roster --wait-member "$dynamics" \
  --timeout 3 > "$work/rogue-roster.txt" 2>&1 && fail "a participant without credentials read the roster"
grep -q "$dynamics" "$work/rogue-roster.txt" && fail "a participant without credentials saw $dynamics"
for uri in "$plain" "file://$work/cred/sensor.xml"; do
  CYCLONEDDS_URI="$uri" "$bin/hydestoc-ctl" --rig $rig --change tvc=off --from-episode 50 \
    --timeout 3 > "$work/rogue-change.txt" 2>&1 && fail "$uri: a change went through: $(cat "$work/rogue-change.txt")"
done

wait $clock || fail "the secured campaign exited $?: $(cat "$work/clock.err")"
local_twin "$work/local" "${flags[@]}"
cmp "$work/dds/episodes.csv" "$work/local/episodes.csv" || fail "the secured campaign differs from the local rig"

unset HYDESTOC_CREDENTIALS
# probe_roster RIG URI RUN_DIR: succeeds if a participant with URI sees
# RIG's dynamics (of RUN_DIR/pids) on its clock's roster.
probe_roster() {
  local member
  for _ in $(seq 50); do
    member=$(awk '$2 == "dynamics" {print "dynamics-" $1}' "$3/pids" 2> /dev/null)
    [ -n "$member" ] && break
    sleep 0.2
  done
  CYCLONEDDS_URI="$2" "$bin/hydestoc-ctl" --rig "$1" --roster --wait-member "$member" \
    --timeout 15 > /dev/null 2>&1
}
short=(--rule pid --scenario reference --episodes 2 --seed 4 --realtime 2)
# Long enough (about 18 s) for a probe's secured handshake on a loaded machine.
secured=(--rule pid --scenario reference --episodes 4 --seed 4 --realtime 2)
TMPDIR="$work" "$root/launch/montecarlo.sh" pid --rig 219 "${secured[@]}" --out "$work/default" \
  --log-level warn > /dev/null 2>&1 &
campaign=$!
for _ in $(seq 50); do
  cred=$(ls -d "$work"/hydestoc-rig219-*/credentials 2> /dev/null || true)
  [ -n "$cred" ] && [ -f "$cred/ctl.xml" ] && break
  sleep 0.2
done
[ -f "$cred/ctl.xml" ] || fail "montecarlo.sh issued no credentials of its own"
probe_roster 219 "file://$cred/ctl.xml" "$(dirname "$cred")" ||
  fail "the default rig's own credentials saw no roster"
probe_roster 219 "$plain" "$(dirname "$cred")" &&
  fail "a default (secured) rig showed its roster without credentials"
wait $campaign || fail "the default secured campaign exited $?"
HYDESTOC_INSECURE=1 TMPDIR="$work" "$root/launch/montecarlo.sh" pid --rig 220 "${short[@]}" \
  --out "$work/insecure" --log-level warn > /dev/null 2>&1 &
campaign=$!
for _ in $(seq 50); do
  open_dir=$(ls -d "$work"/hydestoc-rig220-* 2> /dev/null || true)
  [ -n "$open_dir" ] && break
  sleep 0.2
done
probe_roster 220 "$plain" "$open_dir" || fail "HYDESTOC_INSECURE=1: a plain probe saw no roster"
[ -e "$open_dir/credentials" ] && fail "HYDESTOC_INSECURE=1 issued credentials"
wait $campaign || fail "the insecure campaign exited $?"
echo "ok: secured rig; no roster, no change and no member from outside its credentials;" \
  "security on by default, off with HYDESTOC_INSECURE=1"
