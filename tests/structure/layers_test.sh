#!/usr/bin/env bash
# The layer order holds (tests/structure/check_layers.py passes on the
# sources), and the check fails, naming the file and line, when the
# middleware includes a law, a law includes another law, the local rig
# includes its campaigns' files or the trainer includes the GA; and, naming
# the CMakeLists.txt, the line and the two targets, when a library or a
# node links a library of a higher layer.
set -uo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
check="$root/tests/structure/check_layers.py"
work=$(mktemp -d "${TMPDIR:-/tmp}/hydestoc-layers-XXXXXX")
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

out=$(/usr/bin/python3 "$check" "$root" 2>&1) || fail "the sources break the layer order:"$'\n'"$out"

# A fresh copy of the sources in $work/tree.
copy_sources() {
  rm -rf "$work/tree" && mkdir "$work/tree"
  cp -r "$root/sim" "$root/components" "$root/tuning" "$work/tree/"
}

# expect_refused FILE INCLUDE: a copy of the sources with FILE including
# INCLUDE fails the check, naming FILE.
expect_refused() {
  copy_sources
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

# expect_link_refused CMAKELISTS LINES REFUSAL: a copy of the sources with
# the CMake LINES appended to CMAKELISTS fails the check, naming CMAKELISTS,
# the line of the last target_link_libraries and REFUSAL.
expect_link_refused() {
  copy_sources
  printf '%s\n' "$2" >> "$work/tree/$1"
  local line
  line=$(grep -n 'target_link_libraries' "$work/tree/$1" | tail -n 1 | cut -d: -f1)
  out=$(/usr/bin/python3 "$check" "$work/tree" 2>&1) && fail "$1 with $2 passed the check"
  grep -qF "$1:$line: $3, a library of a higher layer" <<< "$out" ||
    fail "the refusal does not name $1:$line: $3: $out"
}
expect_link_refused components/CMakeLists.txt \
  'target_link_libraries(hydestoc_bus PUBLIC hydestoc_components)' \
  'hydestoc_bus (bus) links hydestoc_components (components)'
expect_link_refused components/CMakeLists.txt \
  'target_link_libraries(hydestoc_rig PUBLIC hydestoc_campaign)' \
  'hydestoc_rig (rig) links hydestoc_campaign (campaign)'
expect_link_refused sim/CMakeLists.txt \
  'target_link_libraries(hydestoc_base PUBLIC hydestoc_sim)' \
  'hydestoc_base (base) links hydestoc_sim (sim)'
expect_link_refused tuning/training/CMakeLists.txt \
  'target_link_libraries(hydestoc_training PUBLIC hydestoc_ga)' \
  'hydestoc_training (tuning) links hydestoc_ga (on training)'
# A node, and one of a loop's: the dynamics' node may not link the clock
# (hydestoc-ctl, the clock's peer, may).
expect_link_refused components/mpc/CMakeLists.txt \
  'target_link_libraries(hydestoc-mpc PRIVATE hydestoc_clock)' \
  'hydestoc-mpc (components) links hydestoc_clock (tools)'
expect_link_refused components/CMakeLists.txt \
  $'foreach(node dynamics ctl)\n  target_link_libraries(hydestoc-${node} PRIVATE hydestoc_clock)\nendforeach()' \
  'hydestoc-dynamics (components) links hydestoc_clock (tools)'
grep -q 'hydestoc-ctl' <<< "$out" && fail "hydestoc-ctl linking the clock, its peer, was refused: $out"
echo "ok: the sources keep the layer order; an include up or sideways, and a link up, fail, named"
