#!/usr/bin/env bash
# A set brought up once serves campaign after campaign: the second clock on
# a live set runs as the first did, and both match the local rig.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
rig=209
up $rig "$work/set" dynamics sensor wind pid arbiter
for seed in 41 42; do
  "$bin/hydestoc-clock" --rig $rig --rule pid --scenario reference --episodes 2 \
    --seed $seed --out "$work/dds$seed" --log-level warn > /dev/null 2> "$work/clock$seed.err" ||
    fail "campaign with seed $seed exited $?: $(cat "$work/clock$seed.err")"
  local_twin "$work/local$seed" --rule pid --scenario reference --episodes 2 --seed $seed
  cmp "$work/dds$seed/episodes.csv" "$work/local$seed/episodes.csv" || fail "seed $seed differs"
done
while read -r pid member; do
  kill -0 "$pid" 2>/dev/null || fail "$member left after a campaign"
done < "$work/set/pids"
echo "ok: two campaigns on one live set"
