#!/usr/bin/env bash
# A law the shipped tools do not know, flown over both rigs: the tools built
# with the descent law in their registry fly it on the local rig and over
# DDS (its own node) with the same bytes, HYDESTOC-style below a PID too;
# the shipped hydestoc-mc refuses it by name.
source "$(dirname "${BASH_SOURCE[0]}")/../../dds/lib.sh"
laws="${1:?usage: descent_test.sh BUILD_DIR_OF_tests/laws/descent}"
settings="$root/tests/laws/descent/descent.yaml"
rig=222
flags=(--rule descent/pid --h-switch-m 4 --descent "$settings" --scenario reference
       --episodes 3 --seed 31)

# The shipped tool knows neither the law's flag nor the law.
out=$("$bin/hydestoc-mc" "${flags[@]}" --out "$work/shipped" 2>&1) &&
  fail "the shipped hydestoc-mc took the test law's flag"
grep -qF -- "not expected: $settings --descent" <<< "$out" ||
  fail "the shipped hydestoc-mc's refusal does not name --descent: $out"
out=$("$bin/hydestoc-mc" --rule descent --episodes 1 --out "$work/shipped" 2>&1) &&
  fail "the shipped hydestoc-mc flew the test law"
grep -qF "unknown guidance source 'descent' (expected one of pid, ddpg, mpc)" <<< "$out" ||
  fail "the shipped hydestoc-mc's refusal does not name the law: $out"

"$laws/hydestoc-test-mc" "${flags[@]}" --out "$work/local" --log-level warn > /dev/null ||
  fail "the local rig with the descent law exited $?"
grep -q "^0," "$work/local/episodes.csv" || fail "no episode flown"
up $rig "$work/s" dynamics sensor wind pid arbiter
"$laws/hydestoc-descent" --rig $rig --descent "$settings" --log-file "$work/s/logs/descent.log" \
  > /dev/null 2>&1 &
echo "$! descent" >> "$work/s/pids"
"$laws/hydestoc-test-clock" --rig $rig "${flags[@]}" --out "$work/dds" \
  --log-file "$work/s/logs/clock.log" > /dev/null 2>&1 || fail "the DDS campaign exited $?"
cmp "$work/dds/episodes.csv" "$work/local/episodes.csv" || fail "episodes.csv differ"
cmp "$work/dds/summary.json" "$work/local/summary.json" || fail "summary.json differ"
grep -q "guidance source 'descent' served by descent-" "$work/s/logs/clock.log" ||
  fail "the descent node was not admitted as its source"
echo "ok: the descent test law flies both rigs with the same bytes"
