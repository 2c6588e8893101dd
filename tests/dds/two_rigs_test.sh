#!/usr/bin/env bash
# Two campaigns side by side on one machine do not disturb each other: each
# matches its local-rig twin.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
for seed in 31 32; do
  "$root/launch/montecarlo.sh" pid --rule pid --scenario dispersed --episodes 3 \
    --seed $seed --out "$work/dds$seed" --log-level warn > /dev/null &
done
wait %1 || fail "campaign 1 exited $?"
wait %2 || fail "campaign 2 exited $?"
for seed in 31 32; do
  local_twin "$work/local$seed" --rule pid --scenario dispersed --episodes 3 --seed $seed
  cmp "$work/dds$seed/episodes.csv" "$work/local$seed/episodes.csv" || fail "seed $seed differs"
done
echo "ok: two rigs at once, both equal to their twins"
