#!/usr/bin/env bash
# The main job: installs what is missing, builds, then runs a Monte Carlo
# campaign over DDS for each guidance law available, on the same seeds
# (today: the reference PID; DDPG and HYDESTOC join with the DDPG issue),
# and prints the comparison. Run folders land under runs/demo-<time>/.
#   launch/demo.sh [--episodes N] [--seed S] [--scenario SET]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
episodes=30; seed=1; scenario=reference
while [ $# -gt 0 ]; do
  case "$1" in
    --episodes) episodes="$2"; shift 2 ;;
    --seed) seed="$2"; shift 2 ;;
    --scenario) scenario="$2"; shift 2 ;;
    *) echo "demo.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
"$root/launch/deps.sh"
"$root/launch/build.sh" > /dev/null
out="$root/runs/demo-$(date +%Y%m%d-%H%M%S)"
mkdir -p "$out"
laws=(pid)
for law in "${laws[@]}"; do
  echo "== $law over DDS: $episodes $scenario episodes from seed $seed"
  "$root/launch/montecarlo.sh" pid --controller "$law" --scenario "$scenario" \
    --episodes "$episodes" --seed "$seed" --out "$out/$law" --log-level warn
done
echo
dirs=()
for law in "${laws[@]}"; do dirs+=("$out/$law"); done
"$root/build/components/hydestoc-compare" "${dirs[@]}"
echo "run folders: $out"
