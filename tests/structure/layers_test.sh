#!/usr/bin/env bash
# The layer order holds (tests/structure/check_layers.py passes on the
# sources), and the check fails, naming the file and line, when the
# middleware includes a law, a law includes another law, the local rig
# includes its campaigns' files or the trainer includes the GA.
set -uo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
check="$root/tests/structure/check_layers.py"
work=$(mktemp -d "${TMPDIR:-/tmp}/hydestoc-layers-XXXXXX")
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

out=$(/usr/bin/python3 "$check" "$root" 2>&1) || fail "the sources break the layer order:"$'\n'"$out"

# expect_refused FILE INCLUDE: a copy of the sources with FILE including
# INCLUDE fails the check, naming FILE.
expect_refused() {
  rm -rf "$work/tree" && mkdir "$work/tree"
  cp -r "$root/sim" "$root/components" "$root/tuning" "$work/tree/"
  local line
  line=$(grep -n '^#include' "$work/tree/$1" | tail -n 1 | cut -d: -f1)
  sed -i "${line}a #include \"$2\"" "$work/tree/$1"
  out=$(/usr/bin/python3 "$check" "$work/tree" 2>&1) && fail "$1 including $2 passed the check"
  grep -q "^$1:$((line + 1)): includes $2" <<< "$out" || fail "the refusal does not name $1:$((line + 1)): $out"
}
expect_refused components/bus/dds.h components/pid/pid.h
expect_refused components/bus/guidance_node.cpp components/arbiter/arbiter.h
expect_refused components/mpc/mpc_guidance.h components/ddpg/policy.h
expect_refused sim/scenario.h lander.h
expect_refused components/rig/local_rig.cpp components/campaign/results.h
expect_refused tuning/training/trainer.h tuning/ga/ga.h
echo "ok: the sources keep the layer order; an include up or sideways fails, named"
