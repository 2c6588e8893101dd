#!/usr/bin/env bash
# A rig across two hosts: two network namespaces this test makes, joined by
# a veth pair (10.203.0.1 and 10.203.0.2, the only addresses they have
# besides lo), act as the hosts. Host A runs the dynamics (`launch/up.sh
# pid --only dynamics --address A --peers B`), host B the sensor, wind, pid,
# arbiter and clock (`launch/montecarlo.sh pid --only ... --address B
# --peers A`); the campaign equals the local rig's bytes, its traffic went
# over the veth pair (its packet counters), and no member has a socket in
# this host's namespace. Plain, then secured with one set of credentials
# for both hosts. Skipped, saying so, where namespaces cannot be made.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
ns_a="hydestoc-a-$$"; ns_b="hydestoc-b-$$"
if ! ip netns add "$ns_a" 2> /dev/null; then
  echo "SKIP: cannot make network namespaces here (ip netns add needs CAP_NET_ADMIN)"
  exit 0
fi
cleanup_hosts() {
  for d in "${started[@]}"; do stop_pids "$d/pids"; done
  ip netns del "$ns_a" 2> /dev/null; ip netns del "$ns_b" 2> /dev/null
  cleanup
}
trap cleanup_hosts EXIT
ip netns add "$ns_b" || fail "ip netns add $ns_b"
veth="hyd$$"
ip link add "${veth}a" type veth peer name "${veth}b" || fail "no veth pair"
ip link set "${veth}a" netns "$ns_a" && ip link set "${veth}b" netns "$ns_b" || fail "veth into the namespaces"
ip -n "$ns_a" addr add 10.203.0.1/24 dev "${veth}a" && ip -n "$ns_b" addr add 10.203.0.2/24 dev "${veth}b" ||
  fail "addresses"
for n in "$ns_a" "$ns_b"; do ip -n "$n" link set lo up; done
ip -n "$ns_a" link set "${veth}a" up && ip -n "$ns_b" link set "${veth}b" up || fail "links up"
packets() { ip -n "$ns_a" -s link show "${veth}a" | awk '/RX:/ {getline; print $2}'; }

# campaign NAME RIG: the two hosts fly a campaign (with the environment's
# security setting); it must equal the local rig's bytes.
flags=(--rule pid --scenario reference --episodes 4 --seed 12)
campaign() {
  local name="$1" rig="$2" before
  before=$(packets)
  mkdir -p "$work/$name"
  started+=("$work/$name/a")
  ip netns exec "$ns_a" "$root/launch/up.sh" pid --rig "$rig" --run-dir "$work/$name/a" --only dynamics \
    --address 10.203.0.1 --peers 10.203.0.2 > /dev/null 2> "$work/$name/up.err" ||
    fail "$name: host A's up.sh: $(cat "$work/$name/up.err")"
  ip netns exec "$ns_b" env TMPDIR="$work/$name" "$root/launch/montecarlo.sh" pid --rig "$rig" \
    --only sensor,wind,pid,arbiter --address 10.203.0.2 --peers 10.203.0.1 "${flags[@]}" \
    --out "$work/$name/run" --log-level warn > /dev/null 2> "$work/$name/mc.err" ||
    fail "$name: the two-host campaign exited $?: $(tail -5 "$work/$name/mc.err")"
  local dynamics
  dynamics=$(awk '$2 == "dynamics" {print $1}' "$work/$name/a/pids")
  [ "$(readlink /proc/"$dynamics"/ns/net)" = "$(readlink /proc/self/ns/net)" ] &&
    fail "$name: the dynamics runs in this host's namespace"
  local sockets
  sockets=$(ss -uanp)
  grep -q "pid=$dynamics," <<< "$sockets" && fail "$name: the dynamics has a socket in this namespace"
  stop_pids "$work/$name/a/pids"
  cmp "$work/$name/run/episodes.csv" "$work/local/episodes.csv" || fail "$name: episodes.csv differ"
  cmp "$work/$name/run/summary.json" "$work/local/summary.json" || fail "$name: summary.json differ"
  [ $(( $(packets) - before )) -gt 1000 ] ||
    fail "$name: only $(( $(packets) - before )) packets crossed the veth pair"
  grep -q '<Peer address="10.203.0.2"/>' "$work/$name/a/cyclonedds-dynamics-peers.xml" ||
    fail "$name: host A's configuration names no peer"
}
local_twin "$work/local" "${flags[@]}"
HYDESTOC_INSECURE=1 campaign plain 224
"$root/launch/credentials.sh" --out "$work/cred" > /dev/null 2>&1 || fail "credentials.sh"
HYDESTOC_CREDENTIALS="$work/cred" campaign secured 225
grep -q "<Security>" "$work/secured/a/cyclonedds-dynamics-peers.xml" ||
  fail "the secured host's configuration has no Security element"
echo "ok: a rig across two network namespaces flies the local rig's bytes, plain and secured"
