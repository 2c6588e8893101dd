# Shared by the DDS integration tests: real processes over the loopback-only
# configuration, each test on rig ids of its own (200..230, which
# launch/montecarlo.sh never picks), everything stopped on exit.
set -uo pipefail
source "$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)/launch/common.sh"
work=$(mktemp -d "${TMPDIR:-/tmp}/hydestoc-ddstest-XXXXXX")
started=()
cleanup() {  # KEEP=1 keeps the files for a post-mortem; the processes always go
  local p
  # The test's background jobs first (a launch script, a clock): TERM, so a
  # script brings its own set down, at most 30 s each, before its folder goes.
  for p in $(jobs -p); do kill -TERM "$p" 2> /dev/null; done
  for p in $(jobs -p); do
    for _ in $(seq 300); do kill -0 "$p" 2> /dev/null || break; sleep 0.1; done
  done
  for d in "${started[@]}"; do stop_pids "$d/pids"; done
  # Whatever still runs from this test's folder (its logs are there).
  if pkill -TERM -f -- "$work/" 2> /dev/null; then
    sleep 1
    pkill -KILL -f -- "$work/" 2> /dev/null
  fi
  if [ -n "${KEEP:-}" ]; then echo "kept $work" >&2; else rm -rf "$work"; fi
}
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; for f in "$work"/*/logs/*.log; do [ -f "$f" ] && { echo "== $f" >&2; tail -5 "$f" >&2; }; done; exit 1; }

# up RIG DIR MEMBER...: starts the members on RIG, logs and pids under DIR.
# Each member also takes ${member_flags[@]} (e.g. --rt).
member_flags=()
up() {
  local rig="$1" dir="$2"; shift 2
  mkdir -p "$dir/logs"
  started+=("$dir")
  for m in "$@"; do
    "$bin/hydestoc-$m" --rig "$rig" --log-file "$dir/logs/$m.log" ${member_flags[@]+"${member_flags[@]}"} \
      > /dev/null 2>&1 &
    echo "$! $m" >> "$dir/pids"
  done
}

# pid_of DIR MEMBER: the process id up() recorded for MEMBER.
pid_of() { awk -v m="$2" '$2 == m {print $1}' "$1/pids" | tail -n 1; }

# local_twin OUT FLAGS...: the same campaign on the local rig.
local_twin() { local out="$1"; shift; "$bin/hydestoc-mc" --log-level warn --out "$out" "$@" > /dev/null; }
