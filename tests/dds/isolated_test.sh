#!/usr/bin/env bash
# What reaches a rig's sockets. Measured: a rig's processes bind their
# Cyclone sockets to 0.0.0.0, so a datagram to any address of this host
# reaches them (the loopback configuration limits what they send, not what
# they accept). The guard: `launch/montecarlo.sh --isolated` runs the set
# and its clock in a network namespace with only `lo`: none of its sockets
# is in this host's namespace at all, and the campaign equals the local
# rig's bytes. Skipped, saying so, where no network namespace can be made.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
as=(--net); [ "$(id -u)" -eq 0 ] || as=(--user --map-root-user --net)
if ! unshare "${as[@]}" true 2> /dev/null; then
  echo "SKIP: no network namespace can be made here (unshare ${as[*]})"
  exit 0
fi
# sockets PID...: this namespace's UDP sockets of those processes.
sockets() { local p; for p in "$@"; do ss -uanp | grep "pid=$p,"; done; }

# 1. Without the guard: the members' sockets listen on every address.
up 217 "$work/open" dynamics sensor wind pid arbiter
sleep 1
open=$(sockets $(awk '{print $1}' "$work/open/pids"))
echo "$open" | grep -q " 0\.0\.0\.0:[0-9]" ||
  fail "expected the members' sockets bound to 0.0.0.0 (the positive control): $open"

# 2. With it.
flags=(--rule pid --scenario reference --episodes 3 --seed 21)
"$root/launch/montecarlo.sh" pid --isolated --rig 218 "${flags[@]}" --realtime 4 \
  --out "$work/isolated" --log-level warn > "$work/isolated.out" 2>&1 &
campaign=$!
members=""
for _ in $(seq 50); do
  members=$(pgrep -f "hydestoc-[a-z]* --rig 218 " || true)
  [ "$(echo "$members" | wc -w)" -ge 6 ] && break
  sleep 0.2
done
[ "$(echo "$members" | wc -w)" -ge 6 ] || fail "the isolated set did not come up: $members"
for p in $members; do
  [ "$(readlink /proc/$p/ns/net)" != "$(readlink /proc/$$/ns/net)" ] ||
    fail "process $p runs in this host's network namespace"
done
seen=$(sockets $members)
[ -z "$seen" ] || fail "isolated members have sockets in this namespace: $seen"
links=$(nsenter --net=/proc/$(echo "$members" | head -n 1)/ns/net ip -br link | awk '{print $1}')
[ "$links" = lo ] || fail "the rig's namespace has other interfaces than lo: $links"
wait $campaign || fail "the isolated campaign exited $?: $(tail -5 "$work/isolated.out")"
local_twin "$work/local" "${flags[@]}"
cmp "$work/isolated/episodes.csv" "$work/local/episodes.csv" || fail "the isolated campaign differs"
pgrep -f "hydestoc-[a-z]* --rig 218 " > /dev/null && fail "the isolated set was left running"
echo "ok: a plain rig's sockets accept every address; an isolated rig has none in this namespace," \
  "only lo in its own, and flies the local rig's bytes"
