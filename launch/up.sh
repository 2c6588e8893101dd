#!/usr/bin/env bash
# Starts a component set in the background.
#   launch/up.sh SET [--rig N] [--run-dir DIR] [SOURCE-FLAG FILE...] [--only M,M...]
#                [--address A --peers B[,C...]] [-- extra flags for every member]
# A guidance source's settings flag (launch/sets.conf: --policy for ddpg,
# --mpc for mpc) goes to that member, if the set has it. --only starts
# just those members of the set (a set spread over hosts: each host starts
# its part). --address and --peers: a rig whose members are on several
# hosts, this one at address A and the others at B, C... (unicast, no
# multicast; docs/dds-rig.md, "Across hosts"). Each member
# runs secured as its role (DDS Security): with the credentials in
# HYDESTOC_CREDENTIALS, or ones issued into DIR/credentials;
# HYDESTOC_INSECURE=1 runs the set without security.
# Logs go to DIR/logs/<member>.log, the processes to DIR/pids (one
# "pid member" per line). Default DIR: runs/rig-N. Prints DIR.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
usage_on_help "$@"
[ $# -ge 1 ] || die "usage: launch/up.sh SET [--rig N] [--run-dir DIR] [-- member flags]"
set_name="$1"; shift
rig=0; dir=""; extra=(); only=""
declare -A settings=()  # guidance source -> its settings file
while [ $# -gt 0 ]; do
  if [ $# -ge 2 ] && peer_flags "$1" "$2"; then shift 2; continue; fi
  case "$1" in
    --rig) rig="$2"; shift 2 ;;
    --only) only="$2"; shift 2 ;;
    --run-dir) dir="$2"; shift 2 ;;
    --) shift; extra=("$@"); break ;;
    *)
      src=$(flag_source "$1")
      [ -n "$src" ] || die "unknown argument '$1'"
      [ $# -ge 2 ] || die "$1: expected the $src member's settings file"
      settings[$src]="$2"; shift 2 ;;
  esac
done
[[ "$rig" =~ ^[0-9]+$ ]] && [ "$rig" -le 230 ] || die "--rig: expected 0..230, got '$rig'"
dir="${dir:-$runs/rig-$rig}"
need_peer_pair
export HYDESTOC_PEERS_DIR="$dir"
members=$(set_members "$set_name")
if [ -n "$only" ]; then
  all=" $(echo "$members" | xargs) "
  for m in ${only//,/ }; do
    [[ "$all" == *" $m "* ]] || die "--only: '$m' is not a member of set '$set_name' ($all)"
  done
  members="${only//,/ }"
fi
if [ -f "$dir/pids" ]; then
  while read -r pid member; do
    kill -0 "$pid" 2>/dev/null &&
      die "$dir/pids: $member (pid $pid) is running: the set is up already (launch/down.sh --run-dir $dir)"
  done < "$dir/pids"
  echo "up.sh: $dir/pids lists no live process: removed (a set that was not brought down)" >&2
  rm -f "$dir/pids"
fi
# Every refusal before the first start: a refused set leaves nothing
# running and no folder behind.
need_ros_domain
for m in $members; do
  [ -x "$bin/hydestoc-$m" ] || die "no $bin/hydestoc-$m: build first (launch/build.sh)"
  HYDESTOC_PEERS="" role_uri "$m"  # the check only: no peers file yet
  if source_required "$m" && [ -z "${settings[$m]:-}" ]; then
    die "set '$set_name' has a $m member: give $(source_flag "$m") FILE"
  fi
done
mkdir -p "$dir/logs"
secure_rig "$dir"
for m in $members; do
  own=()
  [ -z "${settings[$m]:-}" ] || own=("$(source_flag "$m")" "${settings[$m]}")
  role_uri "$m"
  CYCLONEDDS_URI="$uri" "$bin/hydestoc-$m" --rig "$rig" --log-file "$dir/logs/$m.log" --log-level info ${own[@]+"${own[@]}"} ${extra[@]+"${extra[@]}"} \
    > /dev/null 2>> "$dir/logs/$m.stderr" &
  echo "$! $m" >> "$dir/pids"
done
echo "$dir"
