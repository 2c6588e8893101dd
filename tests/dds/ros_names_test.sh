#!/usr/bin/env bash
# Under HYDESTOC_ROS_NAMES=1 a rig goes by ROS 2's names: a Fast DDS reader
# (rmw_fastrtps's library, standing in for a ROS 2 node) that asks for
# rt/hydestoc/vehicle_state of the keyless type
# hydestoc::msg::dds_::VehicleState_ receives the campaign's states, byte
# for byte as recorded, the last one included; the campaign equals the
# local rig's;
# a reader by the plain names hears nothing; a rig id beyond ROS's domains
# is refused.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
export HYDESTOC_ROS_NAMES=1
rig=9  # the tests' ROS 2 domain: montecarlo.sh picks 0..8 under ROS names
reader="$root/build/tests/hydestoc-test-fastdds-reader"
[ -x "$reader" ] || fail "no $reader (launch/deps.sh installs libfastrtps-dev)"
mkdir -p "$work/fast" "$work/plain"
"$reader" $rig rt/hydestoc/vehicle_state hydestoc::msg::dds_::VehicleState_ \
  "$work/fast/samples" "$work/fast/matched" > "$work/fast/log" 2>&1 &
echo "$! fastdds" > "$work/fast/pids"; started+=("$work/fast")
"$reader" $rig hydestoc_vehicle_state hydestoc::msg::VehicleState \
  "$work/plain/samples" "$work/plain/matched" > "$work/plain/log" 2>&1 &
echo "$! fastdds-plain" > "$work/plain/pids"; started+=("$work/plain")
up $rig "$work/set" dynamics sensor wind pid arbiter
mkdir -p "$work/rec"
"$bin/hydestoc-record" --rig $rig --out "$work/bag" --ready-file "$work/rec/ready" \
  --log-file "$work/rec/record.log" &
echo "$! record" > "$work/rec/pids"; started+=("$work/rec")
for _ in $(seq 150); do
  [ -f "$work/fast/matched" ] && [ -f "$work/rec/ready" ] && break
  sleep 0.1
done
[ -f "$work/fast/matched" ] || fail "the Fast DDS reader matched no writer of rt/hydestoc/vehicle_state"
[ -f "$work/rec/ready" ] || fail "hydestoc-record did not start"
flags=(--rule pid --scenario reference --episodes 2 --seed 25)
"$bin/hydestoc-clock" --rig $rig "${flags[@]}" --out "$work/dds" --log-file "$work/clock.log" \
  --log-level warn > /dev/null 2>&1 || fail "the clock exited $?"
local_twin "$work/local" "${flags[@]}" --trajectories 0,1
cmp "$work/dds/episodes.csv" "$work/local/episodes.csv" || fail "under ROS names: differs from the local rig"
rows=$(($(wc -l < "$work/local/trajectories/episode_000000.csv") +
  $(wc -l < "$work/local/trajectories/episode_000001.csv") - 2))
# The recorder is a member of no rig either, but keeps all history and has
# every state by the time the clock ends; stopped, its bag names the
# writer's last state, which a reliable transient-local reader always gets.
stop_pids "$work/rec/pids"
[ -s "$work/bag/metadata.yaml" ] || fail "no bag recorded"
sqlite3 "$work/bag/bag_0.db3" "SELECT hex(m.data) FROM messages m JOIN topics t
  ON t.id = m.topic_id WHERE t.name = '/hydestoc/vehicle_state' ORDER BY m.id DESC LIMIT 1" \
  > "$work/last"
for _ in $(seq 100); do  # the last state may still be on its way
  grep -qxF -f "$work/last" "$work/fast/samples" && break
  sleep 0.1
done
kill -0 "$(awk '{print $1}' "$work/plain/pids")" 2> /dev/null ||
  fail "the plain-names reader died: $(cat "$work/plain/log")"
stop_pids "$work/fast/pids"; stop_pids "$work/plain/pids"
sqlite3 "$work/bag/bag_0.db3" "SELECT hex(data) FROM messages m JOIN topics t ON t.id = m.topic_id
  WHERE t.name = '/hydestoc/vehicle_state'" | LC_ALL=C sort > "$work/recorded"
LC_ALL=C sort -u "$work/fast/samples" > "$work/received"
[ "$(wc -l < "$work/recorded")" -eq "$rows" ] ||
  fail "the bag holds $(wc -l < "$work/recorded") states; the campaign flew $rows"
# A reader that is no member is not waited for, and a writer keeps the
# last 16 samples a matched reader has not acknowledged, but for a reader
# it matches late only its transient-local history (Cyclone keeps
# durability_service's depth, 1). A reader that falls behind on a loaded
# machine misses some (stopped through the campaign it got 182 of 996);
# one the writer discovered after the campaign (Fast DDS re-sends its
# endpoints late; seen in CI) gets the last alone. Never other bytes.
received=$(wc -l < "$work/received")
[ "$received" -gt 0 ] || fail "Fast DDS received no state"
[ -z "$(LC_ALL=C comm -23 "$work/received" "$work/recorded")" ] ||
  fail "Fast DDS received states that differ from the recorded ones"
grep -qxF -f "$work/last" "$work/received" || fail "Fast DDS missed the campaign's last state"
[ ! -s "$work/plain/samples" ] || fail "a reader by the plain names heard the ROS-named rig"
out=$("$bin/hydestoc-sensor" --rig 150 2>&1); rc=$?
[ $rc -eq 2 ] && grep -q "no ROS 2 domain" <<< "$out" || fail "rig 150 under ROS names: exit $rc: $out"
echo "ok: ROS 2 names: a Fast DDS reader received $received of $rows states, bit for bit, the last included; the plain names hear nothing"
