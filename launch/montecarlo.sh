#!/usr/bin/env bash
# Brings a component set up, runs a lockstep Monte Carlo campaign over DDS,
# brings the set down and prints the table. Clock flags as hydestoc-clock
# (the local rig's hydestoc-mc flags); --out is required.
#   launch/montecarlo.sh SET [--rig N] --rule pid --scenario reference --episodes 20 --seed 3 --out DIR
# The rig runs under DDS Security (launch/up.sh; HYDESTOC_INSECURE=1: without).
# Without --rig a free rig id in 10..199 is chosen, so campaigns side by side
# never meet (200..230 are left to the tests, which pick their own).
#   --isolated: the whole set and its clock run in a network namespace of
#   their own with only a loopback interface, so nothing on any other
#   address can send to the rig's sockets (Cyclone binds them to 0.0.0.0);
#   operators reach it with nsenter (docs/dds-rig.md, "Isolation and several rigs").
#   --only M,M... and --address A --peers B,...: a rig spread over hosts
#   (launch/up.sh's); the clock runs here.
#   --rigs K: the episodes split over K rigs side by side (each its own set
#   and clock, on a free rig id), merged by hydestoc-merge into the bytes one
#   rig writes; one progress line for all; a rig lost mid-campaign has its
#   episodes flown again on another, said in DIR/rigs.txt (beside the
#   merged files, never in them).
#   --rt: the clock and every member in the real-time mode (SCHED_FIFO,
#   memory locked; docs/real-time.md), refused by name where the system
#   does not allow it.
#   --overrun hold (paced, with --budget): the arbiter flies a step without
#   the guidance that is late; drops.csv lists each (docs/real-time.md).
#   One host only: refused with --peers.
#   --record BAG: hydestoc-record takes every topic of the rig, from before
#   the clock starts to its end, into BAG (rosbag2's sqlite3 layout; read it
#   back with hydestoc-replay).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
usage_on_help "$@"
for arg in "$@"; do
  [ "$arg" = --isolated ] || continue
  [ -n "${HYDESTOC_ISOLATED:-}" ] && break  # already inside
  # As root a plain network namespace; otherwise one inside a user namespace.
  as=(--net); [ "$(id -u)" -eq 0 ] || as=(--user --map-root-user --net)
  unshare "${as[@]}" true 2> /dev/null ||
    die "--isolated: cannot make a network namespace here (unshare ${as[*]} failed)"
  exec unshare "${as[@]}" env HYDESTOC_ISOLATED=1 bash -c 'ip link set lo up && exec "$@"' \
    isolated "$0" "$@"
done
[ $# -ge 1 ] || die "usage: launch/montecarlo.sh SET [--rig N] CLOCK_FLAGS... --out DIR"
set_name="$1"; shift
set_members "$set_name" > /dev/null
all_args=("$@")
rig=""; rigs=1; record=""; flags=(); files=(); sources=(); rt=()  # sources' settings: for the members too
only=(); hold=""
while [ $# -gt 0 ]; do
  if [ $# -ge 2 ] && peer_flags "$1" "$2"; then shift 2; continue; fi
  case "$1" in
    --rig) rig="$2"; shift 2 ;;
    --rigs) rigs="$2"; shift 2 ;;
    --record) record="$2"; shift 2 ;;
    --only) only=(--only "$2"); shift 2 ;;
    --rt) rt=(--rt); flags+=("$1"); shift ;;  # the clock's and every member's
    --overrun)  # the clock's; hold needs the whole set on this host
      [ $# -ge 2 ] || die "--overrun: expected wait or hold"
      [ "$2" = hold ] && hold=1
      flags+=("$1" "$2"); shift 2 ;;
    --overrun=*) [ "${1#--overrun=}" = hold ] && hold=1; flags+=("$1"); shift ;;
    --vehicle|--scenarios|--gains) files+=("$1" "$2"); flags+=("$1" "$2"); shift 2 ;;
    --isolated) shift ;;  # done above
    *)
      if [ $# -ge 2 ] && [ -n "$(flag_source "$1")" ]; then
        sources+=("$1" "$2"); flags+=("$1" "$2"); shift 2
      else
        flags+=("$1"); shift
      fi ;;
  esac
done
if [ -n "$record" ]; then
  [ "$rigs" = 1 ] || die "--record: records one rig; not with --rigs"
  [ ! -e "$record" ] || die "--record: $record exists (a bag is never overwritten)"
fi
if [ "$rigs" != 1 ]; then
  source "$(dirname "${BASH_SOURCE[0]}")/over_rigs.sh"
  run_over_rigs "$set_name" "$rigs" "${all_args[@]}"
  exit $?
fi
need_peer_pair
if [ -n "$hold" ] && [ -n "${HYDESTOC_PEERS:-}" ]; then
  die "--overrun hold: the arbiter holds at a time the clock gives on this host's monotonic clock; not with --peers (a rig across hosts)"
fi
[ -n "$rig" ] || pick_rig
need_ros_domain
HYDESTOC_PEERS="" role_uri clock  # refused before anything starts
dir=$(mktemp -d "${TMPDIR:-/tmp}/hydestoc-rig$rig-XXXXXX")
export HYDESTOC_PEERS_DIR="$dir"
secure_rig "$dir"  # the set and the clock: one rig's credentials
role_uri clock
"$root/launch/up.sh" "$set_name" --rig "$rig" --run-dir "$dir" ${sources[@]+"${sources[@]}"} \
  ${only[@]+"${only[@]}"} \
  -- ${files[@]+"${files[@]}"} ${rt[@]+"${rt[@]}"} > /dev/null
# Down, the rig's own keys go (the logs stay for a look).
trap '"$root/launch/down.sh" --run-dir "$dir"; forget_rig_credentials "$dir"
  release_rig' EXIT
# stop_recorder: the recorder writes its bag on TERM (within 30 s, else it
# is killed); its failure fails the run.
stop_recorder() {
  kill -TERM "$recorder" 2> /dev/null || true
  for _ in $(seq 300); do kill -0 "$recorder" 2> /dev/null || break; sleep 0.1; done
  kill -KILL "$recorder" 2> /dev/null || true
  local rc=0
  wait "$recorder" || rc=$?
  recorder=""
  [ $rc -eq 0 ] || { echo "montecarlo: hydestoc-record exited $rc ($dir/logs/record.log)" >&2; return 1; }
}
recorder=""
if [ -n "$record" ]; then
  # Up before the clock, and ready once it hears every member of the set,
  # so that it hears the campaign from its start.
  role_uri recorder
  CYCLONEDDS_URI="$uri" "$bin/hydestoc-record" --rig "$rig" --out "$record" \
    --wait-members "$(set_members "$set_name" | wc -l)" --ready-file "$dir/record.ready" \
    --log-file "$dir/logs/record.log" 2> "$dir/logs/record.stderr" &
  recorder=$!
  trap '[ -z "$recorder" ] || stop_recorder || true; "$root/launch/down.sh" --run-dir "$dir"
    forget_rig_credentials "$dir"; release_rig' EXIT
  for _ in $(seq 400); do
    [ -f "$dir/record.ready" ] && break
    kill -0 "$recorder" 2> /dev/null || break
    sleep 0.1
  done
  [ -f "$dir/record.ready" ] ||
    die "--record: hydestoc-record is not recording: $(tail -1 "$dir/logs/record.stderr" 2> /dev/null)"
  role_uri clock
fi
status=0
CYCLONEDDS_URI="$uri" "$bin/hydestoc-clock" --rig "$rig" --log-file "$dir/logs/clock.log" "${flags[@]}" &
clock=$!
# A TERM to this script (run_over_rigs stopping a part) stops the clock too;
# the clock's own exit status is then waited for again.
stopping=0
trap 'stopping=1; kill -TERM "$clock" 2> /dev/null' TERM INT
wait "$clock" || status=$?
if [ $stopping -eq 1 ]; then status=0; wait "$clock" || status=$?; fi
recorded=0
if [ -n "$recorder" ]; then stop_recorder || recorded=1; fi
if [ $status -ne 0 ]; then
  echo "montecarlo: the clock exited $status; member logs in $dir/logs" >&2
  for f in "$dir"/logs/*.stderr; do [ -s "$f" ] && { echo "== $f" >&2; tail -5 "$f" >&2; }; done
fi
[ $status -ne 0 ] || status=$recorded
exit $status
