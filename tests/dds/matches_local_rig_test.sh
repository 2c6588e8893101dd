#!/usr/bin/env bash
# Over real processes, the DDS campaign's episodes.csv and summary.json are
# byte-identical to the local rig's: plain, with a scheduled live change (and
# one at an episode's last step) whatever the steps per Tick, with the side
# thrusters modulated, HYDESTOC with a blended handover, and the MPC source,
# with a scheduled live swap from pid to mpc.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
flags=(--rule pid --scenario reference --episodes 3 --seed 21)
"$root/launch/montecarlo.sh" pid "${flags[@]}" --out "$work/dds" --log-level warn > /dev/null ||
  fail "montecarlo.sh exited $?"
local_twin "$work/local" "${flags[@]}"
cmp "$work/dds/episodes.csv" "$work/local/episodes.csv" || fail "episodes.csv differ"
cmp "$work/dds/summary.json" "$work/local/summary.json" || fail "summary.json differ"

# With 7 steps per Tick (8 elsewhere): the change at step 90 starts a Tick
# of its own inside the range 84..90.
change=(--switch-at 90:tvc=off+h_switch_m=3)
"$root/launch/montecarlo.sh" pid "${flags[@]}" "${change[@]}" --steps-per-tick 7 --out "$work/dds2" \
  --log-level warn > /dev/null || fail "montecarlo.sh with --switch-at exited $?"
local_twin "$work/local2" "${flags[@]}" "${change[@]}"
cmp "$work/dds2/episodes.csv" "$work/local2/episodes.csv" || fail "with a scheduled change: differ"
cmp -s "$work/dds/episodes.csv" "$work/dds2/episodes.csv" && fail "the change changed nothing"
# A change at the last step of an episode is flown and recorded there (the
# clock ticks ahead, and still awaits that step's barrier).
steps_column=$(head -1 "$work/local/episodes.csv" | tr ',' '\n' | grep -nx steps | cut -d: -f1)
last=$(($(sed -n 2p "$work/local/episodes.csv" | cut -d, -f"$steps_column") - 1))
final=(--switch-at "$last:tvc=off")
"$root/launch/montecarlo.sh" pid "${flags[@]}" "${final[@]}" --out "$work/dds7" --log-level warn \
  > /dev/null || fail "montecarlo.sh with a change at the last step exited $?"
local_twin "$work/local7" "${flags[@]}" "${final[@]}"
cmp "$work/dds7/episodes.csv" "$work/local7/episodes.csv" || fail "with a change at the last step: differ"
sed -n 2p "$work/dds7/episodes.csv" | grep -q ",$last:tvc=off" ||
  fail "the change at the last step ($last) of episode 0 is not recorded"
modulated=(--side-modulation sigma-delta)
"$root/launch/montecarlo.sh" pid "${flags[@]}" "${modulated[@]}" --out "$work/dds4" \
  --log-level warn > /dev/null || fail "montecarlo.sh with --side-modulation exited $?"
local_twin "$work/local4" "${flags[@]}" "${modulated[@]}"
cmp "$work/dds4/episodes.csv" "$work/local4/episodes.csv" || fail "with side modulation: differ"
cmp -s "$work/dds/episodes.csv" "$work/dds4/episodes.csv" && fail "the modulation changed nothing"
# HYDESTOC with a DDPG source (an untrained policy stands in for a trained
# one: the pipeline is what is tested) that holds each action for 3 steps,
# handing over to PID at step 40, blended over 20 steps.
"$root/build/tuning/hydestoc-policy" init --seed 3 --hidden 16,16 --action-repeat 3 \
  --out "$work/policy.json" || fail "hydestoc-policy init exited $?"
hy=(--rule hydestoc --h-switch-m 8 --scenario reference --episodes 2 --seed 22
    --policy "$work/policy.json" --switch-at 40:rule=pid --blend-steps 20)
"$root/launch/montecarlo.sh" hydestoc "${hy[@]}" --out "$work/dds3" --log-level warn > /dev/null ||
  fail "montecarlo.sh hydestoc exited $?"
local_twin "$work/local3" "${hy[@]}"
cmp "$work/dds3/episodes.csv" "$work/local3/episodes.csv" || fail "hydestoc over DDS differs"
# The MPC with settings of its own (a harder planned touchdown), which
# montecarlo.sh and up.sh pass to the mpc member by its sets.conf line.
sed 's/^  touchdown_vy_mps: [-0-9.]*/  touchdown_vy_mps: -0.6/' "$root/config/mpc.yaml" > "$work/mpc.yaml"
mpc=(--rule pid --scenario reference --episodes 2 --seed 23 --side-modulation sigma-delta
     --switch-at 30:rule=mpc)
"$root/launch/montecarlo.sh" mpc "${mpc[@]}" --mpc "$work/mpc.yaml" --out "$work/dds5" \
  --log-level warn > /dev/null || fail "montecarlo.sh mpc exited $?"
local_twin "$work/local5" "${mpc[@]}" --mpc "$work/mpc.yaml"
cmp "$work/dds5/episodes.csv" "$work/local5/episodes.csv" || fail "mpc over DDS differs"
grep -q "30:rule=mpc" "$work/dds5/episodes.csv" || fail "the swap to mpc is not recorded"
local_twin "$work/local6" "${mpc[@]}"
cmp -s "$work/local5/episodes.csv" "$work/local6/episodes.csv" && fail "the --mpc file changed nothing"
# Both rigs' campaign.json name the MPC's settings by the digest of their bytes.
mpc_digest() { grep -A3 '"mpc": {' "$1" | grep -o '"digest": "[0-9a-f]*"'; }
[ -n "$(mpc_digest "$work/dds5/campaign.json")" ] &&
  [ "$(mpc_digest "$work/dds5/campaign.json")" = "$(mpc_digest "$work/local5/campaign.json")" ] &&
  [ "$(mpc_digest "$work/local5/campaign.json")" != "$(mpc_digest "$work/local6/campaign.json")" ] ||
  fail "campaign.json does not record the MPC settings file flown"
echo "ok: DDS == local rig: pid, with a scheduled change, modulated, hydestoc with a DDPG source," \
  "and a swap from pid to an mpc with its own settings file"
