#!/usr/bin/env bash
# A rig's recording (montecarlo.sh --record, hydestoc-record): read back
# against the IDL, the DDS campaign's states, measurements, winds and
# commands equal the local rig's trajectories byte for byte; played into
# another rig and recorded there, every stepped sample's bytes come back;
# the bag is rosbag2's sqlite3 layout; bad bags and arguments are refused
# by name, nothing good overwritten.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
"$root/build/tuning/hydestoc-policy" init --seed 3 --hidden 16,16 --out "$work/policy.json" ||
  fail "hydestoc-policy init exited $?"
hy=(--rule hydestoc --h-switch-m 8 --scenario wind50 --episodes 2 --seed 24
    --policy "$work/policy.json" --side-modulation sigma-delta)
"$root/launch/montecarlo.sh" hydestoc "${hy[@]}" --out "$work/dds" --record "$work/bag" \
  --log-level warn > /dev/null || fail "montecarlo.sh --record exited $?"
local_twin "$work/local" "${hy[@]}" --trajectories 0,1
"$bin/hydestoc-replay" --bag "$work/bag" --trajectories "$work/replayed" --log-level warn ||
  fail "hydestoc-replay --trajectories exited $?"
for e in 000000 000001; do
  cmp "$work/replayed/episode_$e.csv" "$work/local/trajectories/episode_$e.csv" ||
    fail "episode $e: the recording's trajectory differs from the local rig's"
done

# The layout: Humble's schema row, and metadata.yaml's counts are the database's.
db="$work/bag/bag_0.db3"
[ "$(sqlite3 "$db" 'SELECT schema_version, ros_distro FROM schema')" = "3|humble" ] ||
  fail "schema: not rosbag2 Humble's"
total=$(sqlite3 "$db" 'SELECT count(*) FROM messages')
grep -q "^  message_count: $total\$" "$work/bag/metadata.yaml" ||
  fail "metadata.yaml's message_count is not the database's $total"
states=$(sqlite3 "$db" "SELECT count(*) FROM messages m JOIN topics t ON t.id = m.topic_id
  WHERE t.name = '/hydestoc/vehicle_state'")
grep -A5 "name: /hydestoc/vehicle_state" "$work/bag/metadata.yaml" |
  grep -q "message_count: $states\$" || fail "metadata.yaml's vehicle_state count is not $states"
rows=$(($(wc -l < "$work/local/trajectories/episode_000000.csv") +
  $(wc -l < "$work/local/trajectories/episode_000001.csv") - 2))
[ "$states" -eq "$rows" ] || fail "$states states recorded, the trajectories have $rows"

# Played into another rig (plain loopback) and recorded there: the same bytes.
rig=228
"$bin/hydestoc-record" --rig $rig --out "$work/bag2" --ready-file "$work/ready" \
  --log-file "$work/record2.log" &
recorder=$!
started+=("$work/recorder2"); mkdir -p "$work/recorder2"; echo "$recorder record" > "$work/recorder2/pids"
for _ in $(seq 100); do [ -f "$work/ready" ] && break; sleep 0.1; done
"$bin/hydestoc-replay" --bag "$work/bag" --into-rig $rig --speed 0 --log-level warn ||
  fail "hydestoc-replay --into-rig exited $?"
kill -TERM $recorder; wait $recorder || fail "hydestoc-record exited $?"
# Each sample once (a take orders by key before time, so two keys of one
# topic interleave differently from one take to the next).
stepped() {
  sqlite3 "$1" "SELECT hex(data) FROM messages m JOIN topics t ON t.id = m.topic_id
    WHERE t.name = '/hydestoc/$2' ORDER BY m.data"
}
for t in vehicle_state measurement wind_force guidance_command actuator_command; do
  [ -n "$(stepped "$db" $t)" ] || fail "no $t recorded"
  [ "$(stepped "$db" $t)" = "$(stepped "$work/bag2/bag2_0.db3" $t)" ] ||
    fail "$t: the replayed samples' bytes differ from the recorded ones"
done
[ -z "$(stepped "$work/bag2/bag2_0.db3" tick)" ] || fail "the replay played the clock's ticks"

# Refusals, by name, with exit 2.
refused() {  # refused WHAT-IN-MESSAGE COMMAND...
  local expect="$1"; shift
  local out rc=0; out=$("$@" 2>&1) || rc=$?
  [ $rc -eq 2 ] || fail "expected exit 2, got $rc: $*"
  grep -q -- "$expect" <<< "$out" || fail "no '$expect' in: $out"
}
refused "exists" "$root/launch/montecarlo.sh" pid --episodes 1 --out "$work/x" --record "$work/bag"
refused "no episode 7" "$bin/hydestoc-replay" --bag "$work/bag" --trajectories "$work/r7" --episodes 7
[ ! -e "$work/r7" ] || fail "a refused replay left $work/r7"
refused "exists" "$bin/hydestoc-replay" --bag "$work/bag" --trajectories "$work/replayed"
cmp -s "$work/replayed/episode_000000.csv" "$work/local/trajectories/episode_000000.csv" ||
  fail "a refused replay touched the existing trajectories"
cp -r "$work/bag" "$work/badbag"
sqlite3 "$work/badbag/bag_0.db3" "UPDATE messages SET data = substr(data, 1, 20) WHERE id = (
  SELECT min(m.id) FROM messages m JOIN topics t ON t.id = m.topic_id
  WHERE t.name = '/hydestoc/measurement')"
refused "/hydestoc/measurement" "$bin/hydestoc-replay" --bag "$work/badbag" --trajectories "$work/r8"
sed -i 's/version: 5/version: 9/' "$work/badbag/metadata.yaml"
refused "metadata.yaml: version 9" "$bin/hydestoc-replay" --bag "$work/badbag" --trajectories "$work/r9"
echo "ok: recorded trajectories == local rig's, replay round trip bit-exact, rosbag2 layout, refusals"
