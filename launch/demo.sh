#!/usr/bin/env bash
# The main job: installs what is missing, builds, and runs a Monte Carlo of
# the reference PID on the reference scenario set (30 episodes) on the local
# rig, printing the summary table and leaving the run folder under runs/.
#   launch/demo.sh [extra hydestoc-mc flags]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/launch/deps.sh"
"$root/launch/build.sh" > /dev/null
out="$root/runs/demo-$(date +%Y%m%d-%H%M%S)"
mkdir -p "$root/runs"
"$root/build/components/hydestoc-mc" --controller pid --scenario reference --episodes 30 \
  --seed 1 --trajectories 0 --out "$out" "$@"
echo "run folder: $out"
