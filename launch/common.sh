# Sourced by the launch scripts: paths, the loopback-only DDS configuration
# and the helpers they share. In a source tree the tools are in build/ and
# run folders go to runs/ there; installed (PREFIX/share/hydestoc/launch,
# run as `hydestoc SCRIPT`) the tools are in PREFIX/bin and run folders go
# to runs/ under the current folder.
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
in_source_tree() { [ -f "$root/CMakeLists.txt" ]; }
if in_source_tree; then
  bin="$root/build/components"; tuning="$root/build/tuning"; runs="$root/runs"
else
  bin="$(cd "$root/../../bin" && pwd)"; tuning="$bin"; runs="$PWD/runs"
fi
# No DDS packet may leave 127.0.0.1 (config/cyclonedds-loopback.xml).
export CYCLONEDDS_URI="file://$root/config/cyclonedds-loopback.xml"

die() { echo "$(basename "$0"): $*" >&2; exit 2; }

# The engineering switches the tuned laws fly with (HYDESTOC tuned, DDPG
# over the MPC, the gains fitted for HYDESTOC): a 60-step blended handover
# and sigma-delta side modulation; and HYDESTOC tuned's PID gains. Written
# once for demo.sh, tables.sh and fit_hydestoc_gains.sh.
tuned_switches=(--blend-steps 60 --side-modulation sigma-delta)
tuned_gains="$root/config/pid_gains_hydestoc.yaml"

# ensure_built: in a source tree, builds what is missing (launch/build.sh);
# installed, the tools are there already.
ensure_built() {
  if in_source_tree; then "$root/launch/build.sh" > /dev/null; fi
}

# usage_on_help "$@": -h or --help (before any --) prints the script's
# opening comment, its usage, and exits 0.
usage_on_help() {
  local a
  for a in "$@"; do
    case "$a" in
      --) return 0 ;;
      -h | --help)
        awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"
        exit 0
        ;;
    esac
  done
}

# value_flags --FLAG=VAR... -- "$@": each --FLAG VALUE of the script's
# arguments sets $VAR to VALUE (a FLAG without its VALUE stops the script,
# as set -u does). The other arguments are left in $rest, in order; a --
# ends the flags, and it and all after it are left there too.
value_flags() {
  local specs=() spec
  while [ "$1" != -- ]; do specs+=("$1"); shift; done
  shift
  rest=()
  while [ $# -gt 0 ] && [ "$1" != -- ]; do
    for spec in "${specs[@]}"; do
      if [ "$1" = "${spec%%=*}" ]; then
        printf -v "${spec#*=}" '%s' "$2"
        shift 2
        continue 2
      fi
    done
    rest+=("$1"); shift
  done
  rest+=("$@")
}

# no_rest: refuses the first argument value_flags left (none: nothing).
no_rest() {
  if [ ${#rest[@]} -gt 0 ]; then die "unknown argument '${rest[0]}'"; fi
}

# role_uri ROLE: sets $uri to the Cyclone configuration a process of ROLE
# runs with: its role's secured one from HYDESTOC_CREDENTIALS
# (launch/credentials.sh) when that is set, else the loopback one. A role
# without one stops the script here (not in a $(...), where the command
# would run on with an empty CYCLONEDDS_URI, i.e. Cyclone's defaults).
role_uri() {
  uri="$CYCLONEDDS_URI"
  if [ -n "${HYDESTOC_CREDENTIALS:-}" ]; then
    local file="$HYDESTOC_CREDENTIALS/$1.xml"
    [ -f "$file" ] || die "HYDESTOC_CREDENTIALS: no $file (launch/credentials.sh --out DIR issues one per role)"
    uri="file://$(cd "$(dirname "$file")" && pwd)/$(basename "$file")"
  fi
  if [ -n "${HYDESTOC_PEERS:-}" ]; then to_peers "$1"; fi
  return 0
}

# peer_flags ARG VALUE: takes --address/--peers (a rig spanning hosts) from
# a script's arguments into HYDESTOC_ADDRESS/HYDESTOC_PEERS, checked;
# returns 1 for any other argument.
peer_flags() {
  case "$1" in
    --address)
      [[ "$2" =~ ^[0-9]{1,3}(\.[0-9]{1,3}){3}$ ]] ||
        die "--address: expected this host's IPv4 address on the rig's network, got '$2'"
      export HYDESTOC_ADDRESS="$2" ;;
    --peers)
      [[ "$2" =~ ^[0-9]{1,3}(\.[0-9]{1,3}){3}(,[0-9]{1,3}(\.[0-9]{1,3}){3})*$ ]] ||
        die "--peers: expected the other hosts' IPv4 addresses, comma-separated, got '$2'"
      export HYDESTOC_PEERS="$2" ;;
    *) return 1 ;;
  esac
}
# need_peer_pair: --peers and --address go together.
need_peer_pair() {
  if [ -n "${HYDESTOC_PEERS:-}" ] && [ -z "${HYDESTOC_ADDRESS:-}" ]; then
    die "--peers: give --address too (this host's address on the rig's network)"
  fi
  if [ -n "${HYDESTOC_ADDRESS:-}" ] && [ -z "${HYDESTOC_PEERS:-}" ]; then
    die "--address: give --peers too (the other hosts' addresses)"
  fi
  return 0
}

# to_peers ROLE: $uri's configuration (the loopback one, or a role's secured
# one) for a rig whose members are on several hosts: the interface with
# HYDESTOC_ADDRESS instead of lo, and unicast discovery of that address and
# HYDESTOC_PEERS' instead of 127.0.0.1 (still no multicast). Written to
# HYDESTOC_PEERS_DIR (the run folder); sets $uri to it.
to_peers() {
  local src="${uri#file://}" out peers="<Peer address=\"$HYDESTOC_ADDRESS\"/>" p
  for p in ${HYDESTOC_PEERS//,/ }; do peers+="<Peer address=\"$p\"/>"; done
  mkdir -p "${HYDESTOC_PEERS_DIR:?run folder for the peers configuration}"
  out="$(cd "$HYDESTOC_PEERS_DIR" && pwd)/cyclonedds-$1-peers.xml"
  grep -q '<NetworkInterface name="lo"/>' "$src" && grep -q '<Peer address="127.0.0.1"/>' "$src" ||
    die "$src: not a configuration of the loopback one's shape (launch/credentials.sh makes those)"
  sed -e "s|<NetworkInterface name=\"lo\"/>|<NetworkInterface address=\"$HYDESTOC_ADDRESS\"/>|" \
    -e "s|<Peer address=\"127.0.0.1\"/>|$peers|" "$src" > "$out"
  uri="file://$out"
}

# ros_names: whether the rig goes by ROS 2's names (HYDESTOC_ROS_NAMES=1,
# components/bus/ros_names.h); anything but 0 or 1 stops the script.
ros_names() {
  case "${HYDESTOC_ROS_NAMES:-0}" in
    0) return 1 ;;
    1) return 0 ;;
    *) die "HYDESTOC_ROS_NAMES: expected 0 or 1, got '$HYDESTOC_ROS_NAMES'" ;;
  esac
}

# need_ros_domain: under ROS 2's names a rig id must be a ROS domain.
need_ros_domain() {
  if ros_names && [ "$rig" -gt 101 ]; then
    die "--rig: $rig is no ROS 2 domain (0..101), which HYDESTOC_ROS_NAMES=1 needs"
  fi
  return 0
}

# secure_rig DIR: DDS Security is on by default for a rig the scripts start.
# HYDESTOC_CREDENTIALS set: those credentials; HYDESTOC_INSECURE=1: none
# (benchmarks, debugging, ROS 2 tools; so too under HYDESTOC_ROS_NAMES=1);
# else DIR/credentials, issued there
# now (launch/credentials.sh). Exports HYDESTOC_CREDENTIALS for role_uri.
secure_rig() {
  if ros_names; then
    [ -z "${HYDESTOC_CREDENTIALS:-}" ] ||
      die "HYDESTOC_ROS_NAMES=1: the rig runs without DDS Security (ROS 2's enclaves are not made here); unset HYDESTOC_CREDENTIALS"
    return 0
  fi
  [ -n "${HYDESTOC_CREDENTIALS:-}" ] && return 0
  [ "${HYDESTOC_INSECURE:-}" = 1 ] && return 0
  if [ ! -f "$1/credentials/clock.xml" ]; then
    rm -rf "$1/credentials"
    "$root/launch/credentials.sh" --out "$1/credentials" > /dev/null ||
      die "could not issue the rig's credentials in $1/credentials"
  fi
  export HYDESTOC_CREDENTIALS="$1/credentials"
}

# forget_rig_credentials DIR: deletes the keys secure_rig issued into
# DIR/credentials (none given by the user), when the rig is down.
forget_rig_credentials() {
  [ "${HYDESTOC_CREDENTIALS:-}" = "$1/credentials" ] && rm -rf "$1/credentials"
  return 0
}

# join_rig DIR: a process joining a running rig takes that rig's
# credentials: HYDESTOC_CREDENTIALS if set, else DIR/credentials if the rig
# has them (secure_rig issued them), else none.
join_rig() {
  [ -n "${HYDESTOC_CREDENTIALS:-}" ] && return 0
  [ -f "$1/credentials/clock.xml" ] && export HYDESTOC_CREDENTIALS="$1/credentials"
  return 0
}

# pick_rig: sets $rig to the first rig id in 10..199 with no live set of
# this host on it (200..230 are the tests'; under HYDESTOC_ROS_NAMES=1 one
# in 0..8, ROS 2 domains that neither range meets, 9 being the tests'),
# holding its lock until the
# script exits, so that campaigns side by side never meet. The locks are
# the host's: in /tmp whatever $TMPDIR says (scripts run with another
# TMPDIR, or installed from any folder, share one set of rig ids); a lock
# whose owner died is taken over.
rig_locks="/tmp/hydestoc-rig-locks"
pick_rig() {
  rig=""
  mkdir -p "$rig_locks"
  local id lock owner ids
  ids="$(seq $((10 + $$ % 150)) 199) $(seq 10 199)"
  ros_names && ids="$(seq 0 8)"
  for id in $ids; do
    [ -f "$runs/rig-$id/pids" ] && continue
    lock="$rig_locks/rig-$id.lock"
    if ! mkdir "$lock" 2> /dev/null; then
      owner="$(cat "$lock/pid" 2> /dev/null || true)"
      [ -n "$owner" ] && ! kill -0 "$owner" 2> /dev/null || continue
      rm -rf "$lock"
      mkdir "$lock" 2> /dev/null || continue
    fi
    echo $$ > "$lock/pid"
    rig=$id; break
  done
  [ -n "$rig" ] || die "no free rig id"
  trap release_rig EXIT
}
# release_rig: gives back the lock pick_rig took (none taken: nothing).
release_rig() {
  [ -n "${rig:-}" ] && [ "$(cat "$rig_locks/rig-$rig.lock/pid" 2> /dev/null)" = "$$" ] &&
    rm -rf "$rig_locks/rig-$rig.lock"
  return 0
}

# need_new_out DIR: refuses an empty --out or one that exists (nothing good
# is ever overwritten).
need_new_out() {
  [ -n "$1" ] || die "--out DIR is required"
  if [ -e "$1" ]; then die "$1: exists already; choose another folder"; fi
}

# set_members SET: the members of SET in launch/sets.conf.
set_members() {
  local line=""
  [ "$1" = source ] || line=$(grep -E "^$1[[:space:]]" "$root/launch/sets.conf" | head -n 1 || true)
  [ -n "$line" ] ||
    die "unknown set '$1'; sets: $(grep -vE '^(#|$|source[[:space:]])' "$root/launch/sets.conf" | awk '{print $1}' | xargs)"
  echo "$line" | awk '{for (i = 2; i <= NF; i++) print $i}'
}

# The guidance sources of launch/sets.conf ("source NAME [FLAG [required]]").
# guidance_sources: their names; is_guidance_source NAME. source_flag NAME:
# its settings flag (empty: none). flag_source FLAG: the source whose
# settings flag FLAG is (empty: none). source_required NAME: whether it must
# be given its flag.
guidance_sources() { awk '$1 == "source" {print $2}' "$root/launch/sets.conf" | xargs; }
source_flag() { awk -v n="$1" '$1 == "source" && $2 == n {print $3}' "$root/launch/sets.conf"; }
flag_source() {
  if [ -n "$1" ]; then awk -v f="$1" '$1 == "source" && $3 == f {print $2}' "$root/launch/sets.conf"; fi
}
is_guidance_source() { [[ " $(guidance_sources) " == *" $1 "* ]]; }
source_required() {
  [ "$(awk -v n="$1" '$1 == "source" && $2 == n {print $4}' "$root/launch/sets.conf")" = required ]
}

# stop_pids FILE: SIGTERM each process listed, SIGKILL what is left after 5 s.
stop_pids() {
  local file="$1" pid
  [ -f "$file" ] || return 0
  while read -r pid _; do kill -TERM "$pid" 2>/dev/null || true; done < "$file"
  for _ in $(seq 50); do
    local alive=0
    while read -r pid _; do kill -0 "$pid" 2>/dev/null && alive=1; done < "$file"
    [ $alive -eq 0 ] && break
    sleep 0.1
  done
  while read -r pid _; do kill -KILL "$pid" 2>/dev/null || true; done < "$file"
  rm -f "$file"
}

# median: the median of the numbers on stdin, one a line (benchmarks' ratios).
median() {
  sort -n | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'
}
